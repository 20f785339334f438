// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Building blocks of `meshless_parameterize()`: the local rings (least-squares plane + local
// Delaunay triangulation), the convex-combination weights on a ring, the automatic boundary loop
// (the border of CGAL's advancing-front reconstruction) and the placement of the loop on the
// parameter domain boundary.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_PARAMETERIZATION_IMPL_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_PARAMETERIZATION_IMPL_H

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Eigen_diagonalize_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/linear_least_squares_fitting_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Meshless_kernel;

constexpr std::size_t meshless_no_index = std::numeric_limits<std::size_t>::max();

/// What the local analysis of one point yields.
struct Meshless_local_ring {
  /// DT neighbours of the point in counterclockwise order in its local frame (e1, e2), with
  /// e1 x e2 = `normal`. Open rings (point on the local hull) run from one hull neighbour to the
  /// other.
  std::vector<std::size_t> ring;
  /// Local coordinates of the ring points (the point itself is the origin).
  std::vector<std::array<double, 2>> ring_coordinates;
  /// True when the point is strictly inside the convex hull of its projected neighbours.
  bool closed = false;
  /// Unit normal of the least-squares plane (arbitrary sign).
  Meshless_kernel::Vector_3 normal{0., 0., 1.};
};

inline Meshless_kernel::Vector_3 normalized(const Meshless_kernel::Vector_3& a) {
  return a / std::sqrt(a.squared_length());
}

/// Fits the least-squares plane of `center` and its `neighbors`, projects them into it and
/// returns the DT neighbours of `center` in counterclockwise order. Returns false when the
/// projected points are collinear (no 2D triangulation).
inline bool compute_local_ring(const std::vector<Meshless_kernel::Point_3>& points,
                               std::size_t center, const std::size_t* neighbors_begin,
                               const std::size_t* neighbors_end, Meshless_local_ring& out) {
  typedef Meshless_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> Dt;

  const std::size_t* const neighbors = neighbors_begin;
  const std::size_t count = std::size_t(neighbors_end - neighbors_begin);
  std::vector<K::Point_3> local;
  local.reserve(count + 1);
  local.push_back(points[center]);
  for (std::size_t a = 0; a < count; ++a)
    local.push_back(points[neighbors[a]]);
  K::Plane_3 plane;
  K::Point_3 centroid;
  CGAL::linear_least_squares_fitting_3(local.begin(), local.end(), plane, centroid,
                                       CGAL::Dimension_tag<0>(), K(),
                                       CGAL::Eigen_diagonalize_traits<double, 3>());
  const K::Vector_3 n = normalized(plane.orthogonal_vector());
  const K::Vector_3 e1 = normalized(plane.base1());
  const K::Vector_3 e2 = CGAL::cross_product(n, e1);
  out.normal = n;

  Dt dt;
  const K::Point_3& p = points[center];
  const auto center_vertex = dt.insert(K::Point_2(0., 0.));
  center_vertex->info() = center;
  auto hint = center_vertex->face();
  for (std::size_t a = 0; a < count; ++a) {
    const std::size_t j = neighbors[a];
    const K::Vector_3 d = points[j] - p;
    const std::size_t before = dt.number_of_vertices();
    const auto v = dt.insert(K::Point_2(d * e1, d * e2), hint);
    // A neighbour projected onto an already inserted point is dropped (it cannot be in a ring).
    if (dt.number_of_vertices() != before)
      v->info() = j;
    hint = v->face();
  }
  out.ring.clear();
  out.ring_coordinates.clear();
  out.closed = true;
  if (dt.dimension() < 2)
    return false;

  std::vector<typename Dt::Vertex_handle> around;
  auto circulator = dt.incident_vertices(center_vertex), done = circulator;
  do {
    around.push_back(circulator);
  } while (++circulator != done);
  std::size_t start = 0;
  for (std::size_t k = 0; k < around.size(); ++k)
    if (dt.is_infinite(around[k])) {
      out.closed = false;
      start = k + 1;
    }
  if (out.closed) // deterministic start: the smallest point index
    for (std::size_t k = 0; k < around.size(); ++k)
      if (around[k]->info() < around[start]->info())
        start = k;
  for (std::size_t k = 0; k < around.size(); ++k) {
    const auto v = around[(start + k) % around.size()];
    if (dt.is_infinite(v))
      continue;
    out.ring.push_back(v->info());
    out.ring_coordinates.push_back({{v->point().x(), v->point().y()}});
  }
  return true;
}

