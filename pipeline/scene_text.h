// A scene file's text, checked before a parser sees it: a regular file of
// bounded size, text (no NUL or control bytes; a UTF-8 byte-order mark and
// CRLF line endings are accepted), a .prm's `include` lines expanded here
// (relative to the working directory, as deal.II resolves them) with loops,
// depth and non-regular targets refused, and no key set twice in one file.
// Every refusal is one rundir::InputError naming the file and line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::pipeline
{
  /// The largest scene file read (a scene has about 60 keys: a few KiB).
  inline constexpr std::uintmax_t largest_scene_file = 1 << 20;

  /// The file's text without a byte-order mark, CRLF as LF; messages name
  /// it as `shown` (default: its path).
  std::string read_scene_text(const std::filesystem::path &file, const std::string &shown = "");

  /// A .prm scene with its includes expanded, and where each of its lines
  /// came from, for messages.
  struct ExpandedPrm
  {
    std::string text;
    struct Origin
    {
      std::string file;
      unsigned    line = 0;
    };
    std::vector<Origin> origins; ///< origins[k]: line k + 1 of text
    /// "FILE: line L" for line `line` (1-based) of text.
    std::string where(unsigned line) const;
  };
  ExpandedPrm expand_prm(const std::filesystem::path &file);

  /// A JSON scene's text, refused if an object holds a key twice.
  std::string read_json_scene_text(const std::filesystem::path &file);

  /// The run directory name a scene file gives (its stem), refused unless
  /// it is a plain name: letters, digits, '-', '_' and '.', not starting
  /// with '.', at most 100 characters.
  void check_run_name(const std::string &name, const std::string &file);
} // namespace swellcheck::pipeline
