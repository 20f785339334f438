// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Remeshing in the parameter domain (Hormann, "From scattered samples to smooth surfaces",
// section 4): a regular planar mesh in the uv domain, lifted to 3D by the barycentric coordinates
// of each planar vertex in the parameter triangle that contains it, with optional area-equalizing
// smoothing in the plane. Remeshing in the plane rather than in R^3 is the point of that section:
// it is simple once a valid parameterization of the triangulation is known.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_REMESH_IN_PARAMETER_DOMAIN_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_REMESH_IN_PARAMETER_DOMAIN_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/internal/Mesh_parameterization_helpers.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The regular planar mesh `remesh_in_parameter_domain()` lifts.
enum class Remesh_pattern {
  /// n x n vertices (i/(n-1), j/(n-1)) on [0,1]^2, (n-1)^2 quadrilaterals (or 2(n-1)^2
  /// triangles, each cell split along its diagonal (i,j)-(i+1,j+1)); needs a parameterization
  /// covering the unit square (square border).
  quad_grid,
  /// The unit square split into two triangles along its diagonal (0,0)-(1,1), refined by `levels`
  /// 1-to-4 splits: (2^L+1)^2 vertices, 2 4^L triangles with subdivision connectivity; needs a
  /// parameterization covering the unit square (square border).
  triangle_subdivision,
  /// An equilateral base triangle (one vertex straight below the centre) inscribed in the
  /// largest circle centred at (1/2, 1/2) that lies in the uv domain (for a circle border: the
  /// circle inscribed in the border polygon), refined by `levels` 1-to-4 splits: (2^L+1)(2^L+2)/2
  /// vertices and 4^L triangles.
  inscribed_triangle_subdivision
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The names of the `Remesh_pattern` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Remesh_pattern>, 3>& choice_names(Remesh_pattern) {
  static const std::array<Choice_name<Remesh_pattern>, 3> names{
      {{"grid", Remesh_pattern::quad_grid},
       {"subdivision", Remesh_pattern::triangle_subdivision},
       {"triangle", Remesh_pattern::inscribed_triangle_subdivision}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// Outcome of `remesh_in_parameter_domain()`.
enum class Remesh_status {
  /// The output mesh is written.
  success,
  /// The input mesh has no face.
  empty_mesh,
  /// A face of the input mesh is not a triangle.
  not_a_triangle_mesh,
  /// The resolution is out of range (quad grid: 2 <= n <= 32768; subdivision: levels <= 15).
  invalid_resolution,
  /// Some uv triangles have the opposite orientation of the others (flipped): point location
  /// would be ambiguous. (Degenerate uv triangles are left out of point location instead.)
  flipped_parameterization,
  /// A planar remesh vertex lies farther than the tolerance from the uv domain (e.g. a quad grid
  /// over a circle-border parameterization).
  point_outside_domain
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// A short English description of a status.
inline const char* status_message(Remesh_status status) {
  switch (status) {
  case Remesh_status::success:
    return "success";
  case Remesh_status::empty_mesh:
    return "the mesh has no face";
  case Remesh_status::not_a_triangle_mesh:
    return "the mesh has a face that is not a triangle";
  case Remesh_status::invalid_resolution:
    return "the resolution is out of range";
  case Remesh_status::flipped_parameterization:
    return "the parameterization has flipped triangles";
  case Remesh_status::point_outside_domain:
    return "a remesh vertex lies outside the parameter domain";
  }
  return "unknown status";
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `remesh_in_parameter_domain()` did. Areas are those of the lifted (spatial) triangles of
/// the planar remesh (a quadrilateral counts as its two triangles).
template <class Point_3> struct Remesh_result {
  /// `success` or what went wrong.
  Remesh_status status = Remesh_status::success;
  /// Why it failed, empty on success.
  std::string message;
  /// The lifted vertices, row-major (row j = v index, column i = u index), for `quad_grid` and
  /// `triangle_subdivision`; empty for `inscribed_triangle_subdivision`. What a tensor-product
  /// B-spline interpolation takes.
  std::vector<Point_3> grid;
  /// The number of rows (v values) of `grid`.
  std::size_t rows = 0;
  /// The number of columns (u values) of `grid`.
  std::size_t cols = 0;
  /// Planar vertices outside the uv domain by at most the tolerance, moved to the closest point
  /// of the domain before lifting.
  std::size_t snapped_points = 0;
  /// The largest distance of a snapped planar vertex to the uv domain.
  double max_snap_distance = 0;
  /// max / min spatial triangle area before the area-equalizing smoothing.
  double area_ratio_before = 0;
  /// max / min spatial triangle area after the smoothing (equal to before when it does not run).
  double area_ratio_after = 0;
  /// Coefficient of variation (standard deviation / mean) of the spatial triangle areas before
  /// the smoothing.
  double area_variation_before = 0;
  /// Coefficient of variation of the spatial triangle areas after the smoothing.
  double area_variation_after = 0;
  /// Degenerate (zero-area) uv triangles, left out of the point location.
  std::size_t degenerate_triangles = 0;
  /// Smoothing moves made.
  std::size_t accepted_moves = 0;
  /// Smoothing moves refused (they would flip or degenerate a planar triangle, or leave the
  /// domain, even when halved four times).
  std::size_t rejected_moves = 0;
};

namespace internal_np {
struct area_equalizing_iterations_t {};
struct output_triangles_t {};
struct domain_tolerance_t {};
} // namespace internal_np

namespace parameters {
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `remesh_in_parameter_domain()`: sweeps of the area-equalizing smoothing
/// of the planar remesh (default 0: none).
CGAL_DDT_PACKAGE_PARAMETER(area_equalizing_iterations, std::size_t)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `remesh_in_parameter_domain()`: `quad_grid` writes triangles instead of
/// quadrilaterals (default false).
CGAL_DDT_PACKAGE_PARAMETER(output_triangles, bool)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `remesh_in_parameter_domain()`: the largest distance, in uv units, from a
/// planar remesh vertex to the uv domain that is snapped to the domain instead of reported as
/// `point_outside_domain` (default 1e-9).
CGAL_DDT_PACKAGE_PARAMETER(domain_tolerance, double)
} // namespace parameters

namespace internal {

// Point location in the uv triangles: an AABB tree of the uv triangles in the plane z = 0.
class Parameter_domain_locator {
  typedef CGAL::Epick K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

public:
  // uv[3 f + i] and xyz[3 f + i]: corner i of face f.
  Parameter_domain_locator(std::vector<std::array<double, 2>> uv, std::vector<Point3d> xyz)
      : m_uv(std::move(uv)), m_xyz(std::move(xyz)) {
    for (std::size_t f = 0; 3 * f < m_uv.size(); ++f)
      m_triangles.emplace_back(point(3 * f), point(3 * f + 1), point(3 * f + 2));
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.build();
    m_tree.accelerate_distance_queries();
  }

  // The lifted point of (u, v) and the distance from (u, v) to the domain; the closest point of
  // the domain is lifted when (u, v) is outside.
  Point3d lift(double u, double v, double& distance) const {
    const K::Point_3 q(u, v, 0);
    const auto closest = m_tree.closest_point_and_primitive(q);
    distance = std::sqrt(CGAL::squared_distance(q, closest.first));
    const std::size_t f = std::size_t(closest.second - m_triangles.begin());
    const double x = closest.first.x(), y = closest.first.y();
    const auto& a = m_uv[3 * f];
    const auto& b = m_uv[3 * f + 1];
    const auto& c = m_uv[3 * f + 2];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    double w[3] = {((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area,
                   ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area, 0};
    w[2] = 1 - w[0] - w[1];
    // The closest point is in the triangle up to round-off: clamp before lifting.
    for (double& wi : w)
      wi = (std::max)(wi, 0.0);
    const double sum = w[0] + w[1] + w[2];
    double p[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        p[k] += w[i] / sum * m_xyz[3 * f + std::size_t(i)][k];
    return {p[0], p[1], p[2]};
  }

private:
  K::Point_3 point(std::size_t i) const { return K::Point_3(m_uv[i][0], m_uv[i][1], 0); }

  std::vector<std::array<double, 2>> m_uv;
  std::vector<Point3d> m_xyz;
  std::vector<K::Triangle_3> m_triangles;
  Tree m_tree;
};

// The planar remesh: positions, internal triangles (counterclockwise), output faces, border flags.
struct Planar_remesh {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<char> on_border, is_corner;
};

inline Planar_remesh square_grid(std::size_t n, bool quads) {
  Planar_remesh r;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      r.points.push_back({double(i) / double(n - 1), double(j) / double(n - 1)});
      r.on_border.push_back(i == 0 || j == 0 || i + 1 == n || j + 1 == n);
      r.is_corner.push_back((i == 0 || i + 1 == n) && (j == 0 || j + 1 == n));
    }
  for (std::size_t j = 0; j + 1 < n; ++j)
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const std::size_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      r.triangles.push_back({a, b, c});
      r.triangles.push_back({a, c, d});
      if (quads) {
        r.faces.push_back({a, b, c, d});
      } else {
        r.faces.push_back({a, b, c});
        r.faces.push_back({a, c, d});
      }
    }
  return r;
}

inline Planar_remesh triangle_lattice(const std::array<double, 2>& A,
                                      const std::array<double, 2>& B,
                                      const std::array<double, 2>& C, std::size_t m) {
  Planar_remesh r;
  // index of lattice point (a, b), a + b <= m: rows of constant b
  std::vector<std::size_t> row_start(m + 2, 0);
  for (std::size_t b = 0; b <= m; ++b)
    row_start[b + 1] = row_start[b] + (m + 1 - b);
  auto index = [&](std::size_t a, std::size_t b) { return row_start[b] + a; };
  for (std::size_t b = 0; b <= m; ++b)
    for (std::size_t a = 0; a + b <= m; ++a) {
      const double s = double(a) / double(m), t = double(b) / double(m);
      r.points.push_back({A[0] + s * (B[0] - A[0]) + t * (C[0] - A[0]),
                          A[1] + s * (B[1] - A[1]) + t * (C[1] - A[1])});
      r.on_border.push_back(a == 0 || b == 0 || a + b == m);
      r.is_corner.push_back((a == 0 && b == 0) || a == m || b == m);
    }
  for (std::size_t b = 0; b < m; ++b)
    for (std::size_t a = 0; a + b < m; ++a) {
      r.triangles.push_back({index(a, b), index(a + 1, b), index(a, b + 1)});
      if (a + b + 2 <= m)
        r.triangles.push_back({index(a + 1, b), index(a + 1, b + 1), index(a, b + 1)});
    }
  for (const auto& t : r.triangles)
    r.faces.push_back({t[0], t[1], t[2]});
  return r;
}

inline double triangle_area_3(const Point3d& a, const Point3d& b, const Point3d& c) {
  return 0.5 * length3(CGAL::cross_product(b - a, c - a));
}

// max/min and coefficient of variation of the spatial triangle areas.
inline void area_statistics(const Planar_remesh& r, const std::vector<Point3d>& lifted,
                            double& ratio, double& variation) {
  double mn = std::numeric_limits<double>::infinity(), mx = 0, sum = 0, sum2 = 0;
  for (const auto& t : r.triangles) {
    const double a = triangle_area_3(lifted[t[0]], lifted[t[1]], lifted[t[2]]);
    mn = (std::min)(mn, a);
    mx = (std::max)(mx, a);
    sum += a;
    sum2 += a * a;
  }
  const double count = double(r.triangles.size());
  const double mean = sum / count;
  ratio = mn > 0 ? mx / mn : std::numeric_limits<double>::infinity();
  variation = mean > 0 ? std::sqrt((std::max)(sum2 / count - mean * mean, 0.0)) / mean : 0;
}

inline bool is_ccw(const std::array<double, 2>& a, const std::array<double, 2>& b,
                   const std::array<double, 2>& c) {
  typedef CGAL::Epick::Point_2 P;
  return CGAL::orientation(P(a[0], a[1]), P(b[0], b[1]), P(c[0], c[1])) == CGAL::POSITIVE;
}

// Gauss-Seidel sweeps in index order: each vertex moves to the average of its planar neighbours
// weighted by the spatial areas of the lifted triangles it shares with them (moving toward a
// neighbour shrinks the triangles on that edge, so large spatial triangles shrink). A border
// vertex other than a corner of the pattern uses its two border neighbours only, so it slides
// along its (straight) side.
inline void equalize_areas(Planar_remesh& r, std::vector<Point3d>& lifted,
                           const Parameter_domain_locator& locator, std::size_t sweeps,
                           double tolerance, std::size_t& accepted, std::size_t& rejected) {
  const std::size_t n = r.points.size();
  std::vector<std::vector<std::size_t>> incident(n);
  for (std::size_t t = 0; t < r.triangles.size(); ++t)
    for (std::size_t v : r.triangles[t])
      incident[v].push_back(t);
  // Border edges: in exactly one triangle.
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& t : r.triangles)
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
      edges.push_back({(std::min)(a, b), (std::max)(a, b)});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<std::size_t>> border_neighbours(n);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
      ++j;
    if (j - i == 1) {
      border_neighbours[edges[i].first].push_back(edges[i].second);
      border_neighbours[edges[i].second].push_back(edges[i].first);
    }
    i = j;
  }
  for (std::size_t sweep = 0; sweep < sweeps; ++sweep)
    for (std::size_t v = 0; v < n; ++v) {
      const bool border = r.on_border[v];
      if (r.is_corner[v] || (border && border_neighbours[v].size() != 2))
        continue;
      double weight = 0, x = 0, y = 0;
      for (std::size_t t : incident[v]) {
        const auto& tri = r.triangles[t];
        const auto &p0 = r.points[tri[0]], &p1 = r.points[tri[1]], &p2 = r.points[tri[2]];
        const double planar =
            0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]));
        const double a = triangle_area_3(lifted[tri[0]], lifted[tri[1]], lifted[tri[2]]) / planar;
        for (std::size_t w : tri) {
          if (w == v)
            continue;
          if (border && w != border_neighbours[v][0] && w != border_neighbours[v][1])
            continue;
          weight += a;
          x += a * r.points[w][0];
          y += a * r.points[w][1];
        }
      }
      if (!(weight > 0)) {
        ++rejected;
        continue;
      }
      const std::array<double, 2> old = r.points[v];
      std::array<double, 2> target{x / weight, y / weight};
      bool done = false;
      for (int halving = 0; halving <= 4 && !done; ++halving) {
        bool valid = true;
        for (std::size_t t : incident[v]) {
          std::array<std::array<double, 2>, 3> p;
          for (int i = 0; i < 3; ++i) {
            const std::size_t w = r.triangles[t][std::size_t(i)];
            p[std::size_t(i)] = w == v ? target : r.points[w];
          }
          if (!is_ccw(p[0], p[1], p[2])) {
            valid = false;
            break;
          }
        }
        double distance = 0;
        Point3d q = CGAL::ORIGIN;
        if (valid) {
          q = locator.lift(target[0], target[1], distance);
          valid = distance <= tolerance;
        }
        if (valid) {
          r.points[v] = target;
          lifted[v] = q;
          done = true;
        } else {
          target = {0.5 * (old[0] + target[0]), 0.5 * (old[1] + target[1])};
        }
      }
      if (done)
        ++accepted;
      else
        ++rejected;
    }
}

/// The uv and 3D corners of every face and the orientation of its uv triangle, and the signed
/// area of the uv domain; false if a face is not a triangle.
template <class TriangleMesh, class UVMap, class VertexPointMap>
bool parameter_domain_faces(const TriangleMesh& mesh, const UVMap& uv_map,
                            const VertexPointMap& vpm, std::vector<std::array<double, 2>>& uv,
                            std::vector<Point3d>& xyz, std::vector<CGAL::Orientation>& orientations,
                            double& signed_area) {
  signed_area = 0;
  for (auto f : faces(mesh)) {
    if (CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size() != 3)
      return false;
    const auto h = halfedge(f, mesh);
    const auto a = get(uv_map, source(h, mesh)), b = get(uv_map, target(h, mesh)),
               c = get(uv_map, target(next(h, mesh), mesh));
    for (const auto* p : {&a, &b, &c})
      uv.push_back({CGAL::to_double(p->x()), CGAL::to_double(p->y())});
    for (auto v : {source(h, mesh), target(h, mesh), target(next(h, mesh), mesh)})
      xyz.push_back(to_point3(get(vpm, v)));
    orientations.push_back(uv_orientation(a, b, c));
    signed_area += signed_area_2(a, b, c);
  }
  return true;
}

/// Leaves the degenerate uv triangles (e.g. three border vertices on one side of a square border)
/// out of `uv` and `xyz`: they cover no area of the domain, point location ignores them, their
/// neighbours cover their edges. Returns how many there were.
inline std::size_t drop_degenerate_uv_triangles(const std::vector<CGAL::Orientation>& orientations,
                                                std::vector<std::array<double, 2>>& uv,
                                                std::vector<Point3d>& xyz) {
  std::size_t kept = 0, degenerate = 0;
  for (std::size_t f = 0; f < orientations.size(); ++f) {
    if (orientations[f] == CGAL::COLLINEAR) {
      ++degenerate;
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      uv[3 * kept + k] = uv[3 * f + k];
      xyz[3 * kept + k] = xyz[3 * f + k];
    }
    ++kept;
  }
  uv.resize(3 * kept);
  xyz.resize(3 * kept);
  return degenerate;
}

/// The radius of the largest circle centred at (1/2, 1/2) inside the uv domain: the distance to
/// the border edges (the edges of exactly one uv triangle).
inline double inscribed_radius_at_centre(const std::vector<std::array<double, 2>>& uv) {
  double radius = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::array<double, 4>, int>> edges;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const auto& p = uv[i];
    const auto& q = uv[i % 3 == 2 ? i - 2 : i + 1];
    // key: the ordered endpoints, so an interior edge appears twice
    std::array<double, 4> key = p < q ? std::array<double, 4>{p[0], p[1], q[0], q[1]}
                                      : std::array<double, 4>{q[0], q[1], p[0], p[1]};
    edges.push_back({key, 0});
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].first == edges[i].first)
      ++j;
    if (j - i == 1) {
      typedef CGAL::Epick::Point_2 P;
      const auto& e = edges[i].first;
      radius = (std::min)(radius,
                          std::sqrt(CGAL::squared_distance(
                              P(0.5, 0.5), CGAL::Epick::Segment_2(P(e[0], e[1]), P(e[2], e[3])))));
    }
    i = j;
  }
  return radius;
}

