// Scenes: every parameter of a run, declared once in a deal.II
// ParameterHandler (type, range, one line of documentation), grouped in the
// subsections Sample, Contact, Loading, Integration, Continuum, Compare and
// Output. A scene is a built-in name or a .prm / .json file that overrides
// the defaults.
#pragma once

#include "compare/parameters.h"
#include "continuum/parameters.h"
#include "dem/parameters.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace swellcheck::pipeline
{
  /// Parameters of the output that are not the modules' business.
  struct OutputParameters
  {
    bool write_vtu = true; ///< VTU + PVD snapshots beside the CSV ones
  };

  /// A declared entry: where it lives and what it means.
  /// The most DEM snapshots a scene may ask for (each is a pair of files).
  inline constexpr std::size_t largest_snapshot_count = 10000;

  /// Sample/particles' range (scene_schema.cc), which `study --sizes` shares.
  inline constexpr unsigned smallest_sample = 200, largest_sample = 10000000;

  struct ParameterEntry
  {
    std::string section;
    std::string name;
    std::string default_value;
    std::string pattern; ///< the pattern's description, e.g. [Double 0...1]
    std::string documentation;
  };

  /// A built-in scene and what it shows.
  struct BuiltinScene
  {
    std::string name;
    std::string summary;
    std::string overrides; ///< PRM text applied over the defaults
  };

  enum class ParameterFormat
  {
    prm,
    json
  };

  class Scene
  {
  public:
    /// Loads a built-in scene by name, or a .prm / .json scene file.
    /// Throws InputError naming the file, the line or key and what was
    /// expected.
    static Scene load(const std::string &name_or_path);
    /// The same with the values of `overrides` set over the scene's, each
    /// "Section/key=value" (the command line's --set), before the scene's
    /// rules are checked; a key the scene has not, or a value outside its
    /// pattern, is refused naming the override.
    static Scene load(const std::string &name_or_path, const std::vector<std::string> &overrides);

    static const std::vector<BuiltinScene> &builtin_scenes();
    /// Every declared entry, in declaration order.
    static std::vector<ParameterEntry> declared_entries();

    Scene(Scene &&) noexcept;
    Scene &operator=(Scene &&) noexcept;
    ~Scene();

    /// The run-directory name: the built-in name, or the file's stem.
    const std::string &name() const { return name_; }
    /// "built-in" or the path of the scene file.
    const std::string &source() const { return source_; }

    dem::Parameters       dem_parameters() const;
    continuum::Parameters continuum_parameters() const;
    compare::Parameters   compare_parameters() const;
    OutputParameters      output_parameters() const;

    /// The raw value of an entry (for reports), e.g. get("Loading", "swelling rate").
    std::string get(const std::string &section, const std::string &name) const;

    /// Every parameter with its value, default, range and documentation.
    void print(std::ostream &out, ParameterFormat format) const;
    /// The text of used.prm: a scene file that reproduces this scene.
    std::string used_prm() const;

  private:
    Scene(std::string name, std::string source);

    std::string                              name_;
    std::string                              source_;
    std::unique_ptr<dealii::ParameterHandler> prm_;
  };
} // namespace swellcheck::pipeline
