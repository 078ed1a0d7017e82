// A JSON file of a run directory read back: one reader, one message for a
// file that is missing or not JSON (the file's path and what is wrong).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace swellcheck::rundir
{
  /// The file parsed; InputError naming the file if it cannot be read or is
  /// not valid JSON.
  nlohmann::json read_json_file(const std::filesystem::path &path);
} // namespace swellcheck::rundir
