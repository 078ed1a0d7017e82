// Scenes: every parameter declared and printed, built-in scenes, and each
// kind of bad input refused with one message and exit status 2.
#include "rundir/errors.h"
#include "pipeline/scene.h"

#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace swellcheck::pipeline
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  TEST(Scene, EveryEntryIsDocumentedInADesignSubsection)
  {
    const std::set<std::string> sections = {"Sample",    "Contact", "Loading", "Integration",
                                            "Continuum", "Compare", "Output"};
    const auto entries = Scene::declared_entries();
    EXPECT_GT(entries.size(), 40u);
    std::set<std::string> seen;
    for (const auto &entry : entries)
      {
        EXPECT_TRUE(sections.count(entry.section)) << entry.section;
        EXPECT_FALSE(entry.documentation.empty()) << entry.section << "/" << entry.name;
        EXPECT_FALSE(entry.pattern.empty()) << entry.section << "/" << entry.name;
        EXPECT_TRUE(seen.insert(entry.section + "/" + entry.name).second)
          << "declared twice: " << entry.section << "/" << entry.name;
      }
    // The keys the public interface fixes (DESIGN.md section 3).
    for (const auto *key : {"Loading/swelling rate", "Loading/swelling field", "Continuum/E",
                            "Continuum/Poisson ratio", "Continuum/R0", "Continuum/end time",
                            "Sample/particles", "Sample/seed"})
      EXPECT_TRUE(seen.count(key)) << key;
  }

  TEST(Scene, ParamsJsonIsValidAndHoldsEveryParameter)
  {
    for (const auto &builtin : Scene::builtin_scenes())
      {
        const auto result = run_swellcheck({"params", builtin.name, "--format", "json"});
        ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
        const auto json = nlohmann::json::parse(result.out); // throws if invalid
        const auto scene = Scene::load(builtin.name);
        for (const auto &entry : Scene::declared_entries())
          {
            ASSERT_TRUE(json.contains(entry.section)) << entry.section;
            ASSERT_TRUE(json[entry.section].contains(entry.name)) << entry.name;
            const auto &item = json[entry.section][entry.name];
            EXPECT_EQ(item["value"].get<std::string>(), scene.get(entry.section, entry.name));
            EXPECT_EQ(item["default_value"].get<std::string>(), entry.default_value);
            EXPECT_EQ(item["documentation"].get<std::string>(), entry.documentation);
            EXPECT_EQ(item["pattern_description"].get<std::string>(), entry.pattern);
          }
      }
  }

  TEST(Scene, ParamsPrmShowsRangeDefaultAndDocumentation)
  {
    const auto result = run_swellcheck({"params", "small-swelling"});
    ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
    EXPECT_NE(result.out.find("# Number of disks in the circular sample; at least 200: a smaller one "
                              "leaves no room for Compare's annuli and the elastic test (radius about 7 "
                              "D_min), and its compaction may not settle (100 disks do not).\n"
                              "  # range: [Integer range 200...10000000 (inclusive)]; default: 1133\n"
                              "  set particles = 300\n"),
              std::string::npos)
      << result.out;
  }

  TEST(Scene, BuiltinScenesDifferWhereTheySay)
  {
    EXPECT_GT(Scene::load("paper-swelling").continuum_parameters().swelling_rate, 0.0);
    EXPECT_LT(Scene::load("paper-shrinkage").continuum_parameters().swelling_rate, 0.0);
    EXPECT_EQ(Scene::load("paper-swelling").dem_parameters().sample.particles, 1133u);
    EXPECT_EQ(Scene::load("uniform").dem_parameters().loading.field, dem::SwellingField::uniform);
    EXPECT_EQ(Scene::load("single-particle").dem_parameters().loading.field,
              dem::SwellingField::single_particle);
    EXPECT_LT(Scene::load("small-swelling").dem_parameters().sample.particles, 1000u);
    // The loading rate is one key, read by both models.
    const auto scene = Scene::load("paper-shrinkage");
    EXPECT_EQ(scene.dem_parameters().loading.swelling_rate,
              scene.continuum_parameters().swelling_rate);
  }

  TEST(Scene, UsedPrmIsASceneThatReproducesTheRun)
  {
    const ScratchDirectory dir;
    for (const auto &builtin : Scene::builtin_scenes())
      {
        const auto original = Scene::load(builtin.name);
        const auto file     = dir.write("used-" + builtin.name + ".prm", original.used_prm());
        const auto reloaded = Scene::load(file.string());
        for (const auto &entry : Scene::declared_entries())
          EXPECT_EQ(reloaded.get(entry.section, entry.name), original.get(entry.section, entry.name))
            << builtin.name << ": " << entry.section << "/" << entry.name;
      }
  }

  TEST(Scene, ParamsJsonIsAScene)
  {
    const ScratchDirectory dir;
    const auto json = run_swellcheck({"params", "paper-shrinkage", "--format", "json"});
    ASSERT_EQ(json.status, rundir::exit_status::success);
    const auto file     = dir.write("shrink.json", json.out);
    const auto reloaded = Scene::load(file.string());
    EXPECT_EQ(reloaded.name(), "shrink");
    EXPECT_EQ(reloaded.get("Loading", "swelling rate"), "-2e-6");
  }

  TEST(Scene, SceneFilesOverrideDefaults)
  {
    const ScratchDirectory dir;
    const auto prm  = dir.write("mine.prm", "subsection Sample\n  set particles = 500\nend\n"
                                            "subsection Continuum\n  set plane = plane strain\nend\n");
    const auto from_prm = Scene::load(prm.string());
    EXPECT_EQ(from_prm.name(), "mine");
    EXPECT_EQ(from_prm.dem_parameters().sample.particles, 500u);
    EXPECT_EQ(from_prm.continuum_parameters().plane, continuum::PlaneModel::plane_strain);
    EXPECT_EQ(from_prm.dem_parameters().contact.friction, 0.1); // default kept

    const auto json = dir.write("mine2.json", R"({"Loading": {"swelling rate": -2e-5,
      "mass follows diameter": false}, "Output": {"snapshot times": "5, 1, 3",
      "snapshot interval": 0}})");
    const auto from_json = Scene::load(json.string());
    EXPECT_DOUBLE_EQ(from_json.dem_parameters().loading.swelling_rate, -2e-5);
    EXPECT_FALSE(from_json.dem_parameters().loading.mass_follows_diameter);
    EXPECT_EQ(from_json.dem_parameters().integration.snapshot_times,
              (std::vector<double>{1.0, 3.0, 5.0}));
  }

  // --- Bad input: one message naming the file, the line or key and what was
  // expected; exit status 2.
  struct BadInput
  {
    std::string              name;
    std::string              file_name;
    std::string              content;
    std::vector<std::string> must_mention;
  };

  void PrintTo(const BadInput &c, std::ostream *os)
  {
    *os << c.file_name << ": " << c.content;
  }

  class SceneBadInput : public ::testing::TestWithParam<BadInput>
  {};

  TEST_P(SceneBadInput, IsRefusedWithOneClearMessage)
  {
    const ScratchDirectory dir;
    const auto &c    = GetParam();
    const auto  path = c.content.empty() ? dir / c.file_name : dir.write(c.file_name, c.content);
    for (const auto &command : {std::vector<std::string>{"params", path.string()},
                                std::vector<std::string>{"dem", path.string(), "--out",
                                                         (dir / "out").string()},
                                std::vector<std::string>{"verify", path.string(), "--out",
                                                         (dir / "out").string()}})
      {
        const auto result = run_swellcheck(command);
        EXPECT_EQ(result.status, rundir::exit_status::bad_input) << command[0] << ": " << result.err;
        EXPECT_TRUE(result.out.empty()) << result.out;
        // One message, on one line.
        EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
        EXPECT_EQ(result.err.rfind("swellcheck: error: ", 0), 0u) << result.err;
        for (const auto &word : c.must_mention)
          EXPECT_NE(result.err.find(word), std::string::npos)
            << "message lacks '" << word << "': " << result.err;
        // Nothing is left behind.
        EXPECT_FALSE(std::filesystem::exists(dir / "out")) << command[0];
      }
  }

  INSTANTIATE_TEST_SUITE_P(
    Cases, SceneBadInput,
    ::testing::Values(
      BadInput{"UnknownKeyPrm", "a.prm", "subsection Sample\n  set colour = red\nend\n",
               {"a.prm", "a.prm: line 2", "colour"}},
      BadInput{"UnknownKeyJson", "a.json", R"({"Sample": {"colour": "red"}})",
               {"a.json", "Sample/colour", "not a declared parameter"}},
      BadInput{"UnknownSubsectionPrm", "a.prm", "subsection Samples\n  set particles = 3\nend\n",
               {"a.prm", "a.prm: line 1", "Samples"}},
      BadInput{"UnknownSubsectionJson", "a.json", R"({"Samples": {"particles": 3}})",
               {"a.json", "Samples", "expected"}},
      BadInput{"OutOfRangePrm", "a.prm", "subsection Sample\n  set particles = -5\nend\n",
               {"a.prm", "a.prm: line 2", "particles", "-5", "Integer range 200...10000000"}},
      BadInput{"OutOfRangeJson", "a.json", R"({"Contact": {"damping ratio": 11}})",
               {"a.json", "Contact/damping ratio", "11", "Double 0...0.99"}},
      BadInput{"WrongTypePrm", "a.prm", "subsection Loading\n  set swelling rate = fast\nend\n",
               {"a.prm", "a.prm: line 2", "swelling rate", "fast", "Double"}},
      BadInput{"WrongTypeJson", "a.json", R"({"Loading": {"mass follows diameter": "perhaps"}})",
               {"a.json", "Loading/mass follows diameter", "perhaps", "Bool"}},
      BadInput{"WrongSelectionPrm", "a.prm",
               "subsection Loading\n  set swelling field = radial\nend\n",
               {"a.prm", "swelling field", "radial", "gradient|uniform|single-particle"}},
      BadInput{"NotANumberPrm", "a.prm", "subsection Contact\n  set friction = nan\nend\n",
               {"a.prm", "friction", "nan", "Double"}},
      BadInput{"MalformedPrm", "a.prm", "subsection Sample\n  particles 300\nend\n",
               {"a.prm", "a.prm: line 2", "could not be parsed"}},
      BadInput{"UnbalancedPrm", "a.prm", "subsection Sample\n  set particles = 300\n",
               {"a.prm", "subsection", "end"}},
      BadInput{"MalformedJson", "a.json", R"({"Sample": {"particles": 300)",
               {"a.json", "not valid JSON", "line"}},
      BadInput{"MissingFile", "absent.prm", "", {"absent.prm", "no such scene file"}},
      BadInput{"WrongExtension", "a.txt", "hello", {"a.txt", ".prm or .json"}},
      // A value that would change nothing is refused by name (on main before
      // these cases each was accepted and silently replaced or ignored).
      BadInput{"EReplacedBySampleModuli", "a.prm", "subsection Continuum\n  set E = 2\nend\n",
               {"a.prm", "Continuum/E", "has no effect", "use sample moduli"}},
      BadInput{"PoissonReplacedBySampleModuli", "a.json", R"({"Continuum": {"Poisson ratio": 0.25}})",
               {"a.json", "Continuum/Poisson ratio", "has no effect", "use sample moduli"}},
      BadInput{"ParticleWithoutSingleParticleField", "a.prm",
               "subsection Loading\n  set particle = 7\nend\n",
               {"a.prm", "Loading/particle", "has no effect", "single-particle"}},
      BadInput{"CrackRadiusWithoutCrackThrough", "a.prm",
               "subsection Integration\n  set end condition = first break\n"
               "  set crack through centre radius = 0.2\nend\n",
               {"a.prm", "crack through centre radius", "has no effect", "first break"}},
      BadInput{"IntegratorOrderWithIda", "a.prm",
               "subsection Continuum\n  set time integrator = ida\n  set integrator order = 3\nend\n",
               {"a.prm", "Continuum/integrator order", "has no effect", "IDA"}},
      // The bootstrap the key described never existed (the interval of E
      // is a Student-t over sectors): the key is gone, and says so by name.
      BadInput{"BootstrapKeyIsGone", "a.prm", "subsection Compare\n  set bootstrap samples = 100\nend\n",
               {"a.prm", "bootstrap samples"}}),
    [](const auto &info) { return info.param.name; });

  TEST(SceneBadInputName, UnknownSceneNameListsTheBuiltins)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"verify", "paper-swelling", "paper-swelin", "--out",
                                        (dir / "out").string()});
    EXPECT_EQ(result.status, rundir::exit_status::bad_input);
    EXPECT_NE(result.err.find("unknown scene 'paper-swelin'"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("paper-shrinkage"), std::string::npos) << result.err;
    // verify reads every scene first: the good one was not started either.
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
} // namespace swellcheck::pipeline

