// A strict reader of PLY files (ASCII, binary little and big endian): the x, y, z properties of
// the `vertex` element in any of PLY's scalar types, and the `vertex_indices` (or `vertex_index`)
// list of the `face` element. Other properties and elements are read through and named in
// `Polygon_soup::ignored`. The header is validated before any data is read: each property follows
// an element, x/y/z exist and are scalars, face indices are integers, every count fits into the
// bytes of the file; data past the declared elements is an error.
#ifndef DDT_TOOL_PLY_READER_H
#define DDT_TOOL_PLY_READER_H

#include "polygon_soup_file.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace ddt {
namespace internal {

enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool parse_ply_type(std::string_view name, Ply_type& type) {
  static const struct {
    const char* name;
    Ply_type type;
  } names[] = {
      {"char", Ply_type::int8},      {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
      {"uint8", Ply_type::uint8},    {"short", Ply_type::int16},     {"int16", Ply_type::int16},
      {"ushort", Ply_type::uint16},  {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
      {"int32", Ply_type::int32},    {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
      {"float", Ply_type::float32},  {"float32", Ply_type::float32}, {"double", Ply_type::float64},
      {"float64", Ply_type::float64}};
  for (const auto& n : names)
    if (name == n.name) {
      type = n.type;
      return true;
    }
  return false;
}

inline std::size_t size_of(Ply_type type) {
  switch (type) {
  case Ply_type::int8:
  case Ply_type::uint8:
    return 1;
  case Ply_type::int16:
  case Ply_type::uint16:
    return 2;
  case Ply_type::int32:
  case Ply_type::uint32:
  case Ply_type::float32:
    return 4;
  case Ply_type::float64:
    return 8;
  }
  return 8;
}

inline bool is_integer(Ply_type type) {
  return type != Ply_type::float32 && type != Ply_type::float64;
}

struct Ply_property {
  std::string name;
  bool is_list = false;
  Ply_type count_type = Ply_type::uint8; // lists only
  Ply_type type = Ply_type::float32;     // the scalar, or the list's items
};

struct Ply_element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;

  std::size_t find(std::string_view property) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == property)
        return i;
    return properties.size();
  }
};

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

struct Ply_header {
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t data_offset = 0; // first byte after end_header
  std::size_t data_line = 0;   // line number of the first data line (ASCII)
};

/// Parses the header lines up to end_header; every problem names its line.
class Ply_header_parser {
public:
  Ply_header_parser(const std::string& path, std::string_view text) : path_(path), lines_(text) {}

  Ply_header parse() {
    std::string_view line;
    if (!lines_.next(line) || trimmed(line) != "ply")
      throw Input_error(path_, 1, "not a PLY file: the first line must be 'ply'");
    bool have_format = false;
    while (lines_.next(line)) {
      split_words(line, words_);
      if (words_.empty())
        throw error("empty line in the header");
      const std::string_view keyword = words_[0];
      if (keyword == "comment" || keyword == "obj_info")
        continue;
      if (keyword == "end_header") {
        if (!have_format)
          throw error("no format line before end_header");
        header_.data_offset = lines_.position();
        header_.data_line = lines_.line_number() + 1;
        return header_;
      }
      if (keyword == "format") {
        parse_format(have_format);
        have_format = true;
      } else if (keyword == "element") {
        parse_element();
      } else if (keyword == "property") {
        parse_property();
      } else {
        throw error("unknown header line " + quote_input(line) +
                    " (expected format, element, property, comment, obj_info or end_header)");
      }
    }
    throw Input_error(path_, 0, "the header has no end_header line");
  }

private:
  Input_error error(const std::string& message) const {
    return Input_error(path_, lines_.line_number(), message);
  }

  static std::string_view trimmed(std::string_view s) {
    while (!s.empty() && is_blank(s.back()))
      s.remove_suffix(1);
    while (!s.empty() && is_blank(s.front()))
      s.remove_prefix(1);
    return s;
  }

