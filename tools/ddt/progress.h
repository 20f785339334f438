// Stage progress on standard error ("[2] gradients (global-energy) ... 3.2 s"), shown when standard
// error is a terminal and --quiet is not given, so that a long run is never silent and a log or a
// pipe gets only the messages. Each stage adds its wall-clock time to a report timing.
#ifndef DDT_TOOL_PROGRESS_H
#define DDT_TOOL_PROGRESS_H

#include "numbers.h"
#include "stopwatch.h"

#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <unistd.h>

namespace ddt {

class Timed_stage {
public:
  /// Whether stages print (default: whether standard error is a terminal).
  static bool& shown() {
    static bool on = isatty(STDERR_FILENO) != 0;
    return on;
  }

  /// Starts the stage `name`; done() adds its seconds to `seconds`.
  Timed_stage(const std::string& name, double& seconds) : seconds_(seconds) {
    if (shown())
      std::cerr << "[" << ++counter() << "] " << name << " ..." << std::flush;
  }
  Timed_stage(const Timed_stage&) = delete;
  Timed_stage& operator=(const Timed_stage&) = delete;
  /// A stage left by an exception ends its line, so that the error starts a line of its own.
  ~Timed_stage() {
    if (open_ && shown())
      std::cerr << " failed\n";
  }

  /// Ends the stage; `detail` (e.g. "4312 swaps") follows the time.
  void done(const std::string& detail = std::string()) {
    const double s = watch_.seconds();
    seconds_ += s;
    open_ = false;
    if (shown())
      std::cerr << ' ' << format_double(std::round(s * 1000) / 1000) << " s"
                << (detail.empty() ? "" : " (" + detail + ")") << '\n';
  }

private:
  static std::size_t& counter() {
    static std::size_t n = 0;
    return n;
  }
  double& seconds_;
  Stopwatch watch_;
  bool open_ = true;
};

} // namespace ddt

#endif // DDT_TOOL_PROGRESS_H
