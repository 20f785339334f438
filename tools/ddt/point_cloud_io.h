// Reading point clouds for `ddt reconstruct`: XYZ (x y z [nx ny nz] per line), CSV (header
// x,y,z), and the vertices of an OFF or PLY file (its faces, if any, are not used, and the user is
// told). Every problem is an Input_error naming the file and the line or point: nothing is skipped
// or merged silently.
#ifndef DDT_TOOL_POINT_CLOUD_IO_H
#define DDT_TOOL_POINT_CLOUD_IO_H

#include "csv.h"
#include "errors.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ddt {

/// A point cloud and where each point came from (the line of an XYZ / CSV file, or the vertex
/// index of a mesh file), for messages.
template <class Point_3> struct Point_cloud {
  std::vector<Point_3> points;
  std::vector<std::size_t> lines; // empty for mesh files: the vertex index names the point
  std::string path;
  std::size_t ignored_faces = 0;
  bool ignored_normals = false;

  std::string where(std::size_t i) const {
    return lines.empty()
               ? path + ": vertex " + std::to_string(i)
               : path + ":" + std::to_string(lines[i]) + " (point " + std::to_string(i) + ")";
  }
};

inline std::string lowercase_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

template <class Point_3> Point_cloud<Point_3> read_point_cloud(const std::string& path) {
  Point_cloud<Point_3> cloud;
  cloud.path = path;
  if (!std::ifstream(path))
    throw Input_error("cannot open " + path);
  const std::string extension = lowercase_extension(path);
  if (extension == "xyz" || extension == "pts" || extension == "txt") {
    Line_reader lines(path);
    std::string line;
    while (lines.next(line)) {
      std::istringstream fields(line);
      std::vector<std::string> words;
      for (std::string w; fields >> w;)
        words.push_back(w);
      if (words.size() != 3 && words.size() != 6)
        throw Input_error(path, lines.line_number(),
                          std::to_string(words.size()) +
                              " numbers, expected 3 (x y z) or 6 (x y z nx ny nz)");
      double c[3];
      for (std::size_t k = 0; k < words.size(); ++k) {
        double value;
        if (!parse_double(words[k], value))
          throw Input_error(path, lines.line_number(), "'" + words[k] + "' is not a number");
        if (!std::isfinite(value))
          throw Input_error(path, lines.line_number(), "'" + words[k] + "' is not a finite number");
        if (k < 3)
          c[k] = value;
      }
      cloud.ignored_normals = cloud.ignored_normals || words.size() == 6;
      cloud.points.emplace_back(c[0], c[1], c[2]);
      cloud.lines.push_back(lines.line_number());
    }
  } else if (extension == "csv") {
    Csv_reader csv(path);
    csv.reject_unknown_columns({"x", "y", "z"}, "x,y,z");
    for (const char* name : {"x", "y", "z"})
      if (!csv.has(name))
        throw Input_error(path, csv.header_line(),
                          std::string("no column '") + name + "' (expected x,y,z)");
    std::vector<double> row;
    while (csv.next_row(row)) {
      cloud.points.emplace_back(row[csv.index_of("x")], row[csv.index_of("y")],
                                row[csv.index_of("z")]);
      cloud.lines.push_back(csv.line_number());
    }
  } else if (extension == "off" || extension == "ply") {
    std::vector<std::vector<std::size_t>> faces;
    // CGAL's reader prints its own diagnostics on failure; ours names the file.
    if (!CGAL::IO::read_polygon_soup(path, cloud.points, faces))
      throw Input_error(path, 0, "cannot read the " + extension + " file (malformed?)");
    cloud.ignored_faces = faces.size();
    for (std::size_t i = 0; i < cloud.points.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(CGAL::to_double(cloud.points[i][k])))
          throw Input_error(cloud.where(i) + ": coordinate is not a finite number");
  } else {
    throw Input_error(path, 0,
                      "unknown point cloud format '." + extension +
                          "' (expected .xyz, .csv, .off or .ply)");
  }
  if (cloud.points.empty())
    throw Input_error(path, 0, "no points");

  // Exact duplicates: two samples cannot both be vertices of the triangulation.
  std::vector<std::size_t> order(cloud.points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return cloud.points[i] < cloud.points[j] || (cloud.points[i] == cloud.points[j] && i < j);
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (cloud.points[order[k - 1]] == cloud.points[order[k]])
      throw Input_error(cloud.where(order[k]) + ": the same point as " + cloud.where(order[k - 1]) +
                        " (remove duplicate samples: every sample becomes a vertex)");
  return cloud;
}

} // namespace ddt

#endif // DDT_TOOL_POINT_CLOUD_IO_H
