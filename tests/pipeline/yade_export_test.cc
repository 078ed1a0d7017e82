// `swellcheck export yade` (pipeline/yade_engine.h): the script carries the
// scene's sample, law and time step, and parses as Python; YADE itself is
// not needed (yade_engine_test.cc runs it).
#include "pipeline/yade_engine.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"

#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace swellcheck::pipeline
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  namespace
  {
    /// The JSON the script embeds (between json.loads(r''' and ''')).
    nlohmann::json script_data(const std::string &script)
    {
      const std::string open = "json.loads(r'''";
      const auto        begin = script.find(open);
      const auto        end   = script.find("''')", begin);
      EXPECT_NE(begin, std::string::npos);
      EXPECT_NE(end, std::string::npos);
      return nlohmann::json::parse(script.substr(begin + open.size(), end - begin - open.size()));
    }
  } // namespace

  TEST(YadeExport, TheScriptCarriesTheSampleTheLawAndTheTimeStepOfTheScene)
  {
    const ScratchDirectory dir;
    const auto exported = run_swellcheck({"export", "yade", "small-swelling", "--out", dir.path().string()});
    ASSERT_EQ(exported.status, rundir::exit_status::success) << exported.err;
    // Beside swellcheck's own run of the scene (DIR/small-swelling), never in it.
    const auto run = dir / "small-swelling-yade";
    EXPECT_FALSE(std::filesystem::exists(dir / "small-swelling"));
    const std::string script = read_file(run / "yade/run_scene.py");
    const nlohmann::json data = script_data(script);
    // The sample as the run directory holds it.
    const nlohmann::json sample = rundir::read_json_file(run / "sample/sample.json");
    EXPECT_EQ(data.at("particles").size(), sample.at("n_particles").get<std::size_t>());
    EXPECT_EQ(data.at("sample_hash"), sample.at("hash"));
    std::size_t bond_lines = 0;
    {
      std::ifstream in(run / "sample/bonds.csv");
      for (std::string line; std::getline(in, line);)
        ++bond_lines;
    }
    EXPECT_EQ(data.at("bonds").size(), bond_lines - 1);
    // The law and the loading of the scene (small-swelling: alpha 1e-5).
    const nlohmann::json &p = data.at("parameters");
    EXPECT_EQ(p.at("swelling_rate").get<double>(), 1e-5);
    EXPECT_EQ(p.at("normal_stiffness").get<double>(), 1.0);
    EXPECT_EQ(p.at("tangential_stiffness").get<double>(), 0.5);
    EXPECT_EQ(p.at("rotational_stiffness").get<double>(), 0.1);
    EXPECT_EQ(p.at("normal_yield_force").get<double>(), 1e-3);
    EXPECT_EQ(p.at("end_time").get<double>(), 600.0);
    EXPECT_EQ(p.at("end_condition"), "crack through");
    EXPECT_EQ(p.at("R0").get<double>(), sample.at("R0").get<double>());
    // swellcheck's own time step for this sample: its DEM run's.
    const auto dem = run_swellcheck({"dem", "small-swelling", "--out", dir.path().string()});
    ASSERT_EQ(dem.status, rundir::exit_status::success) << dem.err;
    EXPECT_EQ(p.at("time_step").get<double>(),
              rundir::read_json_file(dir / "small-swelling/dem/run.json").at("time_step").get<double>());
    // The script is Python that parses (where a python3 is at hand).
    if (std::system("python3 -c pass > /dev/null 2>&1") == 0)
      {
        EXPECT_EQ(std::system(("python3 -c \"import ast,sys; ast.parse(open(sys.argv[1]).read())\" " +
                             (run / "yade/run_scene.py").string())
                              .c_str()),
                  0);
      }
  }

  TEST(YadeExport, AnUnknownEngineIsRefused)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck({"export", "lammps", "small-swelling", "--out", dir.path().string()});
    EXPECT_EQ(result.status, rundir::exit_status::bad_input);
    EXPECT_NE(result.err.find("lammps"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "small-swelling"));
  }
} // namespace swellcheck::pipeline
