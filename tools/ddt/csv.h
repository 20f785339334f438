// Reading and writing the small text formats of the ddt program. Every value read keeps the line it
// came from, so that an error names the file and the line (`data.csv:7: 'abc' is not a number`).
#ifndef DDT_TOOL_CSV_H
#define DDT_TOOL_CSV_H

#include "errors.h"
#include "numbers.h"
#include "output_files.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace ddt {

inline std::string trim(const std::string& s) {
  const char* space = " \t\r\n";
  const std::size_t first = s.find_first_not_of(space);
  if (first == std::string::npos)
    return std::string();
  return s.substr(first, s.find_last_not_of(space) - first + 1);
}

inline std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(trim(line.substr(start, end - start)));
    if (end == std::string::npos)
      return fields;
    start = end + 1;
  }
}

/// The field separator of a delimited file, chosen from its header line: the first of ',', ';'
/// and tab that it contains, else runs of blanks (' ').
inline char detect_separator(const std::string& header) {
  for (char c : {',', ';', '\t'})
    if (header.find(c) != std::string::npos)
      return c;
  return ' ';
}

/// `split()`, or for ' ' the fields between runs of blanks and tabs.
inline std::vector<std::string> split_fields(const std::string& line, char separator) {
  if (separator != ' ')
    return split(line, separator);
  const char* blank = " \t";
  const std::string t = trim(line);
  std::vector<std::string> fields;
  for (std::size_t start = 0; start != std::string::npos && start < t.size();) {
    const std::size_t end = t.find_first_of(blank, start);
    fields.push_back(t.substr(start, end - start));
    start = t.find_first_not_of(blank, end);
  }
  if (fields.empty())
    fields.emplace_back();
  return fields;
}

inline std::string lower_case(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z')
      c = char(c - 'A' + 'a');
  return s;
}

inline std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i ? separator : "") + items[i];
  return out;
}

/// The lines of a text file that carry content, with their 1-based numbers: blank lines and lines
/// starting with '#' are skipped. The path "-" is standard input (named so in messages).
class Line_reader {
public:
  explicit Line_reader(const std::string& path)
      : path_(path == "-" ? "standard input" : path), in_(path == "-" ? "/dev/stdin" : path) {
    if (!in_)
      throw Input_error("cannot read " + path_ + ": " + std::strerror(errno));
    // a directory opens fine on Linux and only fails on the first read
    if (std::filesystem::is_directory(path))
      throw Input_error("cannot read " + path_ + ": " + std::strerror(EISDIR));
  }
  const std::string& path() const { return path_; }
  std::size_t line_number() const { return line_number_; }