  void parse_format(bool seen) {
    if (seen || !header_.elements.empty())
      throw error("the format line must come once, before the elements");
    if (words_.size() != 3 || words_[2] != "1.0")
      throw error("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
    if (words_[1] == "ascii")
      header_.format = Ply_format::ascii;
    else if (words_[1] == "binary_little_endian")
      header_.format = Ply_format::binary_little_endian;
    else if (words_[1] == "binary_big_endian")
      header_.format = Ply_format::binary_big_endian;
    else
      throw error("unknown PLY format " + quote_input(words_[1]));
  }

  void parse_element() {
    Ply_element element;
    if (words_.size() != 3 || !parse_unsigned(words_[2], UINT64_MAX, element.count))
      throw error("expected 'element NAME COUNT' with a non-negative integer COUNT");
    element.name = std::string(words_[1]);
    element.line = lines_.line_number();
    for (const Ply_element& e : header_.elements)
      if (e.name == element.name)
        throw error("element " + quote_input(element.name) + " is declared twice");
    header_.elements.push_back(element);
  }

  void parse_property() {
    if (header_.elements.empty())
      throw error("a property before any element");
    Ply_property property;
    if (words_.size() == 3) {
      if (!parse_ply_type(words_[1], property.type))
        throw error("unknown property type " + quote_input(words_[1]));
      property.name = std::string(words_[2]);
    } else if (words_.size() == 5 && words_[1] == "list") {
      property.is_list = true;
      if (!parse_ply_type(words_[2], property.count_type) || !is_integer(property.count_type))
        throw error("the count type " + quote_input(words_[2]) +
                    " of a list must be an integer type");
      if (!parse_ply_type(words_[3], property.type))
        throw error("unknown property type " + quote_input(words_[3]));
      property.name = std::string(words_[4]);
    } else {
      throw error("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
    }
    Ply_element& element = header_.elements.back();
    if (element.find(property.name) < element.properties.size())
      throw error("property " + quote_input(property.name) + " appears twice in element " +
                  quote_input(element.name));
    element.properties.push_back(property);
  }

  std::string path_;
  Text_lines lines_;
  std::vector<std::string_view> words_;
  Ply_header header_;
};

/// The data after the header, one value at a time, in the file's format.
class Ply_values {
public:
  Ply_values(const std::string& path, std::string_view data, const Ply_header& header)
      : path_(path), data_(data), format_(header.format), lines_(data, header.data_line) {}

  /// Starts the next element instance (an ASCII line); `what` names it for messages.
  void begin_instance(const std::string& what) {
    what_ = what;
    if (format_ != Ply_format::ascii)
      return;
    std::string_view line;
    do {
      if (!lines_.next(line))
        throw Input_error(path_, 0, "the file ends before " + what_);
      split_words(line, words_);
    } while (words_.empty());
    word_ = 0;
  }
  void end_instance() {
    if (format_ == Ply_format::ascii && word_ != words_.size())
      throw error(std::to_string(words_.size() - word_) + " numbers too many on the line of " +
                  what_);
  }

  double scalar(Ply_type type) { return format_ == Ply_format::ascii ? word(type) : bytes(type); }

  /// A list's length, checked against what is left of the line or the file.
  std::uint64_t count(Ply_type count_type, Ply_type item_type) {
    const double n = scalar(count_type);
    const std::uint64_t left = format_ == Ply_format::ascii
                                   ? words_.size() - word_
                                   : (data_.size() - position_) / size_of(item_type);
    if (n < 0 || n > double(left))
      throw error("a list of " + format_double(n) + " items, more than the " +
                  std::to_string(left) + " values left");
    return std::uint64_t(n);
  }

  /// Throws unless only white space follows the declared elements.
  void expect_end() {
    std::string_view rest = format_ == Ply_format::ascii
                                ? data_.substr(std::min(lines_.position(), data_.size()))
                                : data_.substr(position_);
    for (char c : rest)
      if (!is_blank(c))
        throw Input_error(path_, 0,
                          std::to_string(rest.size()) +
                              " bytes of data after the declared elements (wrong counts?)");
  }

private:
  Input_error error(const std::string& message) const {
    return format_ == Ply_format::ascii ? Input_error(path_, lines_.line_number(), message)
                                        : Input_error(path_ + ": " + message);
  }

  double word(Ply_type type) {
    if (word_ == words_.size())
      throw error("too few numbers on the line of " + what_);
    const std::string_view text = words_[word_++];
    if (is_integer(type))
      return integer_word(text, type);
    double value = 0;
    const Number_status status = parse_decimal(text, value);
    if (status == Number_status::not_finite)
      return std::numeric_limits<double>::quiet_NaN(); // callers that need finite values check
    if (status != Number_status::ok)
      throw error(what_ + ": " + number_problem(text, status));
    return value;
  }

  double integer_word(std::string_view text, Ply_type type) {
    std::int64_t value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    const std::int64_t low = type == Ply_type::int8    ? INT8_MIN
                             : type == Ply_type::int16 ? INT16_MIN
                             : type == Ply_type::int32 ? INT32_MIN
                                                       : 0;
    const std::int64_t high = type == Ply_type::int8     ? INT8_MAX
                              : type == Ply_type::uint8  ? UINT8_MAX
                              : type == Ply_type::int16  ? INT16_MAX
                              : type == Ply_type::uint16 ? UINT16_MAX
                              : type == Ply_type::int32  ? INT32_MAX
                                                         : UINT32_MAX;
    if (result.ec != std::errc() || result.ptr != text.data() + text.size() || value < low ||
        value > high)
      throw error(what_ + ": " + quote_input(text) + " is not an integer from " +
                  std::to_string(low) + " to " + std::to_string(high) + " (the property's type)");
    return double(value);
  }

  double bytes(Ply_type type) {
    const std::size_t n = size_of(type);
    if (data_.size() - position_ < n)
      throw error("the file ends inside " + what_);
    unsigned char b[8];
    std::memcpy(b, data_.data() + position_, n);
    position_ += n;
    if (is_big_endian_file() != is_big_endian_machine())
      std::reverse(b, b + n);
    return decode(b, type);
  }

  bool is_big_endian_file() const { return format_ == Ply_format::binary_big_endian; }
  static bool is_big_endian_machine() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }

  template <class T> static double as(const unsigned char* b) {
    T value;
    std::memcpy(&value, b, sizeof(T));
    return double(value);
  }
  static double decode(const unsigned char* b, Ply_type type) {
    switch (type) {
    case Ply_type::int8:
      return as<std::int8_t>(b);
    case Ply_type::uint8:
      return as<std::uint8_t>(b);
    case Ply_type::int16:
      return as<std::int16_t>(b);
    case Ply_type::uint16:
      return as<std::uint16_t>(b);
    case Ply_type::int32:
      return as<std::int32_t>(b);
    case Ply_type::uint32:
      return as<std::uint32_t>(b);
    case Ply_type::float32:
      return as<float>(b);
    case Ply_type::float64:
      return as<double>(b);
    }
    return 0;
  }

  std::string path_;
  std::string_view data_;
  Ply_format format_;
  Text_lines lines_; // ASCII
  std::vector<std::string_view> words_;
  std::size_t word_ = 0;
  std::size_t position_ = 0; // binary
  std::string what_;
};

class Ply_reader {
public:
  Ply_reader(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  Polygon_soup read() {
    header_ = Ply_header_parser(path_, text_).parse();
    find_vertex_and_face_properties();
    check_counts_fit();
    Ply_values values(path_, text_.substr(header_.data_offset), header_);
    Polygon_soup soup;
    for (const Ply_element& element : header_.elements)
      read_element(element, values, soup);
    values.expect_end();
    return soup;
  }

private:
  void find_vertex_and_face_properties() {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const Ply_element& element = header_.elements[e];
      if (element.name == "vertex")
        find_coordinates(e);
      else if (element.name == "face")
        find_face_indices(e);
    }
    if (vertex_element_ == npos)
      throw Input_error(path_, 0, "no 'element vertex' in the header");
  }

