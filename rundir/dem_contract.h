// The DEM contract: what a run directory's dem/ must hold for `swellcheck
// compare` and `report` to judge it, whoever wrote it (docs/dem-contract.md
// is its description for people; this table is the one the readers use).
// Version 1: the files swellcheck's own DEM writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::rundir
{
  inline constexpr int dem_contract_version = 1;

  /// A file of the contract and the columns (CSV) or keys (JSON) a reader
  /// needs of it.
  struct ContractFile
  {
    std::string              name;     ///< under dem/; "snapshot particles" and "snapshot contacts" are per snapshot
    std::vector<std::string> required; ///< columns or keys
  };

  /// The files in the doc's order: run.json, series.csv, breaks.csv,
  /// snapshots.csv, the snapshot particles and contacts, elastic_test.json.
  const std::vector<ContractFile> &dem_contract_files();

  /// The required columns or keys of one file of the table.
  const std::vector<std::string> &contract_columns(const std::string &name);

  /// Who wrote the DEM files (dem/run.json's engine, engine_version,
  /// dem_contract).
  struct DemEngine
  {
    std::string name;
    std::string version;
    int         contract = dem_contract_version;
    /// run.json's optional `method`: "dynamic" (explicit DEM, the default)
    /// or "quasi-static" (static equilibrium at each load).
    std::string method = "dynamic";
  };

  /// dem/run.json's engine; a run.json without the keys is swellcheck's from
  /// before the contract had them (version 1). InputError naming the file
  /// and key for a missing or unreadable run.json, a key of the wrong type,
  /// or a contract version this build does not read.
  DemEngine read_dem_engine(const std::filesystem::path &dem_directory);

  /// Checks dem/ against the contract before anything is judged: the files
  /// every run has, the header of each snapshot file snapshots.csv lists,
  /// and the engine; one InputError naming the file, the column and what
  /// was expected. The values are checked by the readers as they read.
  DemEngine check_dem_directory(const std::filesystem::path &dem_directory);
} // namespace swellcheck::rundir
