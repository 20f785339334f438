// Output files of the ddt program: written under a temporary name next to the final one and
// renamed into place only when complete, so that a failure (an error, running out of memory, a
// full disk) never leaves a partial file behind; and a size limit for outputs whose size is known
// before they are computed, so that a typo such as `--grid 100000` is refused instead of filling
// the disk.
#ifndef DDT_TOOL_OUTPUT_FILES_H
#define DDT_TOOL_OUTPUT_FILES_H

#include "errors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <system_error>
#include <unistd.h>

namespace ddt {

/// The extension of a file name in lower case ("" if none).
inline std::string lowercase_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

/// The most grid points, query rows, mesh vertices or triangles one output may have unless
/// --allow-large-output is given: about 0.6 GB of CSV or 0.5 GB of OFF, and about 2 GB of memory
/// for a sampled mesh.
constexpr std::uint64_t default_output_limit = 10000000;

/// Throws unless `items` (what an option asks for) is within the limit or large outputs are
/// allowed; `request` says which option asked ("--grid 10000").
inline void check_output_size(std::uint64_t items, const std::string& what,
                              const std::string& request, bool allow_large_output) {
  if (items <= default_output_limit || allow_large_output)
    return;
  throw Input_error(request + " asks for " + std::to_string(items) + " " + what +
                    ", more than the limit of " + std::to_string(default_output_limit) +
                    " (give --allow-large-output to write it anyway)");
}

/// A file being written: `path()` is the temporary name to write to (same folder and extension
/// as the final name, so that writers choosing a format by extension still work); `commit()`
/// renames it into place. Without commit (an exception unwinding) the temporary file is removed.
/// A target that is a symbolic link or not a regular file (/dev/stdout, a pipe) is written in
/// place; so is "-", standard output.
class Staged_output {
public:
  explicit Staged_output(const std::string& final_path)
      : final_(final_path == "-" ? "standard output" : final_path),
        direct_(final_path == "-" || is_special_file(final_path)),
        temporary_(final_path == "-" ? "/dev/stdout"
                   : direct_         ? final_path
                                     : temporary_name(final_path)) {}
  Staged_output(const Staged_output&) = delete;
  Staged_output& operator=(const Staged_output&) = delete;
  ~Staged_output() {
    if (!committed_ && !direct_)
      std::remove(temporary_.c_str());
  }

  const std::string& path() const { return temporary_; }
  const std::string& final_path() const { return final_; }

  void commit() {
    if (!direct_ && std::rename(temporary_.c_str(), final_.c_str()) != 0)
      throw Input_error("cannot write " + final_ + ": " + std::strerror(errno));
    committed_ = true;
  }

private:
  // A symbolic link (/dev/stdout is one), a pipe, a terminal: written in place. Renaming over a
  // link would replace the link itself (as root, /dev/stdout with a regular file).
  static bool is_special_file(const std::string& path) {
    std::error_code error;
    const std::filesystem::file_status link = std::filesystem::symlink_status(path, error);
    if (error || !std::filesystem::exists(link))
      return false;
    return std::filesystem::is_symlink(link) || !std::filesystem::is_regular_file(link);
  }

  // "dir/name.off" -> "dir/.name.partial-PID.off"
  static std::string temporary_name(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t start = slash == std::string::npos ? 0 : slash + 1;
    const std::size_t dot = path.find_last_of('.');
    const bool has_extension = dot != std::string::npos && dot > start;
    const std::string stem = path.substr(start, (has_extension ? dot : path.size()) - start);
    return path.substr(0, start) + "." + stem + ".partial-" + std::to_string(::getpid()) +
           (has_extension ? path.substr(dot) : std::string());
  }

  std::string final_;
  bool direct_;
  std::string temporary_;
  bool committed_ = false;
};

/// Writes to `path`, complete or not at all, the text that `write(out)` sends to the stream.
template <class Write> void write_text_file_with(const std::string& path, const Write& write) {
  Staged_output file(path);
  std::ofstream out(file.path(), std::ios::binary);
  if (!out)
    throw Input_error("cannot write " + path + ": " + std::strerror(errno));
  write(out);
  out.close();
  if (!out)
    throw Input_error("cannot write " + path + ": write failed");
  file.commit();
}

/// Writes `text` to `path`, complete or not at all.
inline void write_text_file(const std::string& path, const std::string& text) {
  write_text_file_with(path, [&](std::ostream& out) { out << text; });
}

} // namespace ddt

#endif // DDT_TOOL_OUTPUT_FILES_H