/// The planar remesh of `pattern` at `resolution` (over the uv domain `uv` for the inscribed
/// pattern); `invalid_resolution`, with the detail of the message, when out of range.
inline Remesh_status planar_remesh(Remesh_pattern pattern, std::size_t resolution,
                                   bool triangles_out, const std::vector<std::array<double, 2>>& uv,
                                   Planar_remesh& planar, std::string& detail) {
  if (pattern == Remesh_pattern::quad_grid) {
    if (resolution < 2 || resolution > 32768) {
      detail = ": quad grid of " + std::to_string(resolution) + " x " + std::to_string(resolution);
      return Remesh_status::invalid_resolution;
    }
    planar = square_grid(resolution, !triangles_out);
    return Remesh_status::success;
  }
  if (resolution > 15) {
    detail = ": " + std::to_string(resolution) + " subdivision levels";
    return Remesh_status::invalid_resolution;
  }
  const std::size_t m = std::size_t(1) << resolution;
  if (pattern == Remesh_pattern::triangle_subdivision) {
    planar = square_grid(m + 1, false);
    return Remesh_status::success;
  }
  const double radius = inscribed_radius_at_centre(uv);
  const double s = radius * std::sqrt(3.0) / 2;
  planar = triangle_lattice({0.5, 0.5 - radius}, {0.5 + s, 0.5 + radius / 2},
                            {0.5 - s, 0.5 + radius / 2}, m);
  return Remesh_status::success;
}

