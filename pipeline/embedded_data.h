// Data files compiled into the swellcheck binary: the embedded default
// sample, so that `swellcheck verify` starts without preparing one, and the
// YADE script template.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace swellcheck::pipeline
{
  /// The text of an embedded file, e.g. "paper-sample/particles.csv", or
  /// nothing if no file of that name was embedded.
  std::optional<std::string_view> embedded_file(const std::string &name);

  /// The YADE script template, "yade/run_scene.py" (pipeline/yade_engine.h).
  std::optional<std::string_view> embedded_yade_file(const std::string &name);
} // namespace swellcheck::pipeline