  void find_coordinates(std::size_t e) {
    const Ply_element& element = header_.elements[e];
    vertex_element_ = e;
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      coordinate_[k] = element.find(names[k]);
      if (coordinate_[k] == element.properties.size())
        throw Input_error(path_, element.line,
                          std::string("element vertex has no property '") + names[k] +
                              "' (a point needs x, y and z)");
      if (element.properties[coordinate_[k]].is_list)
        throw Input_error(path_, element.line,
                          std::string("vertex property '") + names[k] +
                              "' is a list; a coordinate must be a number");
    }
  }

  void find_face_indices(std::size_t e) {
    const Ply_element& element = header_.elements[e];
    face_element_ = e;
    face_indices_ = element.find("vertex_indices");
    if (face_indices_ == element.properties.size())
      face_indices_ = element.find("vertex_index");
    if (face_indices_ == element.properties.size())
      throw Input_error(path_, element.line, "element face has no list property 'vertex_indices'");
    const Ply_property& p = element.properties[face_indices_];
    if (!p.is_list || !is_integer(p.type))
      throw Input_error(path_, element.line,
                        "face property '" + p.name + "' must be a list of integers");
  }

  // Each instance takes at least one byte per scalar (binary: its size) and one per list count
  // (binary: the count's size); in ASCII each value also needs a separator.
  void check_counts_fit() {
    std::uint64_t available = text_.size() - header_.data_offset;
    for (const Ply_element& element : header_.elements) {
      std::uint64_t bytes = 0;
      for (const Ply_property& p : element.properties)
        bytes +=
            header_.format == Ply_format::ascii ? 2 : size_of(p.is_list ? p.count_type : p.type);
      if (bytes == 0 && element.count > 0)
        throw Input_error(path_, element.line,
                          "element " + quote_input(element.name) + " has no properties");
      check_count_fits(path_, element.line, element.count, bytes, available,
                       quote_input(element.name) + " elements");
      available -= element.count * bytes;
    }
  }

