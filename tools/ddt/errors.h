// Errors of the ddt program. Anything the user can fix (usage, malformed input, unwritable output)
// is an Input_error: main() prints it and exits with status 2. Other exceptions are bugs (status
// 1).
#ifndef DDT_TOOL_ERRORS_H
#define DDT_TOOL_ERRORS_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ddt {

class Input_error : public std::runtime_error {
public:
  explicit Input_error(const std::string& message) : std::runtime_error(message) {}
  /// "file:line: message", the form editors and compilers use; line 0 means the whole file.
  Input_error(const std::string& file, std::size_t line, const std::string& message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           message) {}
};

/// A piece of the user's input for a message, in quotes and cut to a readable length (a malformed
/// file may hold megabytes on one line); control characters are shown as '?'.
inline std::string quote_input(std::string_view text, std::size_t max_length = 40) {
  const bool cut = text.size() > max_length;
  std::string out = "'";
  for (char c : text.substr(0, max_length))
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  out += cut ? "...' (" + std::to_string(text.size()) + " characters)" : "'";
  return out;
}

} // namespace ddt

#endif // DDT_TOOL_ERRORS_H
