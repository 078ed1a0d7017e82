// Sample directories: written and read back exactly; an altered file, a
// missing column, an unknown particle id or other parameters are refused
// with a message naming the file and what was expected; the embedded
// default sample is the paper's and loads.
#include "pipeline/embedded_data.h"
#include "rundir/errors.h"
#include "rundir/sample_files.h"
#include "pipeline/scene.h"

#include "tests/test_support.h"

#include "dem/lattice_sample.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace swellcheck::rundir
{
  using testing::read_file;
  using testing::ScratchDirectory;

  namespace
  {
    dem::SampleParameters small_parameters()
    {
      dem::SampleParameters p;
      p.particles      = 61;
      p.diameter_ratio = 1.2;
      return p;
    }

    // A written sample directory: DIR/s/sample/.
    std::filesystem::path write_small_sample(const ScratchDirectory &dir)
    {
      const auto  p      = small_parameters();
      dem::Sample sample = dem::make_bonded_triangular_lattice(p);
      write_sample_directory(RunDirectory(dir.path(), "s"), sample, p, {{"solid_fraction", 0.9}});
      return dir / "s/sample";
    }

    std::string refusal(const std::function<void()> &load)
    {
      try
        {
          load();
        }
      catch (const InputError &error)
        {
          return error.what();
        }
      return "(accepted)";
    }

    void replace_in_file(const std::filesystem::path &path, const std::string &from,
                         const std::string &to)
    {
      std::string text = read_file(path);
      const auto  at   = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
      std::ofstream(path) << text;
    }
  } // namespace

  TEST(SampleFiles, ReadBackBitForBit)
  {
    const ScratchDirectory dir;
    const auto             p        = small_parameters();
    const dem::Sample      original = dem::make_bonded_triangular_lattice(p);
    const auto             path     = write_small_sample(dir);
    const dem::Sample      loaded   = read_sample_directory(path, p);
    EXPECT_EQ(loaded.particles.x, original.particles.x);
    EXPECT_EQ(loaded.particles.y, original.particles.y);
    EXPECT_EQ(loaded.particles.diameter, original.particles.diameter);
    EXPECT_EQ(loaded.particles.mass, original.particles.mass);
    EXPECT_EQ(loaded.bonds.i, original.bonds.i);
    EXPECT_EQ(loaded.bonds.arm_j_y, original.bonds.arm_j_y);
    EXPECT_EQ(loaded.bonds.rotation_reference, original.bonds.rotation_reference);
    EXPECT_EQ(loaded.initial_radius, original.initial_radius);
  }

  TEST(SampleFiles, AnAlteredFileIsRefusedByItsHash)
  {
    const ScratchDirectory dir;
    const auto             path = write_small_sample(dir);
    // One digit of one diameter changed.
    std::string particles = read_file(path / "particles.csv");
    const auto  line      = particles.find('\n', particles.find('\n') + 1) - 1;
    particles[line]       = particles[line] == '1' ? '2' : '1';
    std::ofstream(path / "particles.csv") << particles;
    const auto message = refusal([&] { read_sample_directory(path, small_parameters()); });
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("do not match the hash"), std::string::npos) << message;
  }

  TEST(SampleFiles, AMissingColumnIsRefused)
  {
    const ScratchDirectory dir;
    const auto             path = write_small_sample(dir);
    // Rename the column and keep the hash consistent, so that the column
    // check itself is what refuses.
    replace_in_file(path / "bonds.csv", "arm_i_x", "arm_ix");
    const auto info = read_sample_information(read_file(path / "sample.json"), "");
    replace_in_file(path / "sample.json", info.at("hash").get<std::string>(),
                    sample_content_hash(read_file(path / "particles.csv"),
                                        read_file(path / "bonds.csv")));
    const auto message = refusal([&] { read_sample_directory(path, small_parameters()); });
    EXPECT_NE(message.find("bonds.csv: missing column(s) arm_i_x"), std::string::npos) << message;
  }

  TEST(SampleFiles, AnUnknownParticleIdIsRefused)
  {
    const ScratchDirectory dir;
    const auto             path  = write_small_sample(dir);
    std::string            bonds = read_file(path / "bonds.csv");
    const auto             start = bonds.find('\n') + 1; // first bond row
    bonds.replace(start, bonds.find(',', start) - start, "9999");
    std::ofstream(path / "bonds.csv") << bonds;
    const auto info = read_sample_information(read_file(path / "sample.json"), "");
    replace_in_file(path / "sample.json", info.at("hash").get<std::string>(),
                    sample_content_hash(read_file(path / "particles.csv"), bonds));
    const auto message = refusal([&] { read_sample_directory(path, small_parameters()); });
    EXPECT_NE(message.find("bonds.csv: line 2, column i: particle id 9999 is not in particles.csv"),
              std::string::npos)
      << message;
  }

  TEST(SampleFiles, ASampleMadeForOtherParametersIsRefused)
  {
    const ScratchDirectory dir;
    const auto             path  = write_small_sample(dir);
    auto                   other = small_parameters();
    other.seed                   = 2;
    const auto message = refusal([&] { read_sample_directory(path, other); });
    EXPECT_NE(message.find("parameters/seed = 1, but the scene's Sample/seed = 2"),
              std::string::npos)
      << message;
    EXPECT_NE(refusal([&] { read_sample_directory(dir / "absent", small_parameters()); })
                .find("cannot be read"),
              std::string::npos);
  }

  TEST(SampleFiles, TheEmbeddedSampleIsThePapersAndLoads)
  {
    const auto json = pipeline::embedded_file("paper-sample/sample.json");
    ASSERT_TRUE(json) << "the default sample was not embedded (reports/samples/paper/)";
    const auto wanted = pipeline::Scene::load("paper-swelling").dem_parameters().sample;
    const SampleTexts texts{std::string(*pipeline::embedded_file("paper-sample/particles.csv")),
                            std::string(*pipeline::embedded_file("paper-sample/bonds.csv")),
                            std::string(*json)};
    const dem::Sample sample = read_sample(texts, "embedded", wanted); // checks hash and parameters
    EXPECT_EQ(sample.particles.size(), 1133u);
    const auto info = read_sample_information(texts.sample_json, "embedded");
    EXPECT_GT(info.at("coordination").get<double>(), 3.0);
    EXPECT_GT(sample.bonds.size(), 1133u);
  }
} // namespace swellcheck::rundir
