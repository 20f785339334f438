// Errors of the ddt program. Anything the user can fix (usage, malformed input, unwritable output)
// is an Input_error: main() prints it and exits with status 2. Other exceptions are bugs (status
// 1).
#ifndef DDT_TOOL_ERRORS_H
#define DDT_TOOL_ERRORS_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace ddt {

class Input_error : public std::runtime_error {
public:
  explicit Input_error(const std::string& message) : std::runtime_error(message) {}
  /// "file:line: message", the form editors and compilers use; line 0 means the whole file.
  Input_error(const std::string& file, std::size_t line, const std::string& message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           message) {}
};

} // namespace ddt

#endif // DDT_TOOL_ERRORS_H
