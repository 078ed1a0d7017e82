#include "rundir/json_file.h"

#include "rundir/csv_reader.h"
#include "rundir/errors.h"

namespace swellcheck::rundir
{
  nlohmann::json read_json_file(const std::filesystem::path &path)
  {
    const std::string text = read_text_file(path);
    try
      {
        return nlohmann::json::parse(text);
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(path.string() + ": not valid JSON: " + error.what());
      }
  }
} // namespace swellcheck::rundir
