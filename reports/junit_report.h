// Every check of every scene as one JUnit XML file (DIR/checks.xml), so that
// CI systems list them like tests.
#pragma once

#include "compare/check.h"

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace swellcheck::reports
{
  /// (scene, its checks) for each scene.
  using SceneChecks = std::pair<std::string, std::vector<compare::Check>>;

  void write_junit_report(std::ostream &out, const std::vector<SceneChecks> &scenes);

  /// Text with &, <, >, " and ' escaped for XML.
  std::string xml_escape(const std::string &text);
} // namespace swellcheck::reports
