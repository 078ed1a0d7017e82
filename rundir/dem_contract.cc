#include "rundir/dem_contract.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace swellcheck::rundir
{
  const std::vector<ContractFile> &dem_contract_files()
  {
    static const std::vector<ContractFile> files = {
      {"run.json", {"engine", "engine_version", "dem_contract"}},
      {"series.csv", {"t", "max_tensile_force", "mean_tensile_force"}},
      {"breaks.csv", {"t", "i", "j", "x", "y", "r_over_R"}},
      {"snapshots.csv", {"t", "R", "particles", "contacts"}},
      {"snapshot particles", {"id", "x", "y", "D"}},
      {"snapshot contacts",
       {"i", "j", "bonded", "normal_force", "force_x", "force_y", "contact_x", "contact_y", "branch_x", "branch_y"}},
      // Optional: compare computes it when missing (docs/dem-contract.md).
      {"elastic_test.json", {"strain", "boundary_width", "control_radius", "bulk", "shear", "youngs", "poisson"}},
    };
    return files;
  }

  const std::vector<std::string> &contract_columns(const std::string &name)
  {
    for (const auto &file : dem_contract_files())
      if (file.name == name)
        return file.required;
    throw std::logic_error("contract_columns: no contract file '" + name + "'");
  }

  namespace
  {
    // The header line of a CSV file, split at commas (a snapshot file's
    // rows are read later, by the reader that needs them).
    std::vector<std::string> csv_header(const std::filesystem::path &path)
    {
      std::ifstream in(path, std::ios::binary);
      if (!in)
        throw InputError(path.string() + ": missing or unreadable (the DEM contract asks for it, "
                                         "docs/dem-contract.md)");
      std::string line;
      std::getline(in, line);
      if (!line.empty() && line.back() == '\r')
        line.pop_back();
      std::vector<std::string> names;
      std::stringstream        fields(line);
      for (std::string name; std::getline(fields, name, ',');)
        names.push_back(name);
      return names;
    }

    void require_header(const std::filesystem::path &path, const std::vector<std::string> &required)
    {
      const std::vector<std::string> header = csv_header(path);
      std::string                    missing;
      for (const auto &name : required)
        if (std::find(header.begin(), header.end(), name) == header.end())
          missing += (missing.empty() ? "" : ", ") + name;
      if (missing.empty())
        return;
      std::string all;
      for (const auto &name : required)
        all += (all.empty() ? "" : ",") + name;
      throw InputError(path.string() + ": missing column(s) " + missing + " (the DEM contract " +
                       std::to_string(dem_contract_version) + " asks for " + all + ", docs/dem-contract.md)");
    }
  } // namespace

  DemEngine read_dem_engine(const std::filesystem::path &dem_directory)
  {
    const auto path = dem_directory / "run.json";
    if (!std::filesystem::is_directory(dem_directory))
      throw InputError(dem_directory.string() + ": missing (no DEM run here: run `swellcheck dem SCENE --out DIR` "
                                                "first, or write the files of docs/dem-contract.md)");
    nlohmann::json json;
    try
      {
        json = nlohmann::json::parse(read_text_file(path));
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(path.string() + ": not JSON (" + error.what() + ")");
      }
    if (!json.is_object())
      throw InputError(path.string() + ": expected a JSON object with engine, engine_version and dem_contract");
    DemEngine engine{"swellcheck", "", dem_contract_version};
    const auto text = [&](const char *key, std::string &value) {
      if (!json.contains(key))
        return;
      if (!json[key].is_string() || json[key].get<std::string>().empty())
        throw InputError(path.string() + ": key '" + key + "' must be a non-empty string");
      value = json[key].get<std::string>();
    };
    text("engine", engine.name);
    text("engine_version", engine.version);
    text("method", engine.method);
    if (engine.method != "dynamic" && engine.method != "quasi-static")
      throw InputError(path.string() + ": key 'method' must be \"dynamic\" or \"quasi-static\", not \"" +
                       printable(engine.method, 100) + "\"");
    if (json.contains("dem_contract"))
      {
        if (!json["dem_contract"].is_number_integer())
          throw InputError(path.string() + ": key 'dem_contract' must be an integer (the contract version)");
        engine.contract = json["dem_contract"].get<int>();
        if (engine.contract != dem_contract_version)
          throw InputError(path.string() + ": written for DEM contract " + std::to_string(engine.contract) +
                           "; this swellcheck reads version " + std::to_string(dem_contract_version) +
                           " (docs/dem-contract.md)");
      }
    return engine;
  }

  DemEngine check_dem_directory(const std::filesystem::path &dem_directory)
  {
    const DemEngine engine = read_dem_engine(dem_directory);
    for (const char *name : {"series.csv", "breaks.csv"})
      require_header(dem_directory / name, contract_columns(name));
    const CsvTable index = CsvTable::read(dem_directory / "snapshots.csv");
    index.require_columns(contract_columns("snapshots.csv"));
    if (index.rows() == 0)
      throw InputError(index.file() + ": lists no snapshot (the DEM contract asks for one at least, "
                                      "the final state; docs/dem-contract.md)");
    for (std::size_t k = 0; k < index.rows(); ++k)
      {
        require_header(dem_directory / index.text(k, "particles"), contract_columns("snapshot particles"));
        require_header(dem_directory / index.text(k, "contacts"), contract_columns("snapshot contacts"));
      }
    return engine;
  }
} // namespace swellcheck::rundir
