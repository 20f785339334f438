// Shared by the fuzz targets: the readers take a path, so each input is written to a file of this
// process with the extension the reader dispatches on; and the checks every target makes on the
// outcome (an Input_error with a readable message, or data that satisfies the reader's contract).
#ifndef DDT_FUZZ_INPUT_FILE_H
#define DDT_FUZZ_INPUT_FILE_H

#include "errors.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>

namespace ddt_fuzz {

/// Writes the fuzzer's bytes to a file named for this process and `extension`; returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size,
                               const std::string& extension) {
  const char* directory = std::getenv("TMPDIR");
  const std::string path = std::string(directory && *directory ? directory : "/tmp") +
                           "/ddt_fuzz_" + std::to_string(::getpid()) + "." + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// A finding unless false: the harness aborts, so that libFuzzer keeps the input.
inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
  }
}

/// Messages name the problem in a line a person can read, however long the offending input.
inline void check_message(const ddt::Input_error& e) {
  const std::size_t length = std::strlen(e.what());
  require(length > 0 && length <= 1000, "an error message is empty or longer than 1000 bytes");
}

} // namespace ddt_fuzz

#endif // DDT_FUZZ_INPUT_FILE_H