  void read_element(const Ply_element& element, Ply_values& values, Polygon_soup& soup) {
    const bool is_vertex = &element == &header_.elements[vertex_element_];
    const bool is_face = face_element_ != npos && &element == &header_.elements[face_element_];
    if (is_vertex)
      soup.points.reserve(std::min<std::uint64_t>(element.count, 1u << 20));
    if (is_face)
      soup.faces.reserve(std::min<std::uint64_t>(element.count, 1u << 20));
    note_ignored(element, is_vertex, is_face, soup);
    for (std::uint64_t i = 0; i < element.count; ++i) {
      values.begin_instance(element.name + " " + std::to_string(i));
      std::array<double, 3> point{};
      std::vector<std::size_t> face;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const Ply_property& p = element.properties[k];
        if (is_face && k == face_indices_) {
          face = read_indices(p, values, i);
        } else if (p.is_list) {
          const std::uint64_t n = values.count(p.count_type, p.type);
          for (std::uint64_t j = 0; j < n; ++j)
            values.scalar(p.type);
        } else {
          const double value = values.scalar(p.type);
          for (int c = 0; c < 3; ++c)
            if (is_vertex && k == coordinate_[c])
              point[c] = value;
        }
      }
      values.end_instance();
      if (is_vertex)
        soup.points.push_back(point);
      if (is_face)
        soup.faces.push_back(std::move(face));
    }
  }

  std::vector<std::size_t> read_indices(const Ply_property& p, Ply_values& values,
                                        std::uint64_t face) {
    const std::uint64_t n = values.count(p.count_type, p.type);
    std::vector<std::size_t> indices(n);
    for (std::uint64_t j = 0; j < n; ++j) {
      const double index = values.scalar(p.type);
      if (index < 0)
        throw Input_error(path_ + ": face " + std::to_string(face) + ": negative vertex index " +
                          format_double(index));
      indices[j] = std::size_t(index);
    }
    return indices;
  }

  void note_ignored(const Ply_element& element, bool is_vertex, bool is_face,
                    Polygon_soup& soup) const {
    if (!is_vertex && !is_face) {
      soup.ignored.push_back("element " + element.name);
      return;
    }
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const bool used = is_face ? k == face_indices_
                                : k == coordinate_[0] || k == coordinate_[1] || k == coordinate_[2];
      if (!used)
        soup.ignored.push_back(element.name + " property " + element.properties[k].name);
    }
  }

  static constexpr std::size_t npos = std::size_t(-1);
  std::string path_;
  std::string_view text_;
  Ply_header header_;
  std::size_t vertex_element_ = npos, face_element_ = npos, face_indices_ = npos;
  std::size_t coordinate_[3] = {npos, npos, npos};
};

} // namespace internal

/// Reads a PLY file; every problem is an Input_error naming the file (and, in ASCII, the line).
inline Polygon_soup read_ply(const std::string& path) {
  return read_polygon_soup_file<internal::Ply_reader>(path);
}

} // namespace ddt

#endif // DDT_TOOL_PLY_READER_H
