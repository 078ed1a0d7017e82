#include "app/command_line.h"

#include "app/verify_side_by_side.h"
#include "pipeline/engine_side_by_side.h"
#include "pipeline/lammps_import.h"
#include "pipeline/lesson.h"
#include "pipeline/yade_engine.h"

#include "rundir/errors.h"
#include "rundir/run_directory.h"
#include "pipeline/pipeline.h"
#include "pipeline/scene.h"
#include "studies/studies.h"
#include "rundir/version.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace swellcheck::app
{
  namespace
  {
    // Every study by name: the names CLI11 accepts and the dispatch are one
    // table. Empty sizes: the study's own defaults.
    using StudyRunner = std::function<int(const std::filesystem::path &out, std::ostream &log,
                                          const std::vector<unsigned> &sizes, bool resume)>;
    const std::map<std::string, StudyRunner> &studies_by_name()
    {
      static const std::map<std::string, StudyRunner> table = {
        {"work-precision",
         [](const std::filesystem::path &out, std::ostream &log, const std::vector<unsigned> &sizes, bool) {
           return sizes.empty() ? studies::run_work_precision_study(out, log)
                                : studies::run_work_precision_study(out, log, sizes);
         }},
        {"stability",
         [](const std::filesystem::path &out, std::ostream &log, const std::vector<unsigned> &, bool) {
           return studies::run_stability_study(out, log);
         }},
        {"adequacy",
         [](const std::filesystem::path &out, std::ostream &log, const std::vector<unsigned> &, bool) {
           return studies::run_adequacy_study(out, log);
         }},
        {"mutants",
         [](const std::filesystem::path &out, std::ostream &log, const std::vector<unsigned> &, bool) {
           return studies::run_mutants_study(out, log);
         }},
        {"ensemble",
         [](const std::filesystem::path &out, std::ostream &log, const std::vector<unsigned> &sizes,
            const bool resume) {
           return studies::run_ensemble_study(out, log, sizes.empty() ? studies::default_ensemble_sizes : sizes,
                                              studies::default_ensemble_seeds, resume);
         }},
      };
      return table;
    }

    std::vector<std::string> study_names()
    {
      std::vector<std::string> names;
      for (const auto &[name, runner] : studies_by_name())
        names.push_back(name);
      return names;
    }

    std::string scenes_footer()
    {
      std::string text = "Built-in scenes:\n";
      for (const auto &scene : pipeline::Scene::builtin_scenes())
        text += "  " + scene.name + std::string(18 - std::min<std::size_t>(17, scene.name.size()), ' ') +
                scene.summary + "\n";
      text += "SCENE may also be a path to a deal.II parameter file (.prm or .json).\n"
              "Exit status: 0 every check passed, 1 a check or a run failed, 2 bad input,\n"
              "3 a stage that is not built yet.";
      return text;
    }

    // Positional SCENE and --out DIR, shared by prepare, dem and continuum.
    struct SceneArguments
    {
      std::string scene;
      std::string out = "runs";
    };

    void add_scene_arguments(CLI::App *command, SceneArguments &arguments)
    {
      command->add_option("SCENE", arguments.scene, "Built-in scene name or scene file")->required();
      command->add_option("--out", arguments.out, "Run directory; results go to DIR/SCENE/")
        ->capture_default_str();
    }
    std::vector<unsigned> parse_sizes(const std::string &text)
    {
      std::vector<unsigned> sizes;
      std::size_t           start = 0;
      for (;;)
        {
          const std::size_t end  = text.find(',', start);
          const std::string item = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
          const bool digits = !item.empty() && item.size() <= 8 &&
                              item.find_first_not_of("0123456789") == std::string::npos;
          const unsigned long value = digits ? std::stoul(item) : 0;
          if (!digits || value < pipeline::smallest_sample || value > pipeline::largest_sample)
            throw rundir::InputError("--sizes " + rundir::printable(text) + ": item " +
                                     std::to_string(sizes.size() + 1) + " is '" + rundir::printable(item) +
                                     "' (expected whole numbers of disks in " +
                                     std::to_string(pipeline::smallest_sample) + ".." +
                                     std::to_string(pipeline::largest_sample) +
                                     " (Sample/particles' range), comma separated, e.g. 300,1133,4000)");
          sizes.push_back(unsigned(value));
          if (end == std::string::npos)
            return sizes;
          start = end + 1;
        }
    }

    /// --threads N on a command that runs the DEM: N >= 1; absent: every core.
    void add_threads_option(CLI::App *command, unsigned &threads)
    {
      command
        ->add_option("--threads", threads,
                     "Threads of the DEM's loops (default: every core; the results have the same bits "
                     "for any count)")
        ->check(CLI::Range(1u, 1024u));
    }
  } // namespace

  int run_command_line(const int argc, const char *const *argv, std::ostream &out, std::ostream &err)
  {
    CLI::App app{"swellcheck: verification of a bonded-disk DEM against continuum theory "
                 "for particle swelling and shrinkage (El Youssoufi, Delenne & Radjai 2005)",
                 "swellcheck"};
    app.footer(scenes_footer());
    app.set_version_flag("--version", rundir::version_text());
    app.require_subcommand(1, 1);
    // A command-line error is one line: what is wrong, and where help is.
    app.failure_message([](const CLI::App *, const CLI::Error &error) {
      return "swellcheck: error: " + rundir::printable(error.what(), 400) + " (see swellcheck --help)\n";
    });

    std::string format = "prm";
    auto *params = app.add_subcommand(
      "params", "Print every parameter of a scene with its value, default, range and documentation");
    std::string params_scene;
    params->add_option("SCENE", params_scene, "Built-in scene name or scene file")->required();
    params->add_option("--format", format, "Output format")
      ->check(CLI::IsMember({"prm", "json"}))
      ->capture_default_str();

    unsigned threads = 0; // every core
    std::vector<std::string> scene_overrides;
    const auto add_set_option = [&scene_overrides](CLI::App *command) {
      command->add_option("--set", scene_overrides,
                          "Section/key=value set over the scene's value (repeatable), e.g. "
                          "--set Integration/method=quasi-static");
    };
    SceneArguments prepare_arguments, dem_arguments, continuum_arguments;
    auto *prepare = app.add_subcommand("prepare", "Build the bonded sample of a scene");
    add_scene_arguments(prepare, prepare_arguments);
    add_threads_option(prepare, threads);
    auto *dem = app.add_subcommand("dem", "Run the discrete-element simulation of a scene");
    add_scene_arguments(dem, dem_arguments);
    add_threads_option(dem, threads);
    add_set_option(dem);
    add_set_option(prepare);
    auto *continuum =
      app.add_subcommand("continuum", "Solve the continuum models: closed forms and FE solve");
    add_scene_arguments(continuum, continuum_arguments);
    add_set_option(continuum);

    SceneArguments export_arguments;
    std::string    export_engine;
    auto *export_command = app.add_subcommand(
      "export", "Write a scene for another DEM engine: ENGINE's script that runs the scene on its sample and "
                "writes the DEM contract's files (docs/dem-contract.md)");
    export_command->add_option("ENGINE", export_engine, "The engine")->required()->check(CLI::IsMember({"yade"}));
    add_scene_arguments(export_command, export_arguments);

    SceneArguments           import_arguments;
    std::string              import_engine;
    pipeline::LammpsImport   lammps_import;
    auto *import_command = app.add_subcommand(
      "import", "Read another engine's run into the DEM contract (DIR/SCENE-ENGINE/): LAMMPS dumps (dump custom "
                "of the particles, dump local of the bonds); the first frame is the sample");
    import_command->add_option("ENGINE", import_engine, "The engine")->required()->check(CLI::IsMember({"lammps"}));
    add_scene_arguments(import_command, import_arguments);
    import_command->add_option("--atoms", lammps_import.atoms, "dump custom file: id x y diameter (or radius)")
      ->required();
    import_command->add_option("--bonds", lammps_import.bonds, "dump local file of the bonds, same timesteps")
      ->required();
    import_command->add_option("--time-step", lammps_import.time_step, "the deck's timestep")->required();
    import_command->add_option("--log", lammps_import.log, "log.lammps (names the LAMMPS version)");
    import_command
      ->add_option("--bond-columns", lammps_import.bond_columns,
                   "what each bond column holds: i, j, dist, force, fx, fy or skip")
      ->delimiter(',')
      ->capture_default_str();

    std::string lesson_out = "runs";
    auto *lesson = app.add_subcommand(
      "lesson", "Run the lesson's small scenes and write the teaching page DIR/lesson/index.html");
    lesson->add_option("--out", lesson_out, "Run directory; the lesson goes to DIR/lesson/")->capture_default_str();

    std::string compare_dir, report_dir;
    auto *compare = app.add_subcommand("compare", "Fits and checks on a finished run; writes summary.json");
    compare->add_option("DIR", compare_dir, "Run directory (DIR/SCENE, or DIR holding scenes)")
      ->required();
    std::string compare_against;
    compare->add_option("--against", compare_against,
                        "swellcheck's own compared run of the same scene and sample (DIR/SCENE): DIR/SCENE, run "
                        "by another engine, is set beside it (engines.json, the report's side-by-side section)");
    auto *report = app.add_subcommand("report", "Write the HTML report of a finished run");
    report->add_option("DIR", report_dir, "Run directory (DIR/SCENE, or DIR holding scenes)")
      ->required();

    std::vector<std::string> verify_scenes;
    std::string              verify_out = "runs";
    auto *verify = app.add_subcommand(
      "verify", "Run every stage for each scene (default: paper-swelling, paper-shrinkage and single-particle, the paper Fig. 2)");
    verify->add_option("SCENE", verify_scenes, "Built-in scene names or scene files");
    verify->add_option("--out", verify_out, "Run directory")->capture_default_str();
    add_threads_option(verify, threads);
    add_set_option(verify);
    unsigned verify_jobs = 0; // every core
    verify
      ->add_option("--jobs", verify_jobs,
                   "Scenes run side by side, each in its own process (default: as many as cores, at most "
                   "the scenes; 1: one after another)")
      ->check(CLI::Range(1u, 256u));
    // One scene of a side-by-side verify (verify_side_by_side.h): its place
    // in the progress lines, and no run index. Not for people: hidden.
    std::string verify_part;
    verify->add_option("--part", verify_part, "")->group("");
    pipeline::VerifyOptions verify_options;
    verify
      ->add_option("--engine", verify_options.engine,
                   "DEM engine: swellcheck, or yade, which runs each scene by YADE too (DIR/SCENE-yade, on "
                   "swellcheck's sample) and sets the two side by side")
      ->check(CLI::IsMember({"swellcheck", "yade"}))
      ->capture_default_str();
    verify->add_flag("--require-reproduction", verify_options.require_reproduction,
                     "Count the reproduction table in the exit status: exit 1 if a claim of the "
                     "paper is not reproduced (by default only the verification checks decide)");

    std::string study_name, study_out = "runs";
    auto *study = app.add_subcommand("study", "Sweeps: accuracy against cost, stability maps, "
                                              "model adequacy, ensembles");
    study->add_option("NAME", study_name, "Study")->required()->check(CLI::IsMember(study_names()));
    study->add_option("--out", study_out, "Run directory")->capture_default_str();
    add_threads_option(study, threads);
    add_set_option(study);
    // Read whole, so that an empty item ("300,,1133", which CLI11's
    // delimiter drops) is refused instead of ignored; Sample/particles' range.
    std::string           study_sizes_text;
    std::vector<unsigned> study_sizes;
    study->add_option("--sizes", study_sizes_text,
                      "Sample sizes (disks, comma separated, each in Sample/particles' range " +
                        std::to_string(pipeline::smallest_sample) + ".." +
                        std::to_string(pipeline::largest_sample) +
                        ") of work-precision's and ensemble's size sweeps (defaults 300,1133,4000,20000 "
                        "and 300,1133,4000)");
    bool study_resume = false;
    study->add_flag("--resume", study_resume,
                    "ensemble: read back each member that finished earlier in --out for the same parameters "
                    "(its used.prm) instead of running it again");

    // An unknown command is named (CLI11 would only say that one is required).
    if (argc >= 2 && argv[1][0] != '-')
      {
        const auto commands = app.get_subcommands([](const CLI::App *) { return true; });
        const bool known    = std::any_of(commands.begin(), commands.end(),
                                          [&](const CLI::App *c) { return c->get_name() == argv[1]; });
        if (!known)
          {
            std::string names;
            for (const auto *c : commands)
              names += (names.empty() ? "" : ", ") + c->get_name();
            err << "swellcheck: error: unknown command '" << rundir::printable(argv[1]) << "' (expected one of: "
                << names << "; see swellcheck --help)\n";
            return rundir::exit_status::bad_input;
          }
      }
    try
      {
        app.parse(argc, argv);
      }
    catch (const CLI::ParseError &error)
      {
        const int status = app.exit(error, out, err);
        return status == 0 ? rundir::exit_status::success : rundir::exit_status::bad_input;
      }

    pipeline::use_threads(threads);
    pipeline::use_scene_overrides(scene_overrides);
    try
      {
        if (params->parsed())
          {
            const pipeline::Scene scene = pipeline::Scene::load(params_scene);
            scene.print(out, format == "json" ? pipeline::ParameterFormat::json : pipeline::ParameterFormat::prm);
          }
        else if (prepare->parsed())
          pipeline::run_prepare_stage(pipeline::begin_scene_run(prepare_arguments.scene, prepare_arguments.out, err));
        else if (dem->parsed())
          pipeline::run_dem_stage(pipeline::begin_scene_run(dem_arguments.scene, dem_arguments.out, err));
        else if (continuum->parsed())
          pipeline::run_continuum_stage(
            pipeline::begin_scene_run(continuum_arguments.scene, continuum_arguments.out, err));
        else if (export_command->parsed())
          {
            // The script and, beside it, the continuum solution that compare
            // needs once YADE has run it.
            const pipeline::SceneRun run = pipeline::begin_scene_run(
              export_arguments.scene, export_arguments.out, err, pipeline::engine_run_name("", "yade"));
            pipeline::run_export_yade_stage(run);
            pipeline::run_continuum_stage(run);
          }
        else if (import_command->parsed())
          pipeline::run_lammps_import(pipeline::begin_scene_run(import_arguments.scene, import_arguments.out, err,
                                                                pipeline::engine_run_name("", "lammps")),
                                      lammps_import);
        else if (lesson->parsed())
          return pipeline::run_lesson(lesson_out, err);
        else if (compare->parsed())
          {
            bool pass = true;
            const auto directories = pipeline::scene_directories(compare_dir);
            if (!compare_against.empty() && directories.size() != 1)
              throw rundir::InputError("--against " + rundir::printable(compare_against, 400) + ": compare one run "
                                       "directory DIR/SCENE with it, not " + std::to_string(directories.size()));
            if (!compare_against.empty() &&
                !std::filesystem::is_regular_file(std::filesystem::path(compare_against) / "summary.json"))
              throw rundir::InputError("--against " + rundir::printable(compare_against, 400) +
                                       ": not a compared run directory (no summary.json; run `swellcheck "
                                       "verify SCENE` or `swellcheck compare` on it first)");
            for (const auto &dir : directories)
              pass = pipeline::run_compare_stage(dir, err) && pass;
            if (!compare_against.empty())
              pass = pipeline::run_side_by_side_stage(compare_against, directories.front(), err) && pass;
            return pass ? rundir::exit_status::success : rundir::exit_status::failure;
          }
        else if (report->parsed())
          pipeline::run_reports(report_dir);
        else if (verify->parsed())
          {
            if (verify_scenes.empty())
              verify_scenes = {"paper-swelling", "paper-shrinkage", "single-particle"};
            if (!verify_part.empty())
              {
                unsigned part = 0, parts = 0;
                char     extra = 0;
                if (verify_part.find_first_not_of("0123456789/") != std::string::npos ||
                    std::sscanf(verify_part.c_str(), "%u/%u%c", &part, &parts, &extra) != 2 || part == 0 ||
                    part > parts)
                  throw rundir::InputError("--part " + rundir::printable(verify_part) + ": expected I/N");
                verify_options.write_index = false;
                verify_options.first_label = part;
                verify_options.label_total = parts;
                return pipeline::run_verify(verify_scenes, verify_out, err, verify_options);
              }
            return run_verify_side_by_side(verify_scenes, verify_out, err, verify_options,
                                           verify_jobs ? verify_jobs : pipeline::available_cores(), threads);
          }
        else if (study->parsed())
          {
            // CLI11 has restricted the name to the table's.
            if (study->count("--sizes") > 0)
              study_sizes = parse_sizes(study_sizes_text);
            if (study_resume && study_name != "ensemble")
              throw rundir::InputError("--resume: only `study ensemble` reads finished members back (not " +
                                       study_name + ")");
            rundir::require_writable_directory(study_out, "--out");
            return studies_by_name().at(study_name)(study_out, err, study_sizes, study_resume);
          }
        return rundir::exit_status::success;
      }
    catch (const rundir::InputError &error)
      {
        err << "swellcheck: error: " << rundir::printable(error.what(), 4000) << '\n';
        return rundir::exit_status::bad_input;
      }
    catch (const std::filesystem::filesystem_error &error)
      {
        // A file the run needed could not be made or read: say which, in words.
        err << "swellcheck: failed: " << rundir::printable(error.path1().string(), 4000) << ": "
            << error.code().message() << '\n';
        return rundir::exit_status::failure;
      }
    catch (const rundir::NotBuiltYet &error)
      {
        err << "swellcheck: " << error.what() << '\n';
        return rundir::exit_status::not_built_yet;
      }
    catch (const std::exception &error)
      {
        err << "swellcheck: failed: " << rundir::printable(error.what(), 4000) << '\n';
        return rundir::exit_status::failure;
      }
  }
} // namespace swellcheck::app
