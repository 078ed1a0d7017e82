// A loaded scene: its ParameterHandler, the raw values and the printed forms
// (params, used.prm). The schema, the built-in scenes, the parsing and the
// mapping to the modules are each a file of their own (scene_*.cc,
// builtin_scenes.cc).
#include "pipeline/scene.h"
#include "pipeline/scene_schema.h"

#include <deal.II/base/parameter_handler.h>

#include <sstream>

namespace swellcheck::pipeline
{
  using dealii::ParameterHandler;

  Scene::Scene(std::string name, std::string source)
    : name_(std::move(name))
    , source_(std::move(source))
    , prm_(std::make_unique<ParameterHandler>())
  {
    declare_parameters(*prm_);
  }

  Scene::Scene(Scene &&) noexcept = default;
  Scene &Scene::operator=(Scene &&) noexcept = default;
  Scene::~Scene()                            = default;

  std::string Scene::get(const std::string &section, const std::string &name) const
  {
    return prm_->get({section}, name);
  }

  void Scene::print(std::ostream &out, const ParameterFormat format) const
  {
    if (format == ParameterFormat::json)
      {
        prm_->print_parameters(out, ParameterHandler::JSON);
        return;
      }
    // PRM written here rather than by deal.II, whose PRM style leaves out
    // the ranges: each entry with its documentation, range and default.
    std::string section;
    for (const auto &entry : declared_entries())
      {
        if (entry.section != section)
          {
            if (!section.empty())
              out << "end\n\n";
            section = entry.section;
            out << "subsection " << section << '\n';
          }
        out << "  # " << entry.documentation << '\n'
            << "  # range: " << entry.pattern << "; default: "
            << (entry.default_value.empty() ? "(empty)" : entry.default_value) << '\n'
            << "  set " << entry.name << " = " << prm_->get({section}, entry.name) << "\n\n";
      }
    if (!section.empty())
      out << "end\n";
  }

  std::string Scene::used_prm() const
  {
    std::ostringstream out;
    out << "# swellcheck scene '" << name_ << "' (" << source_ << ")\n"
        << "# Every parameter of the run; this file is itself a scene:\n"
        << "#   swellcheck dem used.prm --out DIR\n";
    print(out, ParameterFormat::prm);
    return out.str();
  }
} // namespace swellcheck::pipeline
