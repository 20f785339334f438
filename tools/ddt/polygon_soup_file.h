// What the OFF and PLY readers of the ddt program share: the polygon soup they return, the file
// contents, lines and words of text, and the rule that a declared count is checked against the
// size of the file before anything is allocated for it.
//
// CGAL 5.5's `CGAL::IO::read_polygon_soup` is not used for user files (checked with Debian's
// libcgal-dev 5.5.1): for a PLY whose x/y/z are integers or lists, its PLY_reader.h:419 casts the
// property to float, asserts the cast did not fail and, in release builds, dereferences the null
// pointer (segmentation fault); a property line before any element, or a misspelt element line,
// is a segmentation fault too; a PLY without x/y/z reads as points at the origin; and its OFF
// reader reads the declared number of vertices and ignores any lines after them without a word.
#ifndef DDT_TOOL_POLYGON_SOUP_FILE_H
#define DDT_TOOL_POLYGON_SOUP_FILE_H

#include "errors.h"
#include "numbers.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace ddt {

/// The vertices and faces of a mesh file, validated: finite coordinates, faces of at least three
/// distinct-index corners that name existing vertices.
struct Polygon_soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
  /// What the file holds that a polygon soup has no room for ("vertex property nx", "element
  /// edge"), so that the caller can tell the user.
  std::vector<std::string> ignored;
};

/// The whole file, read as bytes.
inline std::string read_file_contents(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw Input_error("cannot read " + path + ": " + std::strerror(EISDIR));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Input_error("cannot open " + path + ": " + std::strerror(errno));
  // in one read where the size is known (a regular file), else (a pipe) as a stream
  std::string contents;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0 && in) {
    contents.resize(std::size_t(size));
    in.read(&contents[0], size);
    contents.resize(std::size_t(in.gcount()));
  } else {
    in.clear();
    contents.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (in.bad())
    throw Input_error(path, 0, "read error");
  return contents;
}

/// The lines of a text (ended by LF, CRLF or a lone CR), with 1-based numbers.
class Text_lines {
public:
  Text_lines(std::string_view text, std::size_t first_line_number = 1)
      : text_(text), next_number_(first_line_number) {}

  bool next(std::string_view& line) {
    if (position_ >= text_.size())
      return false;
    std::size_t end = position_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r')
      ++end;
    line = text_.substr(position_, end - position_);
    position_ = end;
    if (position_ < text_.size())
      position_ +=
          (text_[position_] == '\r' && position_ + 1 < text_.size() && text_[position_ + 1] == '\n')
              ? 2
              : 1;
    number_ = next_number_++;
    return true;
  }
  std::size_t line_number() const { return number_; }
  /// Bytes not read yet.
  std::size_t remaining() const { return text_.size() - position_; }
  std::size_t position() const { return position_; }

private:
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t number_ = 0;
  std::size_t next_number_;
};

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r' || c == '\n';
}

/// The words of a line separated by white space, into `words` (cleared first).
inline void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > start)
      words.push_back(line.substr(start, i - start));
  }
}

/// Throws unless `count` items of at least `bytes_each` bytes fit into the `available` bytes: a
/// header cannot make the reader allocate more than the file could hold.
inline void check_count_fits(const std::string& path, std::size_t line, std::uint64_t count,
                             std::uint64_t bytes_each, std::uint64_t available,
                             const std::string& what) {
  if (bytes_each > 0 && count > available / bytes_each)
    throw Input_error(path, line,
                      "declares " + std::to_string(count) + " " + what + ", but the " +
                          std::to_string(available) +
                          " bytes after the header cannot hold that many (truncated file or a "
                          "wrong count?)");
}

/// Throws unless every coordinate is finite and every face corner names an existing vertex. Faces
/// are not checked further here: a point cloud does not use them, and a caller that builds a mesh
/// repairs degenerate faces with CGAL (and says so).
inline void validate_polygon_soup(const std::string& path, const Polygon_soup& soup) {
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    for (double c : soup.points[i])
      if (!std::isfinite(c))
        throw Input_error(path + ": vertex " + std::to_string(i) +
                          ": a coordinate is not a finite number");
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (std::size_t index : soup.faces[f])
      if (index >= soup.points.size())
        throw Input_error(path + ": face " + std::to_string(f) + ": vertex index " +
                          std::to_string(index) + " is out of range (the file has " +
                          std::to_string(soup.points.size()) + " vertices)");
}

/// Reads the file at `path` with `Reader` (constructed from the path and the contents, with a
/// member read() returning the soup) and validates the soup.
template <class Reader> Polygon_soup read_polygon_soup_file(const std::string& path) {
  const std::string text = read_file_contents(path);
  Polygon_soup soup = Reader(path, text).read();
  validate_polygon_soup(path, soup);
  return soup;
}

} // namespace ddt

#endif // DDT_TOOL_POLYGON_SOUP_FILE_H
