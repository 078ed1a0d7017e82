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

  /// FNV-1a (64 bit) over particles.csv, bonds.csv and sample.json without
  /// its "hash" key (its canonical dump: R0, the centre, the counts, the
  /// parameters and statistics are covered too), with separators, in hex.
  /// It detects alteration, not tampering. InputError if sample.json is not
  /// a JSON object.
  std::string sample_content_hash(const SampleTexts &texts, const std::string &where = "sample");

  /// Writes DIR/SCENE/sample/. `information` is merged into sample.json
  /// (statistics, timings); the parameters and the hash are added here.
  void write_sample_directory(const RunDirectory &directory, const dem::Sample &sample,
                              const dem::SampleParameters &parameters,
                              const nlohmann::json        &information);

  /// Reads a sample; throws InputError naming the file, the line or key and
  /// what was expected: a hash mismatch, a missing column, parameters other
  /// than `expected`, counts other than sample.json's, and a geometry or
  /// topology no prepared sample has (duplicate ids, diameters outside
  /// [D_min, D_max], a disk outside the sample or coinciding with another,
  /// a self-bond, a bond given twice or between disks that do not touch, a
  /// sample without bonds).
  dem::Sample read_sample(const SampleTexts &texts, const std::string &where,
                          const dem::SampleParameters &expected);
  /// The same, taking the texts over: the tables parse them in place, with
  /// no copy of a large sample's bonds.csv.
  dem::Sample read_sample(SampleTexts &&texts, const std::string &where, const dem::SampleParameters &expected);
  dem::Sample read_sample_directory(const std::filesystem::path &directory,
                                    const dem::SampleParameters &expected);

  /// The sample.json of a sample, parsed; throws InputError.
  nlohmann::json read_sample_information(const std::string &sample_json, const std::string &where);

  /// The parameters of a sample as sample.json holds them.
  nlohmann::json sample_parameters_json(const dem::SampleParameters &parameters);
} // namespace swellcheck::rundir
