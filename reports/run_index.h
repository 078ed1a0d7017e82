// The pages over every scene of a run directory DIR: DIR/index.html (the
// verdict of each scene, with a link to its report) and DIR/checks.xml
// (every scene's checks as JUnit XML), both from each DIR/SCENE/summary.json.
#pragma once

#include "reports/junit_report.h"

#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::reports
{
  /// What the index says of one scene.
  struct SceneEntry
  {
    std::string scene;           ///< the directory's name
    bool        has_summary = false;
    std::string verdict;         ///< summary.json's, "" without one
    std::size_t checks = 0, failed_checks = 0;
    std::size_t claims = 0, reproduced = 0; ///< the paper's numbers, and how many reproduced
    bool        has_report = false; ///< SCENE/report/index.html exists
  };

  /// Reads the checks of DIR/SCENE/summary.json (InputError naming the file
  /// if one is malformed). Scenes without summary.json have no checks.
  SceneChecks read_scene_checks(const std::filesystem::path &scene_directory);
  /// The reproduction table of DIR/SCENE/summary.json (none without one).
  SceneClaims read_scene_claims(const std::filesystem::path &scene_directory);

  /// DIR/index.html and DIR/checks.xml over `scene_directories` (each a
  /// subdirectory of `dir`).
  void write_run_index(const std::filesystem::path              &dir,
                       const std::vector<std::filesystem::path> &scene_directories);

  /// The HTML of DIR/index.html.
  std::string run_index_html(const std::vector<SceneEntry> &scenes);
} // namespace swellcheck::reports
