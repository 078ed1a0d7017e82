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
  /// ...) as \xNN, so that a message is one readable line and is never
  /// cut short; at most `longest` characters, then "...".
  inline std::string printable(const std::string &text, const std::size_t longest = 80)
  {
    static const char *const hex = "0123456789abcdef";
    std::string              out;
    for (const char ch : text)
      {
        if (out.size() >= longest)
          return out + "...";
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f)
          out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
        else
          out += ch;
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
