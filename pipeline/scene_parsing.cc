// Reading a scene: a built-in name, a .prm file (deal.II's own parser) or a
// .json file (checked key by key here); every error becomes one InputError
// naming the file, the key or line, and what was expected.
#include "pipeline/scene.h"
#include "pipeline/scene_schema.h"
#include "pipeline/scene_text.h"

#include "continuum/parameters.h"
#include "dem/parameters.h"
#include "rundir/errors.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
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
      nlohmann::json document;
      try
        {
          document = nlohmann::json::parse(read_json_scene_text(file));
        }
      catch (const nlohmann::json::exception &error)
        {
          // nlohmann's text without its "[json.exception.parse_error.101]" tag.
          static const std::regex tag(R"(\[json\.exception\.[a-z_]+\.[0-9]+\] ?)");
          throw rundir::InputError(file + ": not valid JSON (" +
                                   std::regex_replace(one_line(error.what()), tag, "") + ")");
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
            throw rundir::InputError(file + ": '" + rundir::printable(section) +
                             "' is not a subsection of a scene (expected an object named "
                             "Sample, Contact, Loading, Integration, Continuum, Compare or Output)");
          for (const auto &[name, raw] : keys.items())
            {
              const auto entry =
                std::find_if(entries.begin(), entries.end(), [&](const ParameterEntry &e) {
                  return e.section == section && e.name == name;
                });
              if (entry == entries.end())
                throw rundir::InputError(file + ": " + rundir::printable(section) + "/" + rundir::printable(name) +
                                 " is not a declared parameter (see `swellcheck params "
                                 "paper-swelling` for every key)");
              const nlohmann::json &value =
                raw.is_object() && raw.contains("value") ? raw.at("value") : raw;
              std::string text;
              if (value.is_string())
                {
                  text = value.get<std::string>();
                  if (std::any_of(text.begin(), text.end(), [](const char c) {
                        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '{' || c == '}';
                      }))
                    throw rundir::InputError(file + ": " + rundir::printable(section) + "/" + rundir::printable(name) + " = '" +
                                             rundir::printable(text) +
                                             "': a value holds no control characters and no braces");
                }
              else if (value.is_boolean())
                text = value.get<bool>() ? "true" : "false";
              else if (value.is_number())
                text = value.dump();
              else
                throw rundir::InputError(file + ": " + rundir::printable(section) + "/" + rundir::printable(name) +
                                 ": expected a string, number or bool matching " + entry->pattern);
              try
                {
                  prm.enter_subsection(section);
                  prm.set(name, text);
                  prm.leave_subsection();
                }
              catch (const dealii::ExceptionBase &)
                {
                  throw rundir::InputError(file + ": " + rundir::printable(section) + "/" + rundir::printable(name) + " = '" + text +
                                   "': expected " + entry->pattern);
                }
            }
        }
    }

    // A key given a value where that value changes nothing is refused by
    // name: a user's setting is either used or reported, never dropped.
    // (Only values other than the default count: a printed `params` file
    // sets every key to its default and stays a valid scene.)
    void refuse_keys_without_effect(const Scene &scene, const std::string &file)
    {
      std::map<std::string, std::string> defaults;
      for (const auto &entry : Scene::declared_entries())
        defaults[entry.section + "/" + entry.name] = entry.default_value;
      const auto changed = [&](const std::string &section, const std::string &name) {
        const std::string value = scene.get(section, name), fallback = defaults.at(section + "/" + name);
        if (value == fallback)
          return false;
        try
          {
            return std::stod(value) != std::stod(fallback); // 1e-3 and 0.001 are one value
          }
        catch (const std::exception &)
          {
            return true;
          }
      };
      const auto refuse = [&](const std::string &key, const std::string &why) {
        throw rundir::InputError(file + ": " + key + " = '" + scene.get(key.substr(0, key.find('/')),
                                                                         key.substr(key.find('/') + 1)) +
                                 "' has no effect: " + why);
      };
      // (Continuum/R0 stays: DESIGN.md section 3 makes it the radius of a
      // continuum run without a sample. E and nu only matter in a
      // continuum-only run before any dem run, and use sample moduli = false
      // says so plainly.)
      if (scene.get("Continuum", "use sample moduli") == "true")
        for (const auto *name : {"E", "Poisson ratio"})
          if (changed("Continuum", name))
            refuse(std::string("Continuum/") + name,
                   "with Continuum/use sample moduli = true the sample's own value replaces it as "
                   "soon as the sample has been measured (dem/elastic_test.json: every verify and "
                   "dem run); set use sample moduli = false to use it, or remove it");
      if (scene.get("Loading", "swelling field") != "single-particle" && changed("Loading", "particle"))
        refuse("Loading/particle", "only the single-particle swelling field swells one chosen particle "
                                   "(Loading/swelling field = " + scene.get("Loading", "swelling field") + ")");
      if (scene.get("Integration", "end condition") != "crack through" &&
          changed("Integration", "crack through centre radius"))
        refuse("Integration/crack through centre radius",
               "it is read only with Integration/end condition = crack through (it is " +
                 scene.get("Integration", "end condition") + ")");
      if (scene.get("Continuum", "time integrator") == "ida" && changed("Continuum", "integrator order"))
        refuse("Continuum/integrator order", "IDA chooses its own order (Continuum/time integrator = ida)");
      if (scene.get("Continuum", "time integrator") == "ida")
        for (const auto *name : {"fixed step size", "minimum step size"})
          if (changed("Continuum", name))
            refuse(std::string("Continuum/") + name,
                   "it is an ARKode setting; deal.II 9.4's IDA wrapper does not pass it on "
                   "(Continuum/time integrator = ida)");
    }
  } // namespace

  Scene Scene::load(const std::string &name_or_path)
  {
    return load(name_or_path, {});
  }

  Scene Scene::load(const std::string &name_or_path, const std::vector<std::string> &overrides)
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
      if (fs::is_directory(path))
        throw rundir::InputError(file + ": is a directory (expected a .prm or .json scene file)");
      if (!fs::is_regular_file(path))
        throw rundir::InputError(file + ": no such scene file (expected a readable .prm or .json file)");
      check_run_name(path.stem().string(), file);
      return Scene(path.stem().string(), name_or_path);
    }();

    // deal.II numbers the lines of the expanded text it was given: the
    // message names the file and line they came from.
    ExpandedPrm expanded;
    const auto  located = [&](std::string message) {
      static const std::regex line_of_file(R"(Line <(\d+)> of file <[^>:]*>?:?)");
      std::smatch             match;
      if (!expanded.origins.empty() && std::regex_search(message, match, line_of_file))
        message = match.prefix().str() + expanded.where(unsigned(std::stoul(match[1].str()))) + ":" +
                  match.suffix().str();
      return message;
    };

    try
      {
        if (builtin != Scene::builtin_scenes().end())
          scene.prm_->parse_input_from_string(builtin->overrides, file);
        else if (extension == ".prm")
          {
            expanded = expand_prm(path);
            scene.prm_->parse_input_from_string(expanded.text, file);
          }
        else
          parse_json_scene(*scene.prm_, name_or_path);
      }
    catch (const rundir::InputError &)
      {
        throw;
      }
    catch (const dealii::ExceptionBase &error)
      {
        std::string message = located(deal_ii_message(error));
        if (message.find(file) == std::string::npos)
          message = file + ": " + message;
        throw rundir::InputError(message);
      }
    catch (const std::exception &error)
      {
        throw rundir::InputError(file + ": " + one_line(error.what()));
      }
    for (const std::string &item : overrides)
      {
        const std::size_t slash = item.find('/'), equals = item.find('=');
        if (slash == std::string::npos || equals == std::string::npos || slash == 0 || equals < slash + 2)
          throw rundir::InputError("--set " + rundir::printable(item, 200) +
                                   ": expected Section/key=value, e.g. Integration/method=quasi-static");
        const std::string section = item.substr(0, slash), key = item.substr(slash + 1, equals - slash - 1);
        const std::string value = item.substr(equals + 1);
        try
          {
            scene.prm_->enter_subsection(section);
            scene.prm_->set(key, value);
            scene.prm_->leave_subsection();
          }
        catch (const dealii::ExceptionBase &error)
          {
            throw rundir::InputError("--set " + rundir::printable(item, 200) + ": " + section + "/" + key +
                                     " is not a scene key, or '" + rundir::printable(value, 100) +
                                     "' is not one of its values (swellcheck params SCENE lists them): " +
                                     deal_ii_message(error));
          }
      }
    if (!overrides.empty())
      file += " with --set";
    refuse_keys_without_effect(scene, file);
    // The modules' own rules, at once: a scene that a stage would refuse
    // is refused before the first stage writes anything.
    try
      {
        dem::validate(scene.dem_parameters());
        continuum::validate(scene.continuum_parameters());
      }
    catch (const rundir::InputError &error)
      {
        throw rundir::InputError(file + ": " + error.what());
      }
    catch (const std::invalid_argument &error)
      {
        throw rundir::InputError(file + ": " + one_line(error.what()));
      }
    catch (const dealii::ExceptionBase &error)
      {
        throw rundir::InputError(file + ": " + deal_ii_message(error));
      }
    return scene;
  }
} // namespace swellcheck::pipeline
