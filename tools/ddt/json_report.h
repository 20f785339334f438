// A minimal JSON object writer for the run reports: members keep their insertion order so that
// reports are stable and diffable; non-finite numbers become null (JSON has no NaN).
#ifndef DDT_TOOL_JSON_REPORT_H
#define DDT_TOOL_JSON_REPORT_H

#include "csv.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ddt {

class Json_object {
public:
  Json_object& add(const std::string& key, const std::string& value) {
    return add_raw(key, quote(value));
  }
  Json_object& add(const std::string& key, const char* value) {
    return add(key, std::string(value));
  }
  Json_object& add(const std::string& key, double value) {
    return add_raw(key, std::isfinite(value) ? format_double(value) : "null");
  }
  Json_object& add(const std::string& key, std::size_t value) {
    return add_raw(key, std::to_string(value));
  }
  Json_object& add(const std::string& key, const Json_object& value) {
    members_.push_back(Member{key, std::string(), true, value.members_});
    return *this;
  }
  Json_object& add_null(const std::string& key) { return add_raw(key, "null"); }

  std::string str() const { return str(members_, 0); }

  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
      switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
      }
    }
    return out + "\"";
  }

private:
  // A nested object is kept as its members (std::vector allows the incomplete element type).
  struct Member {
    std::string key;
    std::string text;
    bool is_object;
    std::vector<Member> members;
  };
  Json_object& add_raw(const std::string& key, const std::string& text) {
    members_.push_back(Member{key, text, false, {}});
    return *this;
  }
  static std::string str(const std::vector<Member>& members, std::size_t indent) {
    if (members.empty())
      return "{}";
    const std::string pad(indent + 2, ' ');
    std::string out = "{\n";
    for (std::size_t i = 0; i < members.size(); ++i) {
      const Member& m = members[i];
      out += pad + quote(m.key) + ": " + (m.is_object ? str(m.members, indent + 2) : m.text);
      out += i + 1 < members.size() ? ",\n" : "\n";
    }
    return out + std::string(indent, ' ') + "}";
  }
  std::vector<Member> members_;
};

} // namespace ddt

#endif // DDT_TOOL_JSON_REPORT_H