namespace swellcheck::pipeline
{
  TEST(SceneRanges, EveryDocumentedBoundIsAcceptedByEveryStagesRules)
  {
    // The ranges `params` prints are the ones enforced: each numeric key at
    // the smallest and at the largest value its pattern documents loads,
    // the modules' own validation included (which now runs at load). On
    // main before this test Contact/damping ratio 10, Continuum/refinements
    // 20, absolute tolerance 0, blowup radius ratio 1 and
    // Integration/neighbour skin 0 were documented and failed after earlier
    // stages had written results. A key refused for having no effect where
    // it is set (its own rule) is set in the context that uses it, and the
    // largest end time without the snapshot grid (at most 10000 snapshots).
    const testing::ScratchDirectory dir;
    const std::regex bounds(R"(\[(Double|Integer range) ([-+0-9.eE]+)\.\.\.([-+0-9.eE]+|MAX_DOUBLE|MAX_INT) )");
    const std::map<std::string, std::string> context = {
      {"Loading/particle", "subsection Loading\n  set swelling field = single-particle\nend\n"},
      {"Continuum/E", "subsection Continuum\n  set use sample moduli = false\nend\n"},
      {"Continuum/Poisson ratio", "subsection Continuum\n  set use sample moduli = false\nend\n"},
      {"Integration/end time", "subsection Output\n  set snapshot interval = 0\nend\n"}};
    std::size_t tried = 0;
    for (const auto &entry : Scene::declared_entries())
      {
        std::smatch match;
        if (!std::regex_search(entry.pattern, match, bounds))
          continue;
        const std::string key = entry.section + "/" + entry.name;
        for (const std::string &value : {match[2].str(), match[3].str()})
          {
            if (value == "MAX_DOUBLE" || value == "MAX_INT")
              continue;
            const auto found = context.find(key);
            const auto file  = dir.write("bound.prm", (found != context.end() ? found->second : "") +
                                                         "subsection " + entry.section + "\n  set " +
                                                         entry.name + " = " + value + "\nend\n");
            const auto result = testing::run_swellcheck({"params", file.string()});
            ++tried;
            EXPECT_EQ(result.status, 0) << key << " = " << value << ": " << result.err;
          }
      }
    EXPECT_GT(tried, 60u);
  }
} // namespace swellcheck::pipeline
