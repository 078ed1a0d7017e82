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

    // After an edit: the hash of sample.json made to match the files again,
    // so that the rule under test, not the hash, is what refuses.
    void rehash(const std::filesystem::path &sample)
    {
      auto info    = nlohmann::json::parse(read_file(sample / "sample.json"));
      info["hash"] = sample_content_hash(
        {read_file(sample / "particles.csv"), read_file(sample / "bonds.csv"), info.dump()});
      std::ofstream(sample / "sample.json") << info.dump(2) << '\n';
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
    rehash(path);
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
    rehash(path);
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

  TEST(SampleFiles, TheHashCoversSampleJsonToo)
  {
    // On main before this test a shifted centre or R0 in sample.json passed
    // the hash and gave a wrong run.
    const ScratchDirectory dir;
    const auto             path = write_small_sample(dir);
    auto                   info = nlohmann::json::parse(read_file(path / "sample.json"));
    info["centre"][0]           = info["centre"][0].get<double>() + 0.5;
    std::ofstream(path / "sample.json") << info.dump(2);
    EXPECT_NE(refusal([&] { read_sample_directory(path, small_parameters()); }).find("do not match the hash"),
              std::string::npos);
  }

  TEST(SampleFiles, AGeometryOrTopologyNoPreparedSampleHasIsRefusedByLine)
  {
    // Each edit on a fresh sample, rehashed, must be refused by its rule.
    // On main before this test each was accepted, or surfaced later as a
    // numerical instability or a raw JSON type error.
    struct Edit
    {
      const char *what;
      std::function<void(const std::filesystem::path &)> apply;
      const char *words;
    };
    const auto row = [](const std::string &text, const int k) { // the k-th data row (0-based)
      std::size_t start = text.find('\n') + 1;
      for (int i = 0; i < k; ++i)
        start = text.find('\n', start) + 1;
      return std::pair<std::size_t, std::size_t>{start, text.find('\n', start) - start};
    };
    const auto edit_row = [&](const std::filesystem::path &file, const int k,
                              const std::function<std::string(const std::string &)> &change) {
      std::string text       = read_file(file);
      const auto [at, count] = row(text, k);
      text.replace(at, count, change(text.substr(at, count)));
      std::ofstream(file) << text;
    };
    const auto cells = [](const std::string &line) {
      std::vector<std::string> out;
      std::stringstream        in(line);
      for (std::string c; std::getline(in, c, ',');)
        out.push_back(c);
      return out;
    };
    const auto join = [](const std::vector<std::string> &c) {
      std::string out;
      for (const auto &x : c)
        out += (out.empty() ? "" : ",") + x;
      return out;
    };
    const std::vector<Edit> edits = {
      {"coinciding disks",
       [&](const std::filesystem::path &p) {
         const auto first = cells(read_file(p / "particles.csv").substr(row(read_file(p / "particles.csv"), 0).first,
                                                                          row(read_file(p / "particles.csv"), 0).second));
         edit_row(p / "particles.csv", 1, [&](const std::string &line) {
           auto c = cells(line);
           c[1] = first[1], c[2] = first[2];
           return join(c);
         });
       },
       "coincides with particle"},
      {"a tiny disk", [&](const std::filesystem::path &p) {
         edit_row(p / "particles.csv", 3, [&](const std::string &line) { auto c = cells(line); c[3] = "1e-9"; return join(c); });
       }, "expected a diameter in [D_min, D_max]"},
      {"a disk far away", [&](const std::filesystem::path &p) {
         edit_row(p / "particles.csv", 3, [&](const std::string &line) { auto c = cells(line); c[1] = "1e30"; return join(c); });
       }, "outside the sample"},
      {"a self-bond", [&](const std::filesystem::path &p) {
         edit_row(p / "bonds.csv", 0, [&](const std::string &line) { auto c = cells(line); c[1] = c[0]; return join(c); });
       }, "to itself"},
      {"a bond given twice", [&](const std::filesystem::path &p) {
         const std::string text = read_file(p / "bonds.csv");
         const auto [at, count] = row(text, 0);
         auto c = cells(text.substr(at, count));
         std::swap(c[0], c[1]);
         std::ofstream(p / "bonds.csv") << text << join(c) << '\n';
         auto info = nlohmann::json::parse(read_file(p / "sample.json"));
         info["n_bonds"] = info["n_bonds"].get<std::size_t>() + 1;
         std::ofstream(p / "sample.json") << info.dump(2);
       }, "is given twice"},
      {"a bond between disks that do not touch", [&](const std::filesystem::path &p) {
         edit_row(p / "particles.csv", 0, [&](const std::string &line) {
           auto c = cells(line); c[1] = std::to_string(std::stod(c[1]) + 0.3); return join(c); });
       }, "are bonded but do not touch"},
      {"a bonds file with a header only", [&](const std::filesystem::path &p) {
         const std::string text = read_file(p / "bonds.csv");
         std::ofstream(p / "bonds.csv") << text.substr(0, text.find('\n') + 1);
         auto info = nlohmann::json::parse(read_file(p / "sample.json"));
         info["n_bonds"] = 0;
         std::ofstream(p / "sample.json") << info.dump(2);
       }, "no bonds"},
      {"counts other than sample.json's", [&](const std::filesystem::path &p) {
         auto info = nlohmann::json::parse(read_file(p / "sample.json"));
         info["n_bonds"] = 5;
         std::ofstream(p / "sample.json") << info.dump(2);
       }, "n_bonds = 5, but the files hold"},
      {"a string where a number belongs", [&](const std::filesystem::path &p) {
         auto info = nlohmann::json::parse(read_file(p / "sample.json"));
         info["centre"][0] = "zero";
         std::ofstream(p / "sample.json") << info.dump(2);
       }, "centre: expected [x, y], two numbers"},
    };
    for (const auto &e : edits)
      {
        const ScratchDirectory dir;
        const auto             path = write_small_sample(dir);
        e.apply(path);
        rehash(path);
        const std::string message = refusal([&] { read_sample_directory(path, small_parameters()); });
        EXPECT_NE(message.find(e.words), std::string::npos) << e.what << ": " << message;
        EXPECT_EQ(message.find("json.exception"), std::string::npos) << e.what << ": " << message;
      }
  }
} // namespace swellcheck::rundir
