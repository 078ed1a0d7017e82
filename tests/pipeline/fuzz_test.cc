// A seeded random mutator over the scene reader and the sample reader: the
// hostile corpus's scene files and a small sample's files, mutated by byte
// flips, insertions, deletions, duplicated and dropped lines, and fed back.
// Every input must be either read or refused with rundir::InputError: no
// other exception, no crash, no hang (ctest's timeout). Deterministic (fixed
// seed), a bounded number of iterations; an input that ever failed here is
// to be kept as a case of tests/data/hostile/cases.json.
#include "tests/test_support.h"

#include "dem/lattice_sample.h"
#include "pipeline/scene.h"
#include "rundir/errors.h"
#include "rundir/sample_files.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstdlib>
#include <random>

namespace swellcheck::testing
{
  namespace
  {
    namespace fs = std::filesystem;

    std::string mutate(std::string text, std::mt19937_64 &random)
    {
      std::uniform_int_distribution<int> kind(0, 6), byte(0, 255), edits(1, 4);
      const int                          count = edits(random);
      for (int e = 0; e < count; ++e)
        {
          const std::size_t at = text.empty() ? 0 : std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(random);
          switch (kind(random))
            {
              case 0: // flip a byte
                if (!text.empty())
                  text[at] = static_cast<char>(byte(random));
                break;
              case 1: // insert a byte
                text.insert(text.begin() + std::ptrdiff_t(at), static_cast<char>(byte(random)));
                break;
              case 2: // delete a run
                if (!text.empty())
                  text.erase(at, std::uniform_int_distribution<std::size_t>(1, 8)(random));
                break;
              case 3: // duplicate a line
                {
                  const auto begin = text.rfind('\n', at), end = text.find('\n', at);
                  const auto from  = begin == std::string::npos ? 0 : begin + 1;
                  const auto line  = text.substr(from, end == std::string::npos ? std::string::npos : end - from);
                  text.insert(from, line + "\n");
                  break;
                }
              case 4: // drop a line
                {
                  const auto end = text.find('\n', at);
                  text.erase(at, end == std::string::npos ? std::string::npos : end - at + 1);
                  break;
                }
              case 5: // an exponent that makes a number huge, or a sign
                text.insert(at, std::uniform_int_distribution<int>(0, 1)(random) ? "e308" : "-");
                break;
              default: // a special token
                {
                  static const char *const tokens[] = {"nan", "inf", "\r", "\xEF\xBB\xBF", "end\n",
                                                       "subsection Sample\n", "include ", ",", "\"", "{", "]"};
                  text.insert(at, tokens[std::uniform_int_distribution<std::size_t>(0, 10)(random)]);
                }
            }
        }
      return text;
    }

    // SWELLCHECK_FUZZ_ITERATIONS and SWELLCHECK_FUZZ_SEED run a longer or
    // other search by hand; the test's defaults keep it to seconds.
    long from_environment(const char *name, const long fallback)
    {
      const char *value = std::getenv(name);
      return value ? std::atol(value) : fallback;
    }

    template <typename F>
    void expect_read_or_refused(const std::string &what, const F &read)
    {
      try
        {
          read();
        }
      catch (const rundir::InputError &)
        {}
      catch (const std::exception &error)
        {
          ADD_FAILURE() << what << ": not an InputError: " << error.what();
        }
    }
  } // namespace

  TEST(Fuzz, MutatedScenesAreReadOrRefusedWithAnInputError)
  {
    const auto cases = nlohmann::json::parse(
      read_file(fs::path(SWELLCHECK_SOURCE_DIR) / "tests/data/hostile/cases.json"));
    std::vector<std::pair<std::string, std::string>> seeds; // (extension, text)
    for (const auto &c : cases)
      if (c.contains("files"))
        for (const auto &[name, text] : c.at("files").items())
        if (const auto ext = fs::path(name).extension().string(); (ext == ".prm" || ext == ".json") &&
                                                                  text.get<std::string>().find("include") == std::string::npos &&
                                                                  text.get<std::string>().size() < 4096)
          seeds.emplace_back(ext, text.get<std::string>());
    ASSERT_GT(seeds.size(), 50u);
    const ScratchDirectory dir;
    std::mt19937_64        random(from_environment("SWELLCHECK_FUZZ_SEED", 20261215));
    for (long iteration = 0; iteration < from_environment("SWELLCHECK_FUZZ_ITERATIONS", 3000); ++iteration)
      {
        const auto &[ext, seed] = seeds[std::uniform_int_distribution<std::size_t>(0, seeds.size() - 1)(random)];
        const std::string text  = mutate(seed, random);
        const auto        file  = dir / ("m" + ext);
        std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
        expect_read_or_refused("iteration " + std::to_string(iteration), [&] { pipeline::Scene::load(file.string()); });
        if (HasFailure())
          {
            ADD_FAILURE() << "input: " << rundir::printable(text, 2000);
            return;
          }
      }
  }

  TEST(Fuzz, MutatedSamplesAreReadOrRefusedWithAnInputError)
  {
    const ScratchDirectory dir;
    dem::SampleParameters  parameters;
    parameters.particles      = 61;
    parameters.diameter_ratio = 1.2;
    rundir::write_sample_directory(rundir::RunDirectory(dir.path(), "s"), dem::make_bonded_triangular_lattice(parameters),
                                   parameters, {{"solid_fraction", 0.9}});
    const rundir::SampleTexts original{read_file(dir / "s/sample/particles.csv"), read_file(dir / "s/sample/bonds.csv"),
                                       read_file(dir / "s/sample/sample.json")};
    std::mt19937_64 random(from_environment("SWELLCHECK_FUZZ_SEED", 15122026));
    for (long iteration = 0; iteration < from_environment("SWELLCHECK_FUZZ_ITERATIONS", 1500); ++iteration)
      {
        rundir::SampleTexts texts = original;
        const int           which = std::uniform_int_distribution<int>(0, 2)(random);
        std::string        &text  = which == 0 ? texts.particles_csv : which == 1 ? texts.bonds_csv : texts.sample_json;
        text                      = mutate(text, random);
        // Half the time the hash is made to match, so that the rules behind it are reached.
        if (iteration % 2 == 0)
          try
            {
              auto info         = nlohmann::json::parse(texts.sample_json);
              info["hash"]      = rundir::sample_content_hash({texts.particles_csv, texts.bonds_csv, info.dump()});
              texts.sample_json = info.dump();
            }
          catch (...) // sample.json no longer JSON: the reader refuses it below
            {}
        expect_read_or_refused("iteration " + std::to_string(iteration),
                               [&] { rundir::read_sample(texts, "fuzzed", parameters); });
        if (HasFailure())
          {
            ADD_FAILURE() << "file " << which << ": " << rundir::printable(text, 2000);
            return;
          }
      }
  }
} // namespace swellcheck::testing
