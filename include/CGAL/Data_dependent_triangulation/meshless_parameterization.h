// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_MESHLESS_PARAMETERIZATION_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_MESHLESS_PARAMETERIZATION_H

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/internal/Duplicate_points.h>
#include <CGAL/Data_dependent_triangulation/internal/Meshless_linear_solve.h>
#include <CGAL/Data_dependent_triangulation/internal/Meshless_neighbourhoods.h>
#include <CGAL/Data_dependent_triangulation/internal/Meshless_parameterization_impl.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The convex-combination weights lambda_ij of `meshless_parameterize()`.
enum class Meshless_weights {
  /// lambda_ij = 1 / |N_i| on all neighbours N_i (Tutte's barycentric map of the neighbourhood
  /// graph). No linear precision.
  uniform,
  /// lambda_ij proportional to 1 / |p_i - p_j|^p (3D distances) on all neighbours N_i, p the
  /// `inverse_distance_power` (0 uniform, 1/2 centripetal, 1 chord length). No linear precision.
  inverse_distance,
  /// Floater's shape-preserving weights (CAGD 14, 1997) on the local ring in the local
  /// least-squares plane: the average, over the ring points q_l, of the barycentric coordinates of
  /// p_i in the ring triangle (q_l, q_r, q_r+1) that contains it. Positive; reproduce linear
  /// functions of the local plane.
  shape_preserving,
  /// Floater's mean value weights (CAGD 20, 2003) on the local ring in the local least-squares
  /// plane: (tan(alpha_{j-1}/2) + tan(alpha_j/2)) / |q_j - p_i|, normalised. Positive; reproduce
  /// linear functions of the local plane.
  mean_value
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The names of the `Meshless_weights` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Meshless_weights>, 4>& choice_names(Meshless_weights) {
  static const std::array<Choice_name<Meshless_weights>, 4> names{
      {{"shape-preserving", Meshless_weights::shape_preserving},
       {"mean-value", Meshless_weights::mean_value},
       {"uniform", Meshless_weights::uniform},
       {"inverse-distance", Meshless_weights::inverse_distance}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// Outcome of `meshless_parameterize()`. On any status but `success`, the output `uv` is empty.
enum class Meshless_parameterization_status {
  /// The parameter points were computed.
  success,
  /// Fewer than 4 input points.
  too_few_points,
  /// A point has a NaN or infinite coordinate (the message names it).
  invalid_point,
  /// Two input points are equal (the message names both).
  duplicate_points,
  /// All input points lie on one line: there is no surface to parameterize.
  collinear_points,
  /// `number_of_neighbours` is below 3, or some point has fewer than 3 neighbours within
  /// `neighbor_radius` (the message names it).
  too_few_neighbours,
  /// The neighbours of some point project onto one line of its least-squares plane, so there is no
  /// local triangulation (the message names the point).
  degenerate_neighbourhood,
  /// The neighbourhood graph is not connected, or some interior point has no chain of neighbours
  /// (through positive weights) to the boundary; the linear system would be singular.
  disconnected_neighbourhood_graph,
  /// The automatic rule found no closed boundary loop, another loop of at least 5 points (a hole
  /// or a second component), or a longest loop that holds fewer than half of the points lying on
  /// the hull of their projected neighbours; the message gives the counts.
  boundary_not_found,
  /// The user-given `boundary_points` / `boundary_parameters` are not usable (fewer than 3 points,
  /// an index out of range or repeated, sizes that differ, a non-finite parameter).
  invalid_boundary,
  /// The sparse LU factorisation failed or its solution is not finite or does not solve the
  /// system to a relative residual of 1e-8.
  singular_system
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// A short human-readable description of `status` (details are in the result's `message`).
inline const char* status_message(Meshless_parameterization_status status) {
  switch (status) {
  case Meshless_parameterization_status::success:
    return "success";
  case Meshless_parameterization_status::too_few_points:
    return "too few points (at least 4 are needed)";
  case Meshless_parameterization_status::invalid_point:
    return "a point has a NaN or infinite coordinate";
  case Meshless_parameterization_status::duplicate_points:
    return "two points are equal";
  case Meshless_parameterization_status::collinear_points:
    return "all points are collinear";
  case Meshless_parameterization_status::too_few_neighbours:
    return "too few neighbours (at least 3 per point are needed)";
  case Meshless_parameterization_status::degenerate_neighbourhood:
    return "the neighbours of a point are collinear in its least-squares plane";
  case Meshless_parameterization_status::disconnected_neighbourhood_graph:
    return "the neighbourhood graph does not connect every point to the boundary";
  case Meshless_parameterization_status::boundary_not_found:
    return "no single closed boundary loop was found";
  case Meshless_parameterization_status::invalid_boundary:
    return "the given boundary points or parameters are invalid";
  case Meshless_parameterization_status::singular_system:
    return "the linear system is singular or was not solved accurately";
  }
  return "unknown meshless parameterization status"; // not reached: every enumerator is handled
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `meshless_parameterize()` reports besides the parameter points.
struct Meshless_parameterization_result {
  /// `success` or the reason of the failure.
  Meshless_parameterization_status status = Meshless_parameterization_status::success;
  /// Details, naming the offending point index or indices; empty on success.
  std::string message;
  /// Indices of the boundary points in loop order (counterclockwise in uv for the automatic and the
  /// circle/square placements). Filled as soon as the loop is known, also if a later step fails.
  std::vector<std::size_t> boundary;
  /// Automatic boundary only: the points on the other (small) border loops of the reconstruction,
  /// gaps that are not the boundary (treated as interior points).
  std::size_t number_of_other_boundary_candidates = 0;
  /// Non-boundary points that got inverse-distance (p = 1) weights on N_i instead of the requested
  /// ring weights: their local ring is still open with 8k neighbours (an open ring has no
  /// shape-preserving or mean value weights), or the ring weights were not all finite and positive
  /// in floating point (a nearly flat ring triangle).
  std::size_t number_of_fallback_points = 0;
  /// Over all non-boundary points i, the local triangles (p_i, r_j, r_j+1) of consecutive ring
  /// points that have a different orientation in uv than in the consistently oriented local plane
  /// (degenerate uv triangles count as flipped). 0 is necessary (not sufficient) for the uv
  /// Delaunay triangulation to match the local triangulations.
  std::size_t number_of_flipped_local_triangles = 0;
  /// Total number of such local triangles.
  std::size_t number_of_local_triangles = 0;
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The type of the named parameter `parameters::boundary_parameters()`: one (u, v) per boundary
/// point.
typedef std::vector<std::pair<double, double>> Meshless_boundary_parameters;

namespace internal_np {
struct meshless_weights_t {};
struct inverse_distance_power_t {};
struct boundary_points_t {};
struct boundary_parameters_t {};
struct meshless_linear_solver_t {};
// Internal: `internal::Meshless_index_lists*`, the k nearest neighbours of every point as
// `point_cloud_components()` found them, moved in instead of queried again (not documented).
struct meshless_neighbour_lists_t {};
} // namespace internal_np

namespace parameters {
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `meshless_parameterize()`: the `Meshless_weights` (default
/// `shape_preserving`).
CGAL_DDT_PACKAGE_PARAMETER(meshless_weights, Meshless_weights)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `meshless_parameterize()`: the power p of
/// `Meshless_weights::inverse_distance` (default 1, chord length).
CGAL_DDT_PACKAGE_PARAMETER(inverse_distance_power, double)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `meshless_parameterize()`: the boundary loop, as point indices in loop
/// order (default: found automatically).
CGAL_DDT_PACKAGE_PARAMETER(boundary_points, std::vector<std::size_t>)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `meshless_parameterize()`: the (u, v) of each of the `boundary_points`, in
/// the same order (default: placed on the `parameter_domain_border` by chord length). Should
/// form a convex polygon for the map to be one-to-one.
CGAL_DDT_PACKAGE_PARAMETER(boundary_parameters, Meshless_boundary_parameters)
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `meshless_parameterize()`: the `Meshless_linear_solver` of the sparse
/// system (default `Meshless_linear_solver::automatic`).
CGAL_DDT_PACKAGE_PARAMETER(meshless_linear_solver, Meshless_linear_solver)
} // namespace parameters

namespace internal {

typedef Meshless_parameterization_status Meshless_status;

inline std::string meshless_point_name(std::size_t i) { return "point " + std::to_string(i); }

/// The input points in double, through the named parameters' point map and the coordinate
/// functors of their geometric traits.
template <class PointRange, class NamedParameters>
std::vector<Meshless_kernel::Point_3> meshless_input_points(const PointRange& points,
                                                            const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename std::iterator_traits<typename PointRange::const_iterator>::value_type Item;
  typedef CGAL::Identity_property_map<Item> Default_point_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      CGAL::internal_np::point_t, NamedParameters, Default_point_map>::type Point_map;
  typedef typename boost::property_traits<Point_map>::value_type Input_point;
  typedef typename CGAL::Kernel_traits<Input_point>::Kernel Default_traits;
  typedef
      typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t,
                                                         NamedParameters, Default_traits>::type Gt;
  const Point_map point_map =
      choose_parameter<Default_point_map>(get_parameter(np, CGAL::internal_np::point_map));
  const Gt gt = choose_parameter<Gt>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  std::vector<Meshless_kernel::Point_3> p;
  for (const auto& item : points) {
    const Input_point& q = get(point_map, item);
    p.emplace_back(CGAL::to_double(x(q)), CGAL::to_double(y(q)), CGAL::to_double(z(q)));
  }
  return p;
}

/// The ring weights a weight kind uses (none for the distance weights).
inline Meshless_ring_weights ring_weights_of(Meshless_weights kind) {
  return kind == Meshless_weights::shape_preserving ? Meshless_ring_weights::shape_preserving
         : kind == Meshless_weights::mean_value     ? Meshless_ring_weights::mean_value
                                                    : Meshless_ring_weights::none;
}

/// The parameters of the boundary loop: the given ones (false if one is not finite), or the loop
/// placed on the circle or the square by chord length.
inline bool boundary_parameters(const std::vector<std::pair<double, double>>& given_uv,
                                const std::vector<Meshless_kernel::Point_3>& p,
                                const std::vector<std::size_t>& loop, bool square,
                                std::vector<std::array<double, 2>>& boundary_uv) {
  if (given_uv.empty()) {
    boundary_uv = place_boundary(p, loop, square);
    return true;
  }
  for (const auto& q : given_uv) {
    if (!std::isfinite(q.first) || !std::isfinite(q.second))
      return false;
    boundary_uv.push_back({{q.first, q.second}});
  }
  return true;
}

/// Refuses too few, non-finite, duplicate or collinear points.
inline Meshless_status validate_meshless_points(const std::vector<Meshless_kernel::Point_3>& p,
                                                std::string& message) {
  const std::size_t n = p.size();
  if (n < 4) {
    message = std::to_string(n) + " points given, at least 4 needed";
    return Meshless_status::too_few_points;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(p[i].x()) || !std::isfinite(p[i].y()) || !std::isfinite(p[i].z())) {
      message = meshless_point_name(i) + " has a NaN or infinite coordinate";
      return Meshless_status::invalid_point;
    }
  if (const std::optional<Duplicate_points> d = find_duplicate_points(p)) {
    message =
        meshless_point_name(d->first) + " and " + meshless_point_name(d->second) + " are equal";
    return Meshless_status::duplicate_points;
  }
  bool collinear = true;
  for (std::size_t i = 2; i < n && collinear; ++i)
    collinear = CGAL::collinear(p[0], p[1], p[i]);
  if (collinear) {
    message = "all points lie on one line";
    return Meshless_status::collinear_points;
  }
  return Meshless_status::success;
}

/// The k nearest neighbours (or those within `radius`) of every point, at least 3 each, and
/// their symmetrized graph, which must be connected. `known`, if not null, holds the same k
/// nearest neighbours (queried before on the same points): they are moved in, not queried again.
template <class ConcurrencyTag>
Meshless_status
meshless_neighbourhood_graph(const Meshless_point_search& search, std::size_t n, std::size_t k,
                             double radius, Meshless_index_lists* known,
                             Meshless_index_lists& neighbors, Meshless_index_lists& adjacency,
                             std::string& message) {
  if (known && radius <= 0 && known->size() == n && known->items.size() == n * k)
    neighbors = std::move(*known);
  else
    neighbors = meshless_neighbours<ConcurrencyTag>(search, n, k, radius);
  for (std::size_t i = 0; i < n; ++i)
    if (neighbors.size(i) < 3) {
      message = meshless_point_name(i) + " has " + std::to_string(neighbors.size(i)) +
                " neighbours within neighbor_radius, at least 3 needed";
      return Meshless_status::too_few_neighbours;
    }
  adjacency = symmetrized(neighbors);
  std::size_t first = 0;
  const std::size_t count = reached_from_first_point(adjacency, first);
  if (count < n) {
    message = "the neighbourhood graph is not connected: " + meshless_point_name(first) +
              " is not connected to point 0 (" + std::to_string(n - count) + " points unreached)";
    return Meshless_status::disconnected_neighbourhood_graph;
  }
  return Meshless_status::success;
}

/// Checks the user's boundary loop (and its parameters, if any) against the n points.
inline Meshless_status check_given_boundary(const std::vector<std::size_t>& given_loop,
                                            const std::vector<std::pair<double, double>>& given_uv,
                                            std::size_t n, std::string& message) {
  if (given_loop.size() < 3) {
    message =
        "boundary_points has " + std::to_string(given_loop.size()) + " points, at least 3 needed";
    return Meshless_status::invalid_boundary;
  }
  std::vector<char> seen(n, 0);
  for (std::size_t i : given_loop) {
    if (i >= n) {
      message = "boundary_points contains index " + std::to_string(i) + " >= " + std::to_string(n);
      return Meshless_status::invalid_boundary;
    }
    if (seen[i]) {
      message = "boundary_points repeats " + meshless_point_name(i);
      return Meshless_status::invalid_boundary;
    }
    seen[i] = 1;
  }
  if (!given_uv.empty() && given_uv.size() != given_loop.size()) {
    message = "boundary_parameters has " + std::to_string(given_uv.size()) +
              " entries, boundary_points " + std::to_string(given_loop.size());
    return Meshless_status::invalid_boundary;
  }
  return Meshless_status::success;
}

/// The boundary loop found by the advancing front: the longest border loop, refused if it is
/// short for the area (a closed surface with a gap) or if other large loops exist (holes,
/// several components); oriented so that the largest coordinate of its vector area is positive.
/// `other_candidates` receives the number of points on the other (small) loops.
inline Meshless_status automatic_boundary(const std::vector<Meshless_kernel::Point_3>& p,
                                          std::vector<std::size_t>& loop,
                                          std::size_t& other_candidates, std::string& message) {
  double surface_area = 0;
  const std::vector<std::vector<std::size_t>> loops = advancing_front_border_loops(p, surface_area);
  if (loops.empty()) {
    message = "the surface reconstructed from the points has no border (a closed surface?); "
              "pass boundary_points";
    return Meshless_status::boundary_not_found;
  }
  // A disk-like surface has a border of length L with L^2 comparable to its area A (4 pi for a
  // plane disk, 2 pi for a hemisphere); a closed surface with a gap in its sampling has a short
  // border loop for its area.
  double length = 0;
  for (std::size_t k = 0; k < loops[0].size(); ++k)
    length += std::sqrt(CGAL::to_double(
        CGAL::squared_distance(p[loops[0][k]], p[loops[0][(k + 1) % loops[0].size()]])));
  if (length * length < surface_area) {
    message = "the longest border loop (" + std::to_string(loops[0].size()) + " points, length " +
              std::to_string(length) + ") is short for the area of the surface (" +
              std::to_string(surface_area) +
              "): a closed surface with a gap in its sampling? pass boundary_points";
    return Meshless_status::boundary_not_found;
  }
  // The longest loop is the boundary. Another loop of at least 5 points and a quarter of the
  // boundary's is a hole or another component; smaller ones are gaps in the reconstruction
  // (their points are interior).
  const std::size_t longest = 0;
  std::string others;
  std::size_t candidates = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    candidates += loops[l].size();
    if (l != longest && loops[l].size() >= 5 && 4 * loops[l].size() >= loops[longest].size())
      others += (others.empty() ? "" : ", ") + std::to_string(loops[l].size()) + " (from " +
                meshless_point_name(loops[l].front()) + ")";
  }
  if (!others.empty()) {
    message = "besides the boundary loop of " + std::to_string(loops[longest].size()) +
              " points there are border loops of " + others +
              " points: holes or several components? pass boundary_points";
    return Meshless_status::boundary_not_found;
  }
  loop = loops[longest];
  other_candidates = candidates - loop.size();
  // Orientation rule: the largest coordinate of the vector area is positive.
  const Meshless_kernel::Vector_3 area = vector_area(p, loop);
  std::size_t largest = 0;
  for (std::size_t c = 1; c < 3; ++c)
    if (std::abs(area[c]) > std::abs(area[largest]))
      largest = c;
  if (area[largest] < 0)
    std::reverse(loop.begin() + 1, loop.end());
  return Meshless_status::success;
}

/// Rings from 2k, 4k, 8k nearest neighbours for the non-boundary points whose ring is open
/// (one-sided neighbourhoods, e.g. next to a sparser region), until the ring closes (few points:
/// sequential).
inline std::map<std::size_t, Meshless_local_ring>
enlarged_open_rings(const std::vector<Meshless_kernel::Point_3>& p,
                    const Meshless_point_search& search, const Meshless_index_lists& neighbors,
                    const Meshless_rings& rings, const std::vector<char>& on_boundary) {
  const std::size_t n = p.size();
  std::map<std::size_t, Meshless_local_ring> enlarged_rings;
  std::vector<std::size_t> more;
  Meshless_local_ring enlarged;
  for (std::size_t i = 0; i < n; ++i) {
    if (on_boundary[i] || rings.closed[i])
      continue;
    for (std::size_t count = 2 * neighbors.size(i);; count *= 2) {
      search.nearest(i, std::min(count, n - 1), more);
      if (compute_local_ring(p, i, more, enlarged) && enlarged.closed) {
        enlarged_rings[i] = enlarged;
        break;
      }
      if (count >= 8 * neighbors.size(i) || count >= n - 1)
        break;
    }
  }
  return enlarged_rings;
}

/// The weights of the non-boundary points in compressed rows: their (enlarged) rings' weights for
/// the ring weight kinds, else (or when those are not finite and positive) distance weights over
/// the neighbours. Returns the number of points that fell back to distance weights.
inline std::size_t
meshless_weight_rows(const std::vector<Meshless_kernel::Point_3>& p, Meshless_weights weights_kind,
                     double power, const Meshless_index_lists& neighbors,
                     const Meshless_rings& rings,
                     const std::map<std::size_t, Meshless_local_ring>& enlarged_rings,
                     const std::vector<char>& on_boundary, Meshless_index_lists& row_points,
                     std::vector<double>& row_weights) {
  const bool ring_weights = weights_kind == Meshless_weights::shape_preserving ||
                            weights_kind == Meshless_weights::mean_value;
  std::size_t fallback = 0;
  std::vector<double> w;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!on_boundary[i]) {
      const auto enlarged = enlarged_rings.find(i);
      bool ok = false;
      if (enlarged != enlarged_rings.end()) {
        const Meshless_local_ring& r = enlarged->second;
        ok = ring_weights &&
             finite_positive_ring_weights(weights_kind == Meshless_weights::shape_preserving
                                              ? Meshless_ring_weights::shape_preserving
                                              : Meshless_ring_weights::mean_value,
                                          r.ring_coordinates, w);
        if (ok) {
          row_points.items.insert(row_points.items.end(), r.ring.begin(), r.ring.end());
          row_weights.insert(row_weights.end(), w.begin(), w.end());
        }
      } else if (ring_weights && rings.has_weights[i]) {
        ok = true;
        const std::size_t first = rings.points.offsets[i], last = rings.points.offsets[i + 1];
        row_points.items.insert(row_points.items.end(), rings.points.items.begin() + first,
                                rings.points.items.begin() + last);
        row_weights.insert(row_weights.end(), rings.weights.begin() + first,
                           rings.weights.begin() + last);
      }
      if (ring_weights && !ok)
        ++fallback;
      if (!ok)
        append_distance_weights(p, i, neighbors.begin(i), neighbors.end(i),
                                weights_kind == Meshless_weights::uniform            ? 0.
                                : weights_kind == Meshless_weights::inverse_distance ? power
                                                                                     : 1.,
                                row_points.items, row_weights);
    }
    row_points.offsets.push_back(row_points.items.size());
  }
  return fallback;
}

/// Quality: the local planes oriented consistently (propagated along the neighbourhood graph,
/// then turned to the boundary's vector area), and every local triangle of a non-boundary point
/// checked against the orientation of the uv boundary: counted in `result`.
inline void count_flipped_local_triangles(
    const std::vector<Meshless_kernel::Point_3>& p, const Meshless_index_lists& adjacency,
    Meshless_rings& rings, const std::map<std::size_t, Meshless_local_ring>& enlarged_rings,
    const std::vector<std::size_t>& loop, const std::vector<std::array<double, 2>>& boundary_uv,
    const std::vector<char>& on_boundary, const std::vector<std::array<double, 2>>& solution,
    Meshless_parameterization_result& result) {
  typedef Meshless_kernel IK;
  const std::size_t n = p.size();
  std::vector<Meshless_kernel::Vector_3> normals = std::move(rings.normals);
  for (const auto& e : enlarged_rings)
    normals[e.first] = e.second.normal;
  std::vector<int> sign = propagated_normal_signs(adjacency, normals);
  const Meshless_kernel::Vector_3 area = vector_area(p, loop);
  double alignment = 0;
  for (std::size_t i = 0; i < n; ++i)
    alignment += sign[i] * (normals[i] * area);
  if (alignment < 0)
    for (int& s : sign)
      s = -s;
  double uv_area = 0;
  for (std::size_t a = 0; a < boundary_uv.size(); ++a) {
    const auto& b0 = boundary_uv[a];
    const auto& b1 = boundary_uv[(a + 1) % boundary_uv.size()];
    uv_area += b0[0] * b1[1] - b0[1] * b1[0];
  }
  const int uv_sign = uv_area >= 0 ? 1 : -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (on_boundary[i])
      continue;
    const auto enlarged = enlarged_rings.find(i);
    const bool found = enlarged != enlarged_rings.end();
    const std::size_t* ring = found ? enlarged->second.ring.data() : rings.points.begin(i);
    const std::size_t d = found ? enlarged->second.ring.size() : rings.points.size(i);
    const bool closed = found ? enlarged->second.closed : rings.closed[i] != 0;
    const std::size_t triangles = closed ? d : d - 1;
    const IK::Point_2 ui(solution[i][0], solution[i][1]);
    for (std::size_t a = 0; a < triangles; ++a) {
      const auto& s0 = solution[ring[a]];
      const auto& s1 = solution[ring[(a + 1) % d]];
      const CGAL::Orientation o2 =
          CGAL::orientation(ui, IK::Point_2(s0[0], s0[1]), IK::Point_2(s1[0], s1[1]));
      ++result.number_of_local_triangles;
      if (int(o2) != sign[i] * uv_sign)
        ++result.number_of_flipped_local_triangles;
    }
  }
}

} // namespace internal

namespace internal {

/// The named parameters of `meshless_parameterize()`, with their defaults.
struct Meshless_settings {
  std::size_t requested_k;
  double radius;
  Meshless_weights weights_kind;
  double power;
  Parameter_domain_border domain;
  std::vector<std::size_t> given_loop;
  std::vector<std::pair<double, double>> given_uv;
  Meshless_linear_solver linear_solver;
};

template <class NamedParameters> Meshless_settings meshless_settings(const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return {
      choose_parameter(get_parameter(np, internal_np::number_of_neighbours_t()), std::size_t(12)),
      choose_parameter(get_parameter(np, CGAL::internal_np::neighbor_radius), 0.),
      choose_parameter(get_parameter(np, internal_np::meshless_weights_t()),
                       Meshless_weights::shape_preserving),
      choose_parameter(get_parameter(np, internal_np::inverse_distance_power_t()), 1.),
      choose_parameter(get_parameter(np, internal_np::parameter_domain_border_t()),
                       Parameter_domain_border::circle),
      choose_parameter(get_parameter(np, internal_np::boundary_points_t()),
                       std::vector<std::size_t>()),
      choose_parameter(get_parameter(np, internal_np::boundary_parameters_t()),
                       std::vector<std::pair<double, double>>()),
      choose_parameter(get_parameter(np, internal_np::meshless_linear_solver_t()),
                       Meshless_linear_solver::automatic)};
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

Meshless parameterization of a point cloud sampled from a disk-like surface (M. S. Floater and
M. Reimers, *Meshless parameterization and surface reconstruction*, CAGD 18 (2001) 77-92): computes
one parameter point per input point. Boundary points are fixed on a convex curve; every other point
is the convex combination u_i = sum_j lambda_ij u_j of its neighbours, a sparse linear system.

Per point p_i:
1. Neighbours N_i: the k nearest other points (`CGAL::Orthogonal_k_neighbor_search`), or all other
   points within distance r (inclusive, `CGAL::Fuzzy_sphere`) if `neighbor_radius` r > 0. They are
   not symmetrized (j in N_i does not imply i in N_j), as in Floater-Reimers.
2. Local ring: the least-squares plane of {p_i} and N_i (`CGAL::linear_least_squares_fitting_3`);
   the 2D Delaunay triangulation of the projections; the DT neighbours of p_i in cyclic order.
   The ring is *closed* if p_i is strictly inside the convex hull of the projections, *open* else.
3. Weights: `uniform` and `inverse_distance` on all of N_i; `shape_preserving` and `mean_value` on
   the closed ring, in the local plane (then exact for every point cloud on a plane whose boundary
   parameters are an affine image of the points: linear precision).

Automatic boundary (when no `boundary_points` is given): the border of the surface that CGAL's
advancing-front method (`advancing_front_surface_reconstruction()`, Cohen-Steiner and Da) builds
on the points, with facets whose perimeter exceeds 10 average spacings (mean distance to the 6
nearest neighbours, `compute_average_spacing()`) refused, so that the front does not bridge the
boundary of the samples (CGAL's default priority closes open surfaces). The longest border loop
is the boundary; no loop or a longest loop of length L with L^2 smaller than the area of the
reconstructed surface (a closed surface, possibly with a gap in its sampling), or another loop of at
least 5 points and a quarter of the boundary's length in points (a hole or a second component) gives
`boundary_not_found`; smaller loops are gaps of the reconstruction and their points are interior
(counted in `number_of_other_boundary_candidates`). Boundary points that the reconstruction bridges
(a concave stretch of the boundary) are interior points of the parameterization. The front runs
on the points scaled by the power of two that brings their bounding-box diagonal into [1, 2)
(exact; CGAL's advancing front has absolute tolerances), so the result does not depend on the
extent of the cloud: every other step compares lengths with lengths. CGAL 5.5's front takes
candidates of equal priority (common: the facets of a cell whose smallest Delaunay sphere is its
circumsphere) in the order of heap addresses; each priority is therefore raised by less than a
relative 2.3e-10, by a hash of the facet's points, so that the boundary does not depend on what
the process allocated before (on a noisy cloud of 32000 samples it did: `ddt reconstruct` found
other boundaries with and without an output option, and the Python module a third). The loop starts
at its smallest index and is oriented so that the largest coordinate (in absolute value) of its
vector area 1/2 sum p_k x p_k+1 is positive: a cloud spread over the xy-plane keeps the orientation
of (x, y). A user-given loop keeps its order.

Interior points whose ring is open (e.g. next to a sparser region) get their ring from the 2k, 4k,
then 8k nearest neighbours (stopping at the first closed one); if it is still open they get
inverse-distance weights (p = 1) on N_i (counted in `number_of_fallback_points`, as are rings
whose weights are not all finite and positive in floating point).

Parameter points of the boundary: `boundary_parameters` if given, else the loop placed
counterclockwise on the `parameter_domain_border` by chord length. The system of the interior
points is solved by `Eigen::SparseLU` (the matrix is not symmetric), after a nested-dissection
ordering of its rows and columns where METIS is linked (`CGAL_METIS_ENABLED`, see
`Meshless_linear_solver`).

Orientation of the local planes (for `number_of_flipped_local_triangles` only): the normals are made
consistent by propagation along a maximum-|n_i . n_j| spanning tree of the symmetrized neighbourhood
graph, and globally so that their sum has a positive dot product with the loop's vector area
(Stokes: for a consistently oriented surface it is the integral of its normal).

Storage and concurrency: neighbourhoods, rings and weights are kept in compressed rows (no heap
block per point); the neighbourhoods are freed once the weights are known. With
`ConcurrencyTag` = `CGAL::Parallel_tag` (oneTBB, `CGAL_LINKED_WITH_TBB`) the k-nearest-neighbour
queries and the local rings and ring weights run on all cores; every point's result is computed
by the same code from the same data, so the output is that of `CGAL::Sequential_tag` bit for bit.

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`
\tparam PointRange a range of items from which `point_map` gives 3D points
\tparam Point_2 a 2D point type constructible from two `double`
\param points the point cloud, n points
\param uv receives n parameter points, `uv[i]` for `points[i]`; cleared on failure
\param np optional named parameters:
  - `CGAL::parameters::point_map`: item to `Point_3` (default `CGAL::Identity_property_map`)
  - `CGAL::parameters::geom_traits`: a kernel for the `Point_3` (default its `Kernel_traits`); only
    its coordinate accessors are used, the computation is in double precision (exact predicates
    for the local triangulations and orientations, `Exact_predicates_inexact_constructions_kernel`)
  - `parameters::number_of_neighbours` (k, default 12, at least 3; clamped to n - 1)
  - `CGAL::parameters::neighbor_radius` (default 0: use k nearest neighbours)
  - `parameters::meshless_weights` (default `Meshless_weights::shape_preserving`)
  - `parameters::inverse_distance_power` (default 1)
  - `parameters::parameter_domain_border` (default `Parameter_domain_border::circle`)
  - `parameters::boundary_points`, `parameters::boundary_parameters` (default: automatic)
  - `parameters::meshless_linear_solver` (default `Meshless_linear_solver::automatic`)

\return the status (never throws or aborts for bad data), a message naming offending points, the
        boundary loop, and the flipped-triangle quality count.

Complexity: O(n log n) for the kd-tree, O(n k log k) for the local triangulations, then the sparse
LU factorisation (nested-dissection ordering with METIS, else COLAMD); O(n log n) for the
orientation of the local planes (an indexed heap, O(n) memory). Deterministic: the same input gives
the same output. Terminates on every input. Limitations: the automatic boundary is that of a
reconstruction (strongly concave stretches may be bridged; pass `boundary_points` then); the
one-to-one property of Floater's theorem holds for the linear system, not necessarily for a Delaunay
triangulation of the uv points.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Point_2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Meshless_parameterization_result
meshless_parameterize(const PointRange& points, std::vector<Point_2>& uv,
                      const NamedParameters& np = CGAL::parameters::default_values()) {
  typedef internal::Meshless_kernel IK;
  typedef Meshless_parameterization_status Status;
  const internal::Meshless_settings settings = internal::meshless_settings(np);
  const std::size_t requested_k = settings.requested_k;
  const double radius = settings.radius;
  const Meshless_weights weights_kind = settings.weights_kind;
  const std::vector<std::size_t>& given_loop = settings.given_loop;
  const std::vector<std::pair<double, double>>& given_uv = settings.given_uv;

  Meshless_parameterization_result result;
  uv.clear();
  std::string message;
  auto fail = [&](Status s, const std::string& why) {
    result.status = s;
    result.message = why;
    uv.clear();
    return result;
  };

  // --- Input validation.
  const std::vector<IK::Point_3> p = internal::meshless_input_points(points, np);
  const std::size_t n = p.size();
  Status status = internal::validate_meshless_points(p, message);
  if (status != Status::success)
    return fail(status, message);
  if (radius <= 0 && requested_k < 3)
    return fail(Status::too_few_neighbours, "number_of_neighbours is " +
                                                std::to_string(requested_k) +
                                                ", at least 3 are needed");
  const std::size_t k = std::min(requested_k, n - 1);

  // --- Neighbourhoods: kd-tree over point indices, then the symmetrized graph (connectivity
  // and normal propagation).
  const internal::Meshless_point_search search(p);
  internal::Meshless_index_lists neighbors, adjacency;
  internal::Meshless_index_lists* known_neighbours = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, internal_np::meshless_neighbour_lists_t()),
      static_cast<internal::Meshless_index_lists*>(nullptr));
  status = internal::meshless_neighbourhood_graph<ConcurrencyTag>(
      search, n, k, radius, known_neighbours, neighbors, adjacency, message);
  if (status != Status::success)
    return fail(status, message);

  // --- Local rings, with their weights for the ring weight kinds.
  internal::Meshless_rings rings;
  {
    const std::size_t degenerate = internal::meshless_rings<ConcurrencyTag>(
        p, neighbors, internal::ring_weights_of(weights_kind), rings);
    if (degenerate < n)
      return fail(Status::degenerate_neighbourhood,
                  "the neighbours of " + internal::meshless_point_name(degenerate) +
                      " are collinear in its least-squares plane");
  }

  // --- Boundary loop and its parameters.
  std::vector<std::size_t> loop = given_loop;
  status = !given_loop.empty() || !given_uv.empty()
               ? internal::check_given_boundary(given_loop, given_uv, n, message)
               : internal::automatic_boundary(p, loop, result.number_of_other_boundary_candidates,
                                              message);
  if (status != Status::success)
    return fail(status, message);
  result.boundary = loop;
  std::vector<std::array<double, 2>> boundary_uv;
  if (!internal::boundary_parameters(
          given_uv, p, loop, settings.domain == Parameter_domain_border::square, boundary_uv))
    return fail(Status::invalid_boundary, "boundary_parameters has a non-finite entry");
  std::vector<char> on_boundary(n, 0);
  for (std::size_t i : loop)
    on_boundary[i] = 1;

  // --- Weights of the non-boundary points, in compressed rows; the neighbourhoods and the ring
  // weights are not needed after this.
  const std::map<std::size_t, internal::Meshless_local_ring> enlarged_rings =
      internal::enlarged_open_rings(p, search, neighbors, rings, on_boundary);
  internal::Meshless_index_lists row_points;
  std::vector<double> row_weights;
  result.number_of_fallback_points =
      internal::meshless_weight_rows(p, weights_kind, settings.power, neighbors, rings,
                                     enlarged_rings, on_boundary, row_points, row_weights);
  neighbors = internal::Meshless_index_lists();
  std::vector<double>().swap(rings.weights);

  // --- Every interior point must reach the boundary through positive weights.
  const std::size_t unreached = internal::first_point_not_reaching(row_points, row_weights, loop);
  if (unreached < n)
    return fail(Status::disconnected_neighbourhood_graph,
                internal::meshless_point_name(unreached) +
                    " is not connected to the boundary through its neighbourhoods");

  // --- The sparse system of the interior points.
  std::vector<std::array<double, 2>> solution(n, {{0., 0.}});
  for (std::size_t a = 0; a < loop.size(); ++a)
    solution[loop[a]] = boundary_uv[a];
  if (!internal::solve_meshless_interior(row_points, row_weights, on_boundary,
                                         settings.linear_solver, solution, message))
    return fail(Status::singular_system, message);
  row_points = internal::Meshless_index_lists();
  std::vector<double>().swap(row_weights);

  internal::count_flipped_local_triangles(p, adjacency, rings, enlarged_rings, loop, boundary_uv,
                                          on_boundary, solution, result);
  uv.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    uv.push_back(Point_2(solution[i][0], solution[i][1]));
  return result;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_MESHLESS_PARAMETERIZATION_H
