// Reading a scene: a built-in name, a .prm file (deal.II's own parser) or a
// .json file (checked key by key here); every error becomes one InputError
// naming the file, the key or line, and what was expected.
#include "pipeline/scene.h"
#include "pipeline/scene_schema.h"

#include "rundir/errors.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swellcheck::pipeline
{
  namespace
  {
    using dealii::ParameterHandler;

    // deal.II's messages span several indented lines; a user gets one.
    std::string one_line(const std::string &text)
    {
      std::string out;
      bool        space = false;
      for (const char c : text)
        {
          if (std::isspace(static_cast<unsigned char>(c)))
            space = !out.empty();
          else
            {
              if (space)
                out += ' ';
              out += c;
              space = false;
            }
        }
      return out;
    }

    std::string deal_ii_message(const dealii::ExceptionBase &error)
    {
      std::ostringstream info;
      error.print_info(info);
      return one_line(info.str());
    }

    // Reads a JSON scene: {"Section": {"key": value}}, where a value is a
    // string, number or bool, or {"value": ...} as `params --format json`
    // writes it. Every key is checked against the declaration, so a message
    // can name the key and what it expects.
    void parse_json_scene(ParameterHandler &prm, const std::string &file)
    {
      std::ifstream in(file);
      if (!in)
        throw rundir::InputError(file + ": cannot be opened for reading");
      nlohmann::json document;
      try
        {
          document = nlohmann::json::parse(in);
        }
      catch (const nlohmann::json::parse_error &error)
        {
          throw rundir::InputError(file + ": not valid JSON (" + one_line(error.what()) + ")");
        }
      if (!document.is_object())
        throw rundir::InputError(file + ": expected a JSON object of subsections (Sample, Contact, ...)");

      const auto entries = Scene::declared_entries();
      for (const auto &[section, keys] : document.items())
        {
          const bool known_section =
            std::any_of(entries.begin(), entries.end(),
                        [&](const ParameterEntry &e) { return e.section == section; });
          if (!known_section || !keys.is_object())
            throw rundir::InputError(file + ": '" + section +
                             "' is not a subsection of a scene (expected an object named "
                             "Sample, Contact, Loading, Integration, Continuum, Compare or Output)");
          for (const auto &[name, raw] : keys.items())
            {
              const auto entry =
                std::find_if(entries.begin(), entries.end(), [&](const ParameterEntry &e) {
                  return e.section == section && e.name == name;
                });
              if (entry == entries.end())
                throw rundir::InputError(file + ": " + section + "/" + name +
                                 " is not a declared parameter (see `swellcheck params "
                                 "paper-swelling` for every key)");
              const nlohmann::json &value =
                raw.is_object() && raw.contains("value") ? raw.at("value") : raw;
              std::string text;
              if (value.is_string())
                text = value.get<std::string>();
              else if (value.is_boolean())
                text = value.get<bool>() ? "true" : "false";
              else if (value.is_number())
                text = value.dump();
              else
                throw rundir::InputError(file + ": " + section + "/" + name +
                                 ": expected a string, number or bool matching " + entry->pattern);
              try
                {
                  prm.enter_subsection(section);
                  prm.set(name, text);
                  prm.leave_subsection();
                }
              catch (const dealii::ExceptionBase &)
                {
                  throw rundir::InputError(file + ": " + section + "/" + name + " = '" + text +
                                   "': expected " + entry->pattern);
                }
            }
        }
    }
  } // namespace

  Scene Scene::load(const std::string &name_or_path)
  {
    namespace fs = std::filesystem;
    const auto builtin = std::find_if(Scene::builtin_scenes().begin(), Scene::builtin_scenes().end(),
                                      [&](const BuiltinScene &s) { return s.name == name_or_path; });
    const fs::path path(name_or_path);
    const std::string extension = path.extension().string();

    std::string file;
    Scene       scene = [&]() {
      if (builtin != Scene::builtin_scenes().end())
        {
          file = "built-in scene " + builtin->name;
          return Scene(builtin->name, "built-in");
        }
      file = name_or_path;
      if (extension != ".prm" && extension != ".json")
        {
          if (fs::exists(path))
            throw rundir::InputError(file + ": expected a scene file ending in .prm or .json");
          throw rundir::InputError("unknown scene '" + name_or_path + "': expected a built-in scene (" +
                           builtin_scene_names() + ") or a path to a .prm or .json file");
        }
      if (!fs::is_regular_file(path))
        throw rundir::InputError(file + ": no such scene file (expected a readable .prm or .json file)");
      return Scene(path.stem().string(), name_or_path);
    }();

    try
      {
        if (builtin != Scene::builtin_scenes().end())
          scene.prm_->parse_input_from_string(builtin->overrides, file);
        else if (extension == ".prm")
          scene.prm_->parse_input(name_or_path);
        else
          parse_json_scene(*scene.prm_, name_or_path);
      }
    catch (const rundir::InputError &)
      {
        throw;
      }
    catch (const dealii::ExceptionBase &error)
      {
        std::string message = deal_ii_message(error);
        if (message.find(file) == std::string::npos)
          message = file + ": " + message;
        throw rundir::InputError(message);
      }
    catch (const std::exception &error)
      {
        throw rundir::InputError(file + ": " + one_line(error.what()));
      }
    return scene;
  }
} // namespace swellcheck::pipeline
