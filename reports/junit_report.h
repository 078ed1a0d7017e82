// Every check of every scene as one JUnit XML file (DIR/checks.xml), so that
// CI systems list them like tests.
#pragma once

#include "compare/check.h"
#include "compare/reproduction.h"

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace swellcheck::reports
{
  /// (scene, its checks) for each scene.
  using SceneChecks = std::pair<std::string, std::vector<compare::Check>>;

  /// (scene, the paper's numbers against it) for each scene.
  using SceneClaims = std::pair<std::string, std::vector<compare::Claim>>;

  /// A test suite of checks per scene, and one "SCENE reproduction" per
  /// scene with claims: a claim not reproduced is <skipped> (it does not
  /// decide the exit status), with its reason.
  void write_junit_report(std::ostream &out, const std::vector<SceneChecks> &scenes,
                          const std::vector<SceneClaims> &claims = {});

  /// Text with &, <, >, " and ' escaped for XML.
  std::string xml_escape(const std::string &text);
} // namespace swellcheck::reports
