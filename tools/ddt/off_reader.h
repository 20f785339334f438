// A strict reader of ASCII OFF files (the Geomview format): header keyword [ST][C][N]OFF, the
// counts "vertices faces [edges]", one vertex and then one face a line. Comments (from '#' to the
// end of a line) and blank lines are skipped. Every line after the declared vertices and faces is
// an error, not ignored; counts are checked against the file size before anything is allocated.
// Binary, homogeneous (4OFF) and n-dimensional (nOFF) files are refused with a message.
#ifndef DDT_TOOL_OFF_READER_H
#define DDT_TOOL_OFF_READER_H

#include "polygon_soup_file.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace ddt {
namespace internal {

/// The numbers a vertex line carries besides x y z, from the header keyword's prefixes.
struct Off_layout {
  std::size_t normal = 0, texture = 0;
  bool colour = false;
};

class Off_reader {
public:
  Off_reader(const std::string& path, std::string_view text) : path_(path), lines_(text) {}

  Polygon_soup read() {
    read_header();
    Polygon_soup soup;
    // reserved up to a bound only: the declared counts are what the file claims, not what it holds
    soup.points.reserve(std::min<std::uint64_t>(vertices_, 1u << 20));
    soup.faces.reserve(std::min<std::uint64_t>(faces_, 1u << 20));
    for (std::uint64_t i = 0; i < vertices_; ++i)
      soup.points.push_back(read_vertex(i));
    for (std::uint64_t f = 0; f < faces_; ++f)
      soup.faces.push_back(read_face(f));
    if (next_content_line())
      throw error("data after the declared " + std::to_string(vertices_) + " vertices and " +
                  std::to_string(faces_) + " faces (wrong counts in the header?)");
    if (layout_.normal)
      soup.ignored.push_back("vertex normals");
    if (layout_.colour)
      soup.ignored.push_back("vertex colours");
    if (layout_.texture)
      soup.ignored.push_back("texture coordinates");
    if (coloured_faces_)
      soup.ignored.push_back("face colours");
    return soup;
  }

private:
  Input_error error(const std::string& message) const {
    return Input_error(path_, lines_.line_number(), message);
  }

  // The next line with content, its comment removed, split into words_.
  bool next_content_line() {
    std::string_view line;
    while (lines_.next(line)) {
      const std::size_t hash = line.find('#');
      split_words(hash == std::string_view::npos ? line : line.substr(0, hash), words_);
      if (!words_.empty())
        return true;
    }
    return false;
  }

  void read_header() {
    if (!next_content_line())
      throw Input_error(path_, 0, "empty file: expected an OFF header");
    parse_keyword(words_[0]);
    std::vector<std::string_view> counts(words_.begin() + 1, words_.end());
    if (counts.empty()) {
      if (!next_content_line())
        throw error("no vertex and face counts after the OFF header");
      counts = words_;
    } else if (counts[0] == "BINARY" || counts[0] == "binary") {
      throw error("binary OFF files are not supported (use ASCII OFF or PLY)");
    }
    if (counts.size() < 2 || counts.size() > 3)
      throw error("expected the counts 'vertices faces [edges]', got " +
                  std::to_string(counts.size()) + " words");
    std::uint64_t edges = 0;
    if (!parse_unsigned(counts[0], UINT64_MAX, vertices_) ||
        !parse_unsigned(counts[1], UINT64_MAX, faces_) ||
        (counts.size() == 3 && !parse_unsigned(counts[2], UINT64_MAX, edges)))
      throw error("the counts " + quote_input(join_words(counts)) +
                  " are not non-negative integers");
    // a vertex line holds at least "0 0 0\n", a face line at least "1 0\n"
    const std::uint64_t available = lines_.remaining();
    check_count_fits(path_, lines_.line_number(), vertices_, 6, available, "vertices");
    check_count_fits(path_, lines_.line_number(), faces_, 4, available - 6 * vertices_,
                     "faces besides the vertices");
  }