inline bool compute_local_ring(const std::vector<Meshless_kernel::Point_3>& points,
                               std::size_t center, const std::vector<std::size_t>& neighbors,
                               Meshless_local_ring& out) {
  return compute_local_ring(points, center, neighbors.data(), neighbors.data() + neighbors.size(),
                            out);
}

/// Barycentric coordinates of the origin with respect to the triangle (a, b, c).
inline std::array<double, 3> barycentric_of_origin(const std::array<double, 2>& a,
                                                   const std::array<double, 2>& b,
                                                   const std::array<double, 2>& c) {
  const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double ta = b[0] * c[1] - b[1] * c[0]; // area of (origin, b, c)
  const double tb = c[0] * a[1] - c[1] * a[0]; // area of (origin, c, a)
  const double tc = a[0] * b[1] - a[1] * b[0]; // area of (origin, a, b)
  return {{ta / area, tb / area, tc / area}};
}

/// Floater's (1997) shape-preserving weights of the origin on a closed ring given in
/// counterclockwise order around it: for each ring point q_l, the triangle (q_l, q_r, q_r+1) that
/// contains the origin (the ray from q_l through the origin leaves the star-shaped ring through
/// edge (q_r, q_r+1)) contributes its barycentric coordinates; the weights are their average.
/// Returns false if no such triangle is found (not a valid ring).
inline bool shape_preserving_weights(const std::vector<std::array<double, 2>>& q,
                                     std::vector<double>& weights) {
  typedef Meshless_kernel::Point_2 P;
  const std::size_t d = q.size();
  weights.assign(d, 0.);
  if (d < 3)
    return false;
  const P origin(0., 0.);
  for (std::size_t l = 0; l < d; ++l) {
    const P ql(q[l][0], q[l][1]);
    bool found = false;
    for (std::size_t r = 0; r < d && !found; ++r) {
      const std::size_t s = (r + 1) % d;
      if (r == l || s == l)
        continue;
      const P qr(q[r][0], q[r][1]), qs(q[s][0], q[s][1]);
      // Exact tests on the local coordinates: the triangle is counterclockwise (the ring is) and
      // contains the origin in its closure.
      if (CGAL::orientation(ql, qr, qs) != CGAL::LEFT_TURN)
        continue;
      if (CGAL::orientation(ql, qr, origin) == CGAL::RIGHT_TURN ||
          CGAL::orientation(qr, qs, origin) == CGAL::RIGHT_TURN ||
          CGAL::orientation(qs, ql, origin) == CGAL::RIGHT_TURN)
        continue;
      const std::array<double, 3> t = barycentric_of_origin(q[l], q[r], q[s]);
      weights[l] += t[0];
      weights[r] += t[1];
      weights[s] += t[2];
      found = true;
    }
    if (!found)
      return false;
  }
  for (double& w : weights)
    w /= double(d);
  return true;
}

/// tan(alpha / 2) for the angle alpha in (0, pi) at the origin between a and b (a x b > 0),
/// with the formula that does not cancel for the given sign of a . b.
inline double tangent_of_half_angle(const std::array<double, 2>& a,
                                    const std::array<double, 2>& b) {
  const double cross_ab = a[0] * b[1] - a[1] * b[0];
  const double dot_ab = a[0] * b[0] + a[1] * b[1];
  const double lengths =
      std::sqrt(a[0] * a[0] + a[1] * a[1]) * std::sqrt(b[0] * b[0] + b[1] * b[1]);
  return dot_ab >= 0 ? cross_ab / (lengths + dot_ab) : (lengths - dot_ab) / cross_ab;
}

