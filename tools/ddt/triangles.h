// A user-given triangulation (`--triangles FILE`): reading, validation and the Surface_mesh built
// from it. The interpolants assume a manifold, consistently oriented mesh of non-degenerate
// triangles, so every violation is reported with the line of the offending triangle instead of
// being repaired.
#ifndef DDT_TOOL_TRIANGLES_H
#define DDT_TOOL_TRIANGLES_H

#include "csv.h"
#include "errors.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace ddt {

typedef std::array<std::size_t, 3> Triangle;

struct Triangle_list {
  std::string path;
  std::vector<Triangle> triangles;
  std::vector<std::size_t> lines; // line of each triangle in `path`

  std::string where(std::size_t t) const { return path + ":" + std::to_string(lines[t]); }
  std::string describe(std::size_t t) const {
    const Triangle& v = triangles[t];
    return "triangle (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
           std::to_string(v[2]) + ")";
  }
};

/// One triangle a line, three 0-based row indices separated by commas and/or white space.
/// Checks indices against the `rows` of the data and rejects triangles that repeat a vertex.
inline Triangle_list read_triangles(const std::string& path, std::size_t rows) {
  Triangle_list list;
  list.path = path;
  Line_reader reader(path);
  std::string line;
  while (reader.next(line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::vector<std::string> fields;
    for (const std::string& f : split(line, ' '))
      if (!f.empty())
        fields.push_back(f);
    const std::size_t at = reader.line_number();
    if (fields.size() != 3)
      throw Input_error(
          path, at, std::to_string(fields.size()) + " fields, expected 3 row indices (a triangle)");
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      const std::string& f = fields[k];
      if (f.find_first_not_of("0123456789") != std::string::npos)
        throw Input_error(path, at,
                          quote_input(f) + " is not a row index (a non-negative integer)");
      std::uint64_t index = 0;
      if (rows == 0 || !parse_unsigned(f, rows - 1, index))
        throw Input_error(path, at,
                          "row index " + quote_input(f) + " is out of range: the data has " +
                              std::to_string(rows) + " rows (indices 0 to " +
                              std::to_string(rows - 1) + ")");
      t[k] = index;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Input_error(path, at,
                        "the triangle repeats a vertex: " + fields[0] + " " + fields[1] + " " +
                            fields[2]);
    list.triangles.push_back(t);
    list.lines.push_back(at);
  }
  if (list.triangles.empty())
    throw Input_error(path, 0, "no triangles");
  return list;
}

namespace internal {

inline std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

// Around every vertex the incident triangles must form one fan (connected through the edges at
// the vertex); two fans that only touch at the vertex make it non-manifold.
inline void check_vertex_fans(const Triangle_list& list, const Row_origin& rows) {
  // (vertex, neighbour, triangle) for both edges of every corner, grouped by vertex
  std::vector<std::array<std::size_t, 3>> corners;
  for (std::size_t t = 0; t < list.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Triangle& v = list.triangles[t];
      corners.push_back({{v[k], v[(k + 1) % 3], t}});
      corners.push_back({{v[k], v[(k + 2) % 3], t}});
    }
  std::sort(corners.begin(), corners.end());
  for (std::size_t begin = 0; begin < corners.size();) {
    std::size_t end = begin;
    while (end < corners.size() && corners[end][0] == corners[begin][0])
      ++end;
    // local union-find over the triangles around this vertex
    std::vector<std::size_t> triangles;
    for (std::size_t i = begin; i < end; ++i)
      triangles.push_back(corners[i][2]);
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    auto local = [&](std::size_t t) {
      return static_cast<std::size_t>(std::lower_bound(triangles.begin(), triangles.end(), t) -
                                      triangles.begin());
    };
    std::vector<std::size_t> parent(triangles.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    for (std::size_t i = begin + 1; i < end; ++i)
      if (corners[i][1] == corners[i - 1][1])
        parent[find_root(parent, local(corners[i][2]))] =
            find_root(parent, local(corners[i - 1][2]));
    for (std::size_t i = 1; i < triangles.size(); ++i)
      if (find_root(parent, i) != find_root(parent, 0)) {
        throw Input_error(list.where(triangles[i]), 0,
                          "vertex " + rows.describe(corners[begin][0]) +
                              " is non-manifold: its triangles form separate fans that only "
                              "touch at the vertex (e.g. the triangles on lines " +
                              std::to_string(list.lines[triangles[0]]) + " and " +
                              std::to_string(list.lines[triangles[i]]) + ")");
      }
    begin = end;
  }
}

} // namespace internal

/// Checks that the triangles form a manifold, consistently oriented mesh of non-degenerate
/// triangles using every row. `degenerate(t)` is the exact collinearity test of the geometry.
template <class IsDegenerate>
void check_triangles(const Triangle_list& list, const Row_origin& rows, IsDegenerate degenerate) {
  const std::size_t n = list.triangles.size();
  std::map<Triangle, std::size_t> vertex_sets;
  // undirected edge -> triangles using it, with the direction each one traverses it
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, bool>>> edges;
  std::vector<bool> used(rows.lines.size(), false);
  for (std::size_t t = 0; t < n; ++t) {
    const Triangle& v = list.triangles[t];
    if (degenerate(v))
      throw Input_error(list.where(t), 0,
                        list.describe(t) + " is degenerate: its vertices are collinear");
    Triangle sorted = v;
    std::sort(sorted.begin(), sorted.end());
    const auto inserted = vertex_sets.emplace(sorted, t);
    if (!inserted.second)
      throw Input_error(list.where(t), 0,
                        list.describe(t) + " repeats the triangle on line " +
                            std::to_string(list.lines[inserted.first->second]));
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = v[k], b = v[(k + 1) % 3];
      used[a] = true;
      auto& users = edges[{std::min(a, b), std::max(a, b)}];
      const std::string edge = std::to_string(a) + "-" + std::to_string(b);
      if (users.size() == 2)
        throw Input_error(list.where(t), 0,
                          "edge " + edge + " of " + list.describe(t) +
                              " is already shared by the triangles on lines " +
                              std::to_string(list.lines[users[0].first]) + " and " +
                              std::to_string(list.lines[users[1].first]) +
                              ": the triangles are non-manifold");
      if (users.size() == 1 && users[0].second == (a < b))
        throw Input_error(list.where(t), 0,
                          list.describe(t) + " traverses edge " + std::to_string(a) + "->" +
                              std::to_string(b) +
                              " in the same direction as the triangle on line " +
                              std::to_string(list.lines[users[0].first]) +
                              ": inconsistent orientation (list every triangle with its vertices "
                              "in the same rotational sense)");
      users.emplace_back(t, a < b);
    }
  }
  internal::check_vertex_fans(list, rows);
  for (std::size_t r = 0; r < used.size(); ++r)
    if (!used[r])
      throw Input_error(rows.line(r), 0,
                        "row " + std::to_string(r) + " is in no triangle of " + list.path +
                            ": every site must be a vertex");
}

/// The mesh of a checked triangle list: vertex i is row i, face t is triangle t.
template <class Point_3>
CGAL::Surface_mesh<Point_3> build_mesh(const std::vector<Point_3>& points,
                                       const Triangle_list& list) {
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  Mesh mesh;
  for (const Point_3& p : points)
    mesh.add_vertex(p);
  for (std::size_t t = 0; t < list.triangles.size(); ++t) {
    const Triangle& v = list.triangles[t];
    auto index = [](std::size_t i) {
      return typename Mesh::Vertex_index(static_cast<typename Mesh::size_type>(i));
    };
    if (mesh.add_face(index(v[0]), index(v[1]), index(v[2])) == Mesh::null_face())
      throw Input_error(list.where(t), 0, list.describe(t) + " does not fit into a manifold mesh");
  }
  return mesh;
}

/// A triangulation of planar sites (points with z = 0) must not fold or overlap itself: all
/// triangles have the same orientation, and no two triangles' interiors meet.
template <class Point_3>
void check_planar_embedding(const CGAL::Surface_mesh<Point_3>& mesh, const Triangle_list& list) {
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel K;
  auto orientation = [&](std::size_t t) {
    const Triangle& v = list.triangles[t];
    auto p = [&](int k) {
      const Point_3& q = mesh.point(typename CGAL::Surface_mesh<Point_3>::Vertex_index(
          static_cast<typename CGAL::Surface_mesh<Point_3>::size_type>(v[k])));
      return typename K::Point_2(q.x(), q.y());
    };
    return CGAL::orientation(p(0), p(1), p(2));
  };
  const CGAL::Orientation first = orientation(0);
  for (std::size_t t = 1; t < list.triangles.size(); ++t)
    if (orientation(t) != first)
      throw Input_error(list.where(t), 0,
                        list.describe(t) + " is " +
                            (first == CGAL::LEFT_TURN ? "clockwise" : "counter-clockwise") +
                            " while the triangle on line " + std::to_string(list.lines[0]) +
                            " is not: the triangles fold over (in the plane, all triangles must "
                            "have the same orientation)");
  typedef typename CGAL::Surface_mesh<Point_3>::Face_index Face_index;
  std::vector<std::pair<Face_index, Face_index>> overlaps;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(overlaps));
  if (overlaps.empty())
    return;
  // report the overlap that appears first in the file, as for every other error
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& o : overlaps) {
    const std::size_t a = std::size_t(o.first), b = std::size_t(o.second);
    pairs.emplace_back(std::max(a, b), std::min(a, b));
  }
  const auto first_pair = *std::min_element(pairs.begin(), pairs.end());
  throw Input_error(list.where(first_pair.first), 0,
                    list.describe(first_pair.first) + " overlaps the triangle on line " +
                        std::to_string(list.lines[first_pair.second]) +
                        ": a planar triangulation must not overlap itself");
}

} // namespace ddt

#endif // DDT_TOOL_TRIANGLES_H
