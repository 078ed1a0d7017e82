// Sample directories (DESIGN.md section 3): particles.csv (id, x, y, D),
// bonds.csv (i, j and each bond's reference state) and sample.json (the
// statistics, the parameters that made the sample, and a content hash).
// Loading checks the hash and the parameters, so that an altered file or a
// sample made for another scene is refused with a clear message.
#pragma once

#include "rundir/run_directory.h"

#include "dem/parameters.h"
#include "dem/sample.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace swellcheck::rundir
{
  /// The three texts of a sample directory.
  struct SampleTexts
  {
    std::string particles_csv, bonds_csv, sample_json;
  };

  /// FNV-1a (64 bit) over particles.csv, a separator, then bonds.csv, in hex.
  /// It detects alteration, not tampering.
  std::string sample_content_hash(const std::string &particles_csv, const std::string &bonds_csv);

  /// Writes DIR/SCENE/sample/. `information` is merged into sample.json
  /// (statistics, timings); the parameters and the hash are added here.
  void write_sample_directory(const RunDirectory &directory, const dem::Sample &sample,
                              const dem::SampleParameters &parameters,
                              const nlohmann::json        &information);

  /// Reads a sample; throws InputError naming the file, the line or key and
  /// what was expected (hash mismatch, missing column, unknown particle id,
  /// parameters other than `expected`).
  dem::Sample read_sample(const SampleTexts &texts, const std::string &where,
                          const dem::SampleParameters &expected);
  dem::Sample read_sample_directory(const std::filesystem::path &directory,
                                    const dem::SampleParameters &expected);

  /// The sample.json of a sample, parsed; throws InputError.
  nlohmann::json read_sample_information(const std::string &sample_json, const std::string &where);

  /// The parameters of a sample as sample.json holds them.
  nlohmann::json sample_parameters_json(const dem::SampleParameters &parameters);
} // namespace swellcheck::rundir