/// Floater's (2003) mean value weights of the origin on a closed counterclockwise ring:
/// w_j = (tan(alpha_{j-1}/2) + tan(alpha_j/2)) / |q_j|, normalised to sum 1. Not
/// CGAL::Weights::mean_value_weights_2: its tan(alpha/2) = 2A / (r r' + D) cancels as the angle
/// approaches pi (D -> -r r'), which rings of points near the local hull reach.
inline bool mean_value_weights(const std::vector<std::array<double, 2>>& q,
                               std::vector<double>& weights) {
  const std::size_t d = q.size();
  weights.assign(d, 0.);
  if (d < 3)
    return false;
  std::vector<double> half(d);
  for (std::size_t j = 0; j < d; ++j) {
    const std::array<double, 2>& a = q[j];
    const std::array<double, 2>& b = q[(j + 1) % d];
    if (a[0] * b[1] - a[1] * b[0] <= 0)
      return false; // not a ring around the origin
    half[j] = tangent_of_half_angle(a, b);
  }
  double sum = 0;
  for (std::size_t j = 0; j < d; ++j) {
    weights[j] =
        (half[(j + d - 1) % d] + half[j]) / std::sqrt(q[j][0] * q[j][0] + q[j][1] * q[j][1]);
    sum += weights[j];
  }
  for (double& w : weights)
    w /= sum;
  return std::isfinite(sum) && sum > 0;
}

/// Twice the vector area of the closed polygon `loop` of `points`: sum of (p_k - p_0) x
/// (p_k+1 - p_0).
inline Meshless_kernel::Vector_3 vector_area(const std::vector<Meshless_kernel::Point_3>& points,
                                             const std::vector<std::size_t>& loop) {
  Meshless_kernel::Vector_3 area = CGAL::NULL_VECTOR;
  const Meshless_kernel::Point_3& o = points[loop.front()];
  for (std::size_t a = 1; a + 1 < loop.size(); ++a)
    area = area + CGAL::cross_product(points[loop[a]] - o, points[loop[a + 1]] - o);
  return area;
}

// Facets whose perimeter exceeds this many average spacings (mean distance to the 6 nearest
// neighbours) are refused by the advancing front: they would bridge the boundary of the sampled
// surface (CGAL's defaults close open surfaces). Chosen on irregular samples of a saddle, a hull
// and three scans; 4 to 6 leave holes in uniform random samples, 10 leaves none.
constexpr double meshless_boundary_perimeter_factor = 10;

/// The priority of CGAL's advancing front, refusing facets longer than `bound`.
///
/// Ties: CGAL 5.5 keeps the candidate edges of the front in a `std::set` of (priority, pointer to
/// the edge's record), so equal priorities are taken in the order of heap addresses, which change
/// with anything the process allocated before; and equal priorities are common (the facets of a
/// cell whose smallest Delaunay sphere is the cell's circumsphere). On noisy clouds that order
/// decided the surface found: `ddt reconstruct` found other boundaries with and without an output
/// option. So each finite priority r becomes r (1 + k 2^-52), k < 2^20 (a relative 2.3e-10 at
/// most) taken from a hash of the facet's three points, the same from both of its cells: ties are
/// broken by the geometry, not by addresses.
struct Bounded_perimeter_priority {
  double bound;
  template <class Advancing_front, class Cell_handle>
  double operator()(const Advancing_front& front, Cell_handle& cell, const int& index) const {
    double perimeter = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (a != index && b != index)
          perimeter += std::sqrt(CGAL::to_double(
              CGAL::squared_distance(cell->vertex(a)->point(), cell->vertex(b)->point())));
    if (perimeter > bound)
      return front.infinity();
    const double radius = front.smallest_radius_delaunay_sphere(cell, index);
    if (!(radius < front.infinity()) || !(radius > 0))
      return radius;
    return radius + radius * (double(facet_hash(cell, index) & 0xFFFFF) * 0x1p-52);
  }

