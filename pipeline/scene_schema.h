// The scene schema (scene_schema.cc): the one declaration of every scene key,
// walked by the ParameterHandler of a Scene and by Scene::declared_entries().
#pragma once

#include <functional>
#include <string>

namespace dealii
{
  class ParameterHandler;
  namespace Patterns
  {
    class PatternBase;
  }
} // namespace dealii

namespace swellcheck::pipeline
{
  using DeclareEntry = std::function<void(const std::string &section, const std::string &name,
                                          const std::string &default_value,
                                          const dealii::Patterns::PatternBase &pattern,
                                          const std::string &documentation)>;

  /// Calls `entry` once for every key, in declaration order.
  void declare_scene_schema(const DeclareEntry &entry);

  /// Declares every key in `prm`.
  void declare_parameters(dealii::ParameterHandler &prm);

  /// The built-in names, comma separated (for messages).
  std::string builtin_scene_names();
} // namespace swellcheck::pipeline