/// The planar vertices lifted by `locator`: vertices within `tolerance` of the domain are
/// snapped (counted in `result`), the others counted in `outside` (farthest: `max_outside`).
template <class Result>
std::vector<Point3d> lift_planar_remesh(const Parameter_domain_locator& locator,
                                        const Planar_remesh& planar, double tolerance,
                                        Result& result, std::size_t& outside, double& max_outside) {
  std::vector<Point3d> lifted(planar.points.size());
  outside = 0;
  max_outside = 0;
  for (std::size_t i = 0; i < planar.points.size(); ++i) {
    double distance = 0;
    lifted[i] = locator.lift(planar.points[i][0], planar.points[i][1], distance);
    if (distance > tolerance) {
      ++outside;
      max_outside = (std::max)(max_outside, distance);
    } else if (distance > 0) {
      ++result.snapped_points;
      result.max_snap_distance = (std::max)(result.max_snap_distance, distance);
    }
  }
  return lifted;
}

/// Adds the lifted remesh to `out`, its faces reversed for a clockwise uv domain.
template <class OutputMesh>
void add_lifted_remesh(const Planar_remesh& planar, const std::vector<Point3d>& lifted,
                       bool clockwise, OutputMesh& out) {
  typedef typename boost::graph_traits<OutputMesh>::vertex_descriptor out_vertex;
  typedef typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type Out_point_map;
  typedef typename boost::property_traits<Out_point_map>::value_type Out_point;
  Out_point_map out_points = get(CGAL::vertex_point, out);
  std::vector<out_vertex> vertex_of(lifted.size());
  for (std::size_t i = 0; i < lifted.size(); ++i) {
    vertex_of[i] = add_vertex(out);
    put(out_points, vertex_of[i], Out_point(lifted[i][0], lifted[i][1], lifted[i][2]));
  }
  std::vector<out_vertex> face;
  for (const auto& f : planar.faces) {
    face.clear();
    for (std::size_t i : f)
      face.push_back(vertex_of[i]);
    if (clockwise)
      std::reverse(face.begin(), face.end());
    CGAL::Euler::add_face(face, out);
  }
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

Remeshes a parameterized triangle mesh (Hormann's section 4): builds a regular planar mesh in the
uv domain (`Remesh_pattern`), lifts every planar vertex to 3D by its barycentric coordinates in the
uv triangle that contains it applied to the corresponding 3D triangle, and writes the lifted mesh
to `out` (cleared first). Point location is a closest-point query in a `CGAL::AABB_tree` of the uv
triangles placed in the plane z = 0 (logarithmic in the number of faces for well-shaped input). A
planar vertex outside the domain by at most `domain_tolerance` (round-off on the border) is
replaced by the closest point of the domain and counted in `snapped_points`; farther ones make
the status `point_outside_domain` and nothing is written.

Optional area-equalizing smoothing (`area_equalizing_iterations`): Gauss-Seidel sweeps over the
planar vertices in index order except the corners of the pattern, each moved to the average of
its planar neighbours weighted by the area scale (spatial area / planar area) of the triangles it
shares with them (a border vertex averages its two border neighbours only, so it slides along its
straight side): Hormann's (section 4) "weighted Laplacian" applied to the vertices of the planar
remesh, "where the weights depended on the areas of the triangles in the spatial remesh", in the
equidistribution form (in 1D its fixed point has equal spatial lengths). A
move that would make an incident planar triangle not strictly counterclockwise (exact
orientation on the doubles), or leave the domain, is halved up to four times, then refused, so
the planar remesh stays a valid triangulation. The spatial area ratio max/min and the coefficient
of variation are reported before and after.

Output faces follow the input mesh's orientation (reversed when the uv triangles are clockwise).

\tparam TriangleMesh a model of `FaceListGraph` with triangle faces
\tparam UVMap a `ReadablePropertyMap` from vertex descriptors to a `Point_2`
\tparam OutputMesh a model of `MutableFaceGraph` whose internal points are constructible from
        three doubles
\param mesh the parameterized mesh
\param uv_map its parameterization: all uv triangles of one orientation (one-to-one)
\param out receives the lifted remesh
\param pattern the planar remesh
\param resolution n (n x n vertices) for `quad_grid`; the number of 1-to-4 splits otherwise
\param np optional: `parameters::area_equalizing_iterations(k)` (default 0),
       `parameters::output_triangles(bool)` (default false), `parameters::domain_tolerance(d)`
       (default 1e-9), `CGAL::parameters::vertex_point_map(vpm)` of `mesh`.

Complexity: O(F log F) for the tree, one query per planar vertex and per smoothing move.
Terminates (a fixed number of sweeps).
*/
template <class TriangleMesh, class UVMap, class OutputMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Remesh_result<typename boost::property_traits<
    typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type>::value_type>
remesh_in_parameter_domain(const TriangleMesh& mesh, UVMap uv_map, OutputMesh& out,
                           Remesh_pattern pattern, std::size_t resolution,
                           const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  typedef internal::Point3d Point3d;
  const Vertex_point_map vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, mesh));
  const std::size_t sweeps = choose_parameter(
      get_parameter(np, internal_np::area_equalizing_iterations_t()), std::size_t(0));
  const bool triangles_out =
      choose_parameter(get_parameter(np, internal_np::output_triangles_t()), false);
  const double tolerance =
      choose_parameter(get_parameter(np, internal_np::domain_tolerance_t()), 1e-9);

  Remesh_result<Point_3> result;
  CGAL::clear(out);
  auto fail = [&](Remesh_status status, const std::string& detail) {
    result.status = status;
    result.message = std::string(status_message(status)) + detail;
    return result;
  };

  // The uv and 3D corners of every face, and the orientation of the uv triangles.
  std::vector<std::array<double, 2>> uv;
  std::vector<Point3d> xyz;
  std::vector<CGAL::Orientation> orientations;
  double signed_area = 0;
  if (!internal::parameter_domain_faces(mesh, uv_map, vpm, uv, xyz, orientations, signed_area))
    return fail(Remesh_status::not_a_triangle_mesh, "");
  if (orientations.empty())
    return fail(Remesh_status::empty_mesh, "");
  const bool clockwise = signed_area < 0;
  const std::size_t flipped = std::size_t(std::count(orientations.begin(), orientations.end(),
                                                     clockwise ? CGAL::POSITIVE : CGAL::NEGATIVE));
  if (flipped != 0)
    return fail(Remesh_status::flipped_parameterization,
                ": " + std::to_string(flipped) + " of " + std::to_string(orientations.size()));
  result.degenerate_triangles = internal::drop_degenerate_uv_triangles(orientations, uv, xyz);

  internal::Planar_remesh planar;
  std::string detail;
  const Remesh_status planar_status =
      internal::planar_remesh(pattern, resolution, triangles_out, uv, planar, detail);
  if (planar_status != Remesh_status::success)
    return fail(planar_status, detail);

  // Lifting.
  const internal::Parameter_domain_locator locator(std::move(uv), std::move(xyz));
  std::size_t outside = 0;
  double max_outside = 0;
  std::vector<Point3d> lifted =
      internal::lift_planar_remesh(locator, planar, tolerance, result, outside, max_outside);
  if (outside != 0)
    return fail(Remesh_status::point_outside_domain,
                ": " + std::to_string(outside) + " of " + std::to_string(planar.points.size()) +
                    " vertices, up to " + std::to_string(max_outside) + " from the uv domain");

  internal::area_statistics(planar, lifted, result.area_ratio_before, result.area_variation_before);
  if (sweeps != 0)
    internal::equalize_areas(planar, lifted, locator, sweeps, tolerance, result.accepted_moves,
                             result.rejected_moves);
  internal::area_statistics(planar, lifted, result.area_ratio_after, result.area_variation_after);

  internal::add_lifted_remesh(planar, lifted, clockwise, out);
  if (pattern != Remesh_pattern::inscribed_triangle_subdivision) {
    result.cols = result.rows =
        pattern == Remesh_pattern::quad_grid ? resolution : (std::size_t(1) << resolution) + 1;
    for (const Point3d& p : lifted)
      result.grid.push_back(Point_3(p[0], p[1], p[2]));
  }
  return result;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_REMESH_IN_PARAMETER_DOMAIN_H