  // A hash of the facet's points, independent of their order: FNV-1a steps on each point's three
  // coordinate bit patterns, summed over the points, then mixed by splitmix64's finalizer so that
  // the low bits used above depend on every bit (round coordinates have all-zero low mantissa
  // bits).
  template <class Cell_handle> static std::uint64_t facet_hash(Cell_handle& cell, int index) {
    std::uint64_t sum = 0;
    for (int a = 0; a < 4; ++a) {
      if (a == index)
        continue;
      const auto& p = cell->vertex(a)->point();
      std::uint64_t h = 1469598103934665603ull;
      for (double c : {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}) {
        std::uint64_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
      }
      sum += h;
    }
    sum = (sum ^ (sum >> 30)) * 0xbf58476d1ce4e5b9ull;
    sum = (sum ^ (sum >> 27)) * 0x94d049bb133111ebull;
    return sum ^ (sum >> 31);
  }
};

/// The binary exponent e of the bounding-box diagonal of `points` (diagonal in [2^e, 2^(e+1))),
/// or 0 if scaling the points by 2^-e would not be exact (an underflow or overflow) or the
/// diagonal is not a positive finite number.
inline int bounding_box_exponent(const std::vector<Meshless_kernel::Point_3>& points) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double diagonal =
      std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                CGAL::square(box.zmax() - box.zmin()));
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    return 0;
  const int e = std::ilogb(diagonal);
  for (const Meshless_kernel::Point_3& p : points)
    for (int c = 0; c < 3; ++c)
      if (std::ldexp(std::ldexp(p[c], -e), e) != p[c])
        return 0;
  return e;
}

/// `points` scaled by 2^-e (exact: checked by `bounding_box_exponent()`).
inline std::vector<Meshless_kernel::Point_3>
scaled_by_power_of_two(const std::vector<Meshless_kernel::Point_3>& points, int e) {
  std::vector<Meshless_kernel::Point_3> scaled;
  scaled.reserve(points.size());
  for (const Meshless_kernel::Point_3& p : points)
    scaled.emplace_back(std::ldexp(p.x(), -e), std::ldexp(p.y(), -e), std::ldexp(p.z(), -e));
  return scaled;
}

