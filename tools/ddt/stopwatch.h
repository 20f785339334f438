// Wall-clock time since construction, for the timings in the reports.
#ifndef DDT_TOOL_STOPWATCH_H
#define DDT_TOOL_STOPWATCH_H

#include <chrono>

namespace ddt {

class Stopwatch {
public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace ddt

#endif // DDT_TOOL_STOPWATCH_H
