// Command-line options of the form `--name value`, `--name=value` or `--flag`. Anything else
// (unknown options, missing values, repeated options, stray arguments) is an Input_error, so that
// a typo never silently falls back to a default.
#ifndef DDT_TOOL_OPTIONS_H
#define DDT_TOOL_OPTIONS_H

#include "errors.h"
#include "suggest.h"

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace ddt {

class Options {
public:
  /// `with_value`: options that take a value; `flags`: options that do not.
  Options(const std::string& command, const std::vector<std::string>& args,
          const std::set<std::string>& with_value, const std::set<std::string>& flags) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& arg = args[i];
      if (arg.size() < 3 || arg.compare(0, 2, "--") != 0)
        throw Input_error("unexpected argument " + quote_input(arg) + " (see " + command +
                          " --help)");
      std::string name = arg, value;
      const std::size_t equal = arg.find('=');
      const bool inline_value = equal != std::string::npos;
      if (inline_value) {
        name = arg.substr(0, equal);
        value = arg.substr(equal + 1);
      }
      if (flags.count(name)) {
        if (inline_value)
          throw Input_error("option " + quote_input(name) + " takes no value");
      } else if (with_value.count(name)) {
        if (!inline_value) {
          if (i + 1 == args.size() || args[i + 1].compare(0, 2, "--") == 0)
            throw Input_error("option " + name + " needs a value");
          value = args[++i];
        }
        if (value.empty())
          throw Input_error("option " + name + " needs a value");
      } else {
        std::vector<std::string> known(with_value.begin(), with_value.end());
        known.insert(known.end(), flags.begin(), flags.end());
        throw Input_error("unknown option " + quote_input(name) + " for " + command +
                          did_you_mean(name, known) + " (see " + command + " --help)");
      }
      if (!values_.emplace(name, value).second)
        throw Input_error("option " + name + " is given twice");
    }
  }

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = std::string()) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }

  /// An integer option in [low, high], or `fallback` when absent.
  std::size_t get_integer(const std::string& name, std::size_t low, std::size_t high,
                          std::size_t fallback) const {
    if (!has(name))
      return fallback;
    const std::string text = get(name);
    const std::string range =
        "an integer between " + std::to_string(low) + " and " + std::to_string(high);
    if (text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9)
      throw Input_error("option " + name + " needs " + range + ", got " + quote_input(text));
    const std::size_t n = std::strtoul(text.c_str(), nullptr, 10);
    if (n < low || n > high)
      throw Input_error("option " + name + " needs " + range + ", got " + text);
    return n;
  }

  /// Throws unless `name` is given together with `partner` (e.g. --grid and --grid-out).
  void require_together(const std::string& name, const std::string& partner) const {
    if (has(name) && !has(partner))
      throw Input_error("option " + name + " needs " + partner);
    if (has(partner) && !has(name))
      throw Input_error("option " + partner + " needs " + name);
  }

private:
  std::map<std::string, std::string> values_;
};

} // namespace ddt

#endif // DDT_TOOL_OPTIONS_H
