// Errors that reach the user at the command line, each with its exit status.
#pragma once

#include <stdexcept>
#include <string>

namespace swellcheck::rundir
{
  /// Exit statuses of the swellcheck command (README.md lists them).
  namespace exit_status
  {
    constexpr int success       = 0; ///< ran, and every check passed
    constexpr int failure       = 1; ///< ran, but a check failed or a run failed
    constexpr int bad_input     = 2; ///< the scene, a file or an option is wrong
    constexpr int not_built_yet = 3; ///< a stage of the pipeline does not exist yet
  } // namespace exit_status

  /// Text of the input as a message may quote it: control bytes (NUL, ESC,
  /// ...) and bytes that are not valid UTF-8 as \xNN, so that a message is
  /// one readable line and is never cut short; at most `longest`
  /// characters, then "...".
  inline std::string printable(const std::string &text, const std::size_t longest = 80)
  {
    static const char *const hex = "0123456789abcdef";
    std::string              out;
    const auto escape = [&](const unsigned char c) { out += std::string("\\x") + hex[c >> 4] + hex[c & 15]; };
    for (std::size_t i = 0; i < text.size();)
      {
        if (out.size() >= longest)
          return out + "...";
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7f)
          {
            escape(c);
            ++i;
            continue;
          }
        // A UTF-8 sequence: its length from the lead byte, then continuation bytes.
        const std::size_t length = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3
                                              : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
        bool valid = length > 0 && i + length <= text.size();
        for (std::size_t k = 1; valid && k < length; ++k)
          valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
        if (!valid)
          {
            escape(c);
            ++i;
            continue;
          }
        out.append(text, i, length);
        i += length;
      }
    return out;
  }

  /// Bad input: the message names the file, the line or key, and what was
  /// expected.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// A subcommand or stage whose machinery is not built yet.
  class NotBuiltYet : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace swellcheck::rundir