  bool next(std::string& line) {
    while (read_line(line)) {
      ++line_number_;
      // a UTF-8 byte order mark (spreadsheet exports) is not part of the first column's name
      if (line_number_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
        line.erase(0, 3);
      line = trim(line);
      if (!line.empty() && line[0] != '#')
        return true;
    }
    if (in_.bad())
      throw Input_error(path_, line_number_, "read error");
    return false;
  }

private:
  // One line ended by LF, CRLF or a lone CR (classic Mac files), so that every convention gives the
  // same lines and line numbers.
  bool read_line(std::string& line) {
    line.clear();
    std::streambuf& buffer = *in_.rdbuf();
    typedef std::char_traits<char> Traits;
    for (;;) {
      const Traits::int_type c = buffer.sbumpc();
      if (Traits::eq_int_type(c, Traits::eof()))
        return !line.empty();
      if (c == '\n')
        return true;
      if (c == '\r') {
        if (buffer.sgetc() == '\n')
          buffer.sbumpc();
        return true;
      }
      line += Traits::to_char_type(c);
    }
  }

  std::string path_;
  std::ifstream in_;
  std::size_t line_number_ = 0;
};

/// The columns of a point file without a header (.xyz, .pts, .txt): x y, x y z, or x y z nx ny nz
/// by the number of fields on its first line; empty for other counts.
inline std::vector<std::string> implied_point_columns(std::size_t fields) {
  switch (fields) {
  case 2:
    return {"x", "y"};
  case 3:
    return {"x", "y", "z"};
  case 6:
    return {"x", "y", "z", "nx", "ny", "nz"};
  default:
    return {};
  }
}

/// A delimited file of numbers under a header line naming the columns: comma, semicolon, tab or
/// blank separated (detected from the header); names compare without case. A .xyz, .pts or .txt
/// file may leave the header out: its columns are then those of `implied_point_columns()`. Read in
/// two steps, so that the caller can check the header (and choose a mode from it) before any row
/// is parsed.
class Csv_reader {
public:
  /// `names` (the program's --columns), if not empty, name the columns instead of the file: its
  /// first line is then skipped if it is a header, read as data if it holds numbers.
  explicit Csv_reader(const std::string& path, const std::vector<std::string>& names = {})
      : lines_(path) {
    std::string line;
    if (!lines_.next(line))
      throw Input_error(path, 0, "empty file: expected a header line naming the columns");
    header_line_ = lines_.line_number();
    separator_ = detect_separator(line);
    columns_ = split_fields(lower_case(line), separator_);
    if (!names.empty())
      name_columns(path, line, names);
    else if (holds_numbers(columns_))
      imply_columns(path, line);
    else
      check_names(path, "in the header");
  }

  const std::string& path() const { return lines_.path(); }
  std::size_t header_line() const { return header_line_; }
  const std::vector<std::string>& columns() const { return columns_; }
  bool has(const std::string& name) const { return index_of(name) < columns_.size(); }
  std::size_t index_of(const std::string& name) const {
    std::size_t i = 0;
    while (i < columns_.size() && columns_[i] != name)
      ++i;
    return i;
  }

  /// Says on standard error which columns outside `used` are read but ignored (never silently:
  /// a misspelt column name shows up here).
  void note_unused_columns(const std::set<std::string>& used, const std::string& expected) const {
    // at most five named, so that a binary file read as CSV still gives a short message
    std::vector<std::string> unused;
    std::size_t more = 0;
    for (const std::string& name : columns_)
      if (!used.count(name)) {
        if (unused.size() < 5)
          unused.push_back(quote_input(name));
        else
          ++more;
      }
    if (more > 0)
      unused.push_back("and " + std::to_string(more) + " more");
    if (!unused.empty())
      std::cerr << "note: " << path()
                << (header_line_ ? ":" + std::to_string(header_line_) : std::string())
                << ": ignoring " << (unused.size() == 1 ? "column " : "columns ")
                << join(unused, ", ") << " (reading " << expected << ")\n";
  }

  /// Reads one data row into `values` (one finite number per column); false at the end.
  bool next_row(std::vector<double>& values) {
    std::string line;
    if (!first_row_.empty())
      line.swap(first_row_);
    else if (!lines_.next(line))
      return false;
    const std::vector<std::string> fields = split_fields(line, separator_);
    if (fields.size() != columns_.size())
      throw Input_error(path(), lines_.line_number(),
                        std::to_string(fields.size()) + " fields, expected " +
                            std::to_string(columns_.size()) + " (" +
                            quote_input(join(columns_, ","), 80) + ")");
    values.resize(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const Number_status status = parse_decimal(fields[i], values[i]);
      if (status != Number_status::ok)
        throw Input_error(path(), lines_.line_number(),
                          number_problem(fields[i], status) + " (column " + std::to_string(i + 1) +
                              ", " + quote_input(columns_[i]) + ")");
    }
    return true;
  }
  std::size_t line_number() const { return lines_.line_number(); }

private:
  // anything number-like (also nan, 1e-400) means the header line is missing
  static bool holds_numbers(const std::vector<std::string>& fields) {
    double number;
    for (const std::string& field : fields)
      if (parse_decimal(field, number) != Number_status::malformed)
        return true;
    return false;
  }

