// `--threads N`, an option of every command: the number of threads the parallel stages (oneTBB)
// may use; all cores by default. Taken out of the arguments before the command parses its own.
#ifndef DDT_TOOL_THREADS_H
#define DDT_TOOL_THREADS_H

#include "errors.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ddt {

constexpr std::size_t maximum_threads = 1024;

class Thread_limit {
public:
  /// Removes `--threads N` or `--threads=N` from `args` and limits the threads to N while this
  /// object lives.
  explicit Thread_limit(std::vector<std::string>& args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      std::string value;
      std::size_t used = 1;
      if (args[i] == "--threads") {
        if (i + 1 == args.size() || args[i + 1].compare(0, 2, "--") == 0)
          throw Input_error("option --threads needs a value");
        value = args[i + 1];
        used = 2;
      } else if (args[i].compare(0, 10, "--threads=") == 0) {
        value = args[i].substr(10);
      } else {
        continue;
      }
      if (threads_ != 0)
        throw Input_error("option --threads is given twice");
      threads_ = parse(value);
      args.erase(args.begin() + std::ptrdiff_t(i), args.begin() + std::ptrdiff_t(i + used));
      --i;
    }
#ifdef CGAL_LINKED_WITH_TBB
    if (threads_ != 0)
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       threads_);
#endif
  }

private:
  static std::size_t parse(const std::string& text) {
    const std::string range = "an integer between 1 and " + std::to_string(maximum_threads);
    if (text.empty() || text.size() > 4 ||
        text.find_first_not_of("0123456789") != std::string::npos)
      throw Input_error("option --threads needs " + range + ", got " + quote_input(text));
    const std::size_t n = std::stoul(text);
    if (n < 1 || n > maximum_threads)
      throw Input_error("option --threads needs " + range + ", got " + text);
    return n;
  }

  std::size_t threads_ = 0; // 0: not given
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control_;
#endif
};

/// Gives the memory that the worker threads freed back to the system. glibc keeps it in the
/// threads' own arenas, where the main thread cannot reuse it: after the parallel gradient
/// estimation of 10^6 nodes that raised the peak of the flips that follow by 16 MB.
inline void release_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

} // namespace ddt

#endif // DDT_TOOL_THREADS_H