/// The border loops of a surface reconstructed from the points by CGAL's advancing-front method
/// (`advancing_front_surface_reconstruction()`, with `Bounded_perimeter_priority`), longest first,
/// each as point indices starting at its smallest index. A closed surface has none; several
/// components or holes give several. `area` receives the area of the reconstructed surface.
///
/// CGAL 5.5's advancing front has absolute tolerances: facets whose vertices give a determinant
/// below 1e-21 are "collinear" and cells below it "coplanar" (`my_collinear()`, `my_coplanar()`,
/// of degree 4 and 3 in the coordinates), a dual segment longer than 1e7 is "infinite"
/// (`inv_eps_2`), and a plane cloud gets an extra point at a distance of about 10. A 20 x 20 grid
/// of extent 1e-4 has only "collinear" facets and gives no surface at all. So the front runs on
/// the points scaled by a power of two that brings the bounding-box diagonal into [1, 2): the
/// scaling is exact (the same points up to their exponent, so every decision is the one of that
/// unit-size cloud, bit for bit), and a cloud whose diagonal is already in [1, 2) is untouched.
/// No translation: it would round the coordinates, and the tolerances are on differences.
inline std::vector<std::vector<std::size_t>>
advancing_front_border_loops(const std::vector<Meshless_kernel::Point_3>& input_points,
                             double& area) {
  typedef Meshless_kernel::Point_3 Point_3;
  const int exponent = bounding_box_exponent(input_points);
  const std::vector<Point_3> scaled =
      exponent == 0 ? std::vector<Point_3>() : scaled_by_power_of_two(input_points, exponent);
  const std::vector<Point_3>& points = exponent == 0 ? input_points : scaled;
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
      points, (std::min)(points.size() - 1, std::size_t(6)));
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(
      points.begin(), points.end(), std::back_inserter(facets),
      Bounded_perimeter_priority{meshless_boundary_perimeter_factor * spacing});
  // Orienting the soup may duplicate points at non-manifold vertices: map copies back by value
  // (the input has no duplicate points, nor has its exact scaling).
  std::vector<Point_3> soup_points = points;
  std::vector<std::vector<std::size_t>> soup;
  for (const auto& f : facets)
    soup.push_back({f[0], f[1], f[2]});
  CGAL::Polygon_mesh_processing::orient_polygon_soup(soup_points, soup);
  std::map<Point_3, std::size_t> index;
  for (std::size_t i = 0; i < points.size(); ++i)
    index.emplace(points[i], i);
  CGAL::Surface_mesh<Point_3> mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup_points, soup, mesh);
  area = 0; // in the units of the input
  for (const auto& f : facets)
    area += std::sqrt(CGAL::to_double(
        CGAL::squared_area(input_points[f[0]], input_points[f[1]], input_points[f[2]])));
  std::vector<std::vector<std::size_t>> loops;
  std::set<typename CGAL::Surface_mesh<Point_3>::Halfedge_index> seen;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen.count(h))
      continue;
    std::vector<std::size_t> loop;
    auto g = h;
    do {
      seen.insert(g);
      loop.push_back(index.at(mesh.point(mesh.target(g))));
      g = mesh.next(g);
    } while (g != h);
    // A loop through a pinch vertex twice is not a simple polygon: keep it out.
    std::vector<std::size_t> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    if (loop.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) {
      std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
      loops.push_back(loop);
    }
  }
  std::stable_sort(loops.begin(), loops.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

/// Positions of a closed polygon's vertices on the circle of centre (1/2, 1/2) and radius 1/2
/// (counterclockwise from (1, 1/2)) or on the unit square [0, 1]^2 (counterclockwise from the
/// corner (0, 0)), spaced by chord length.
inline std::vector<std::array<double, 2>>
place_boundary(const std::vector<Meshless_kernel::Point_3>& points,
               const std::vector<std::size_t>& loop, bool square) {
  const std::size_t m = loop.size();
  std::vector<double> arc(m + 1, 0.);
  for (std::size_t k = 0; k < m; ++k)
    arc[k + 1] = arc[k] + std::sqrt(CGAL::to_double(
                              CGAL::squared_distance(points[loop[k]], points[loop[(k + 1) % m]])));
  const double total = arc[m];
  std::vector<std::array<double, 2>> uv(m);
  if (!square) {
    const double two_pi = 2 * CGAL_PI;
    for (std::size_t k = 0; k < m; ++k) {
      const double angle = two_pi * arc[k] / total;
      uv[k] = {{0.5 + 0.5 * std::cos(angle), 0.5 + 0.5 * std::sin(angle)}};
    }
    return uv;
  }
  // Corners: the loop points whose arc length is closest to 0, 1/4, 1/2, 3/4 of the total, kept
  // distinct and in order.
  std::array<std::size_t, 5> corner{{0, 0, 0, 0, m}};
  for (std::size_t c = 1; c < 4; ++c) {
    std::size_t best = corner[c - 1] + 1;
    for (std::size_t k = best; k + (4 - c) <= m; ++k)
      if (std::abs(arc[k] - total * double(c) / 4) < std::abs(arc[best] - total * double(c) / 4))
        best = k;
    corner[c] = best;
  }
  const std::array<std::array<double, 2>, 5> corner_uv{
      {{{0., 0.}}, {{1., 0.}}, {{1., 1.}}, {{0., 1.}}, {{0., 0.}}}};
  for (std::size_t c = 0; c < 4; ++c) {
    const double a0 = arc[corner[c]], a1 = arc[corner[c + 1]];
    for (std::size_t k = corner[c]; k < corner[c + 1]; ++k) {
      const double t = (arc[k] - a0) / (a1 - a0);
      uv[k] = {{(1 - t) * corner_uv[c][0] + t * corner_uv[c + 1][0],
                (1 - t) * corner_uv[c][1] + t * corner_uv[c + 1][1]}};
    }
  }
  return uv;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_PARAMETERIZATION_IMPL_H