  void parse_keyword(std::string_view keyword) {
    const std::string_view full = keyword;
    auto take = [&](std::string_view prefix) {
      if (keyword.substr(0, prefix.size()) != prefix)
        return false;
      keyword.remove_prefix(prefix.size());
      return true;
    };
    layout_.texture = take("ST") ? 2 : 0;
    layout_.colour = take("C");
    layout_.normal = take("N") ? 3 : 0;
    if (keyword == "4OFF" || keyword == "nOFF" || keyword == "4nOFF")
      throw error(quote_input(full) + " files (homogeneous or n-dimensional) are not supported");
    if (keyword != "OFF")
      throw error("not an OFF file: the first word is " + quote_input(full) + ", expected OFF");
  }

  std::array<double, 3> read_vertex(std::uint64_t i) {
    if (!next_content_line())
      throw error("the file ends after " + std::to_string(i) + " of the declared " +
                  std::to_string(vertices_) + " vertices");
    const std::size_t expected = 3 + layout_.normal + layout_.texture;
    const bool fits =
        words_.size() == expected ||
        (layout_.colour && (words_.size() == expected + 3 || words_.size() == expected + 4));
    if (!fits)
      throw error("vertex " + std::to_string(i) + " has " + std::to_string(words_.size()) +
                  " numbers, expected " + std::to_string(expected) +
                  (layout_.colour ? " plus a colour" : "") + " (x y z" +
                  (layout_.normal ? " nx ny nz" : "") + (layout_.texture ? " s t" : "") + ")");
    std::array<double, 3> p;
    for (std::size_t k = 0; k < words_.size(); ++k) {
      double value = 0;
      const Number_status status = parse_decimal(words_[k], value);
      if (status != Number_status::ok)
        throw error("vertex " + std::to_string(i) + ": " + number_problem(words_[k], status));
      if (k < 3)
        p[k] = value;
    }
    return p;
  }

  std::vector<std::size_t> read_face(std::uint64_t f) {
    if (!next_content_line())
      throw error("the file ends after " + std::to_string(f) + " of the declared " +
                  std::to_string(faces_) + " faces");
    std::uint64_t corners = 0;
    if (!parse_unsigned(words_[0], words_.size() - 1, corners) || corners == 0)
      throw error("face " + std::to_string(f) + ": the corner count " + quote_input(words_[0]) +
                  " is not a positive integer that the line's " +
                  std::to_string(words_.size() - 1) + " further numbers can hold");
    const std::size_t extra = words_.size() - 1 - corners; // a colour: index, RGB or RGBA
    if (extra != 0 && extra != 1 && extra != 3 && extra != 4)
      throw error("face " + std::to_string(f) + " has " + std::to_string(extra) +
                  " numbers after its " + std::to_string(corners) +
                  " corners (expected none, or a colour of 1, 3 or 4 numbers)");
    coloured_faces_ = coloured_faces_ || extra > 0;
    std::vector<std::size_t> face(corners);
    for (std::size_t k = 0; k < corners; ++k) {
      std::uint64_t index = 0;
      if (!parse_unsigned(words_[k + 1], vertices_ == 0 ? 0 : vertices_ - 1, index) ||
          vertices_ == 0)
        throw error("face " + std::to_string(f) + ": " + quote_input(words_[k + 1]) +
                    " is not a vertex index from 0 to " + std::to_string(vertices_) + " - 1");
      face[k] = index;
    }
    for (std::size_t k = corners + 1; k < words_.size(); ++k) {
      double value;
      const Number_status status = parse_decimal(words_[k], value);
      if (status != Number_status::ok)
        throw error("face " + std::to_string(f) + " colour: " + number_problem(words_[k], status));
    }
    return face;
  }

  static std::string join_words(const std::vector<std::string_view>& words) {
    std::string out;
    for (std::string_view w : words)
      out += (out.empty() ? "" : " ") + std::string(w);
    return out;
  }

  std::string path_;
  Text_lines lines_;
  std::vector<std::string_view> words_;
  Off_layout layout_;
  std::uint64_t vertices_ = 0, faces_ = 0;
  bool coloured_faces_ = false;
};

} // namespace internal

/// Reads an ASCII OFF file; every problem is an Input_error naming the file and the line.
inline Polygon_soup read_off(const std::string& path) {
  return read_polygon_soup_file<internal::Off_reader>(path);
}

} // namespace ddt

#endif // DDT_TOOL_OFF_READER_H