  void check_names(const std::string& path, const std::string& where) const {
    std::set<std::string> seen;
    for (const std::string& name : columns_) {
      if (name.empty())
        throw Input_error(path, header_line_, "empty column name " + where);
      if (!seen.insert(name).second)
        throw Input_error(path, header_line_,
                          "column " + quote_input(name) + " appears twice " + where);
    }
  }

  /// The columns named by the caller; the first line is data if it holds numbers.
  void name_columns(const std::string& path, const std::string& line,
                    const std::vector<std::string>& names) {
    const std::size_t fields = data_fields(line);
    if (names.size() != fields)
      throw Input_error(path, header_line_,
                        "--columns names " + std::to_string(names.size()) + " columns, but line " +
                            std::to_string(header_line_) + " has " + std::to_string(fields) +
                            " fields");
    if (holds_numbers(columns_))
      keep_as_first_row(line);
    columns_.clear();
    for (const std::string& name : names)
      columns_.push_back(lower_case(name));
    check_names(path, "in --columns");
  }

  /// A first line of numbers: the columns of a headerless point file, or an error.
  void imply_columns(const std::string& path, const std::string& line) {
    const std::string extension = lowercase_extension(path);
    if (extension != "xyz" && extension != "pts" && extension != "txt")
      throw Input_error(path, header_line_,
                        "missing header: the first line " + quote_input(line) +
                            " holds numbers; expected column names such as x,y,f (only .xyz, "
                            ".pts and .txt point files may leave the header out)");
    const std::size_t fields = data_fields(line);
    columns_ = implied_point_columns(fields);
    if (columns_.empty())
      throw Input_error(path, header_line_,
                        std::to_string(fields) +
                            " numbers on the first line of a point file "
                            "without a header: expected x y, x y z or x y z nx ny nz (or a header "
                            "line naming the columns)");
    keep_as_first_row(line);
  }

  /// The number of fields of `line` read as data; blanks and tabs mix freely in data rows, so a
  /// tab separates as a blank does.
  std::size_t data_fields(const std::string& line) {
    if (separator_ == '\t')
      separator_ = ' ';
    return split_fields(line, separator_).size();
  }

  /// The first line is a data row (there is no header line): next_row() returns it first.
  void keep_as_first_row(const std::string& line) {
    first_row_ = line;
    header_line_ = 0;
  }

  Line_reader lines_;
  std::size_t header_line_ = 0; // 0: the columns are implied (no header line)
  char separator_ = ',';
  std::vector<std::string> columns_;
  std::string first_row_; // the first data row of a headerless file, read with the "header"
};

/// Where the rows of a data file came from, for messages about a row ("row 3 (data.csv:5)").
struct Row_origin {
  std::string path;
  std::vector<std::size_t> lines;
  std::string line(std::size_t row) const { return path + ":" + std::to_string(lines[row]); }
  std::string describe(std::size_t row) const {
    return "row " + std::to_string(row) + " (" + line(row) + ")";
  }
};

/// Writes a CSV file, complete or not at all (see Staged_output); errors (unwritable path, full
/// disk) name the file.
class Csv_writer {
public:
  Csv_writer(const std::string& path, const std::vector<std::string>& columns)
      : file_(path), out_(file_.path()) {
    if (!out_)
      throw Input_error("cannot write " + path + ": " + std::strerror(errno));
    out_ << join(columns, ",") << '\n';
  }
  void write_row(const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i)
      out_ << (i ? "," : "") << format_double(values[i]);
    out_ << '\n';
  }
  void close() {
    out_.close();
    if (!out_)
      throw Input_error("cannot write " + file_.final_path() + ": write failed");
    file_.commit();
  }

private:
  Staged_output file_;
  std::ofstream out_;
};

} // namespace ddt

#endif // DDT_TOOL_CSV_H
