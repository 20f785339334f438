// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_DISCRETE_CURVATURE_CRITERION_3_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_DISCRETE_CURVATURE_CRITERION_3_H

#include <CGAL/Data_dependent_triangulation/Swap_configuration.h>
#include <CGAL/Data_dependent_triangulation/internal/Discrete_curvature.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_decision.h>
#include <CGAL/Data_dependent_triangulation/internal/Mean_curvature_double_stage.h>
#include <CGAL/FPU.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/enum.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/optional/optional.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationCriteria

The global costs of `Discrete_curvature_criterion_3`, built from the discrete curvatures of Dyn,
Hormann, Kim and Levin at a vertex `v` (N. Dyn, K. Hormann, S.-J. Kim, D. Levin, "Optimizing 3D
triangulations using discrete curvature analysis", in Mathematical Methods for Curves and
Surfaces: Oslo 2000, 2001):
- the Gaussian curvature `K(v) = G(v) / (A(v)/3)` with the angle deficit `G(v) = 2 pi - sum_i
  alpha_i` at an interior vertex and `G(v) = pi - sum_i alpha_i` at a boundary vertex, `alpha_i`
  the angles at `v` of its triangles and `A(v)` their total area (Gauss-Bonnet);
- the absolute mean curvature `|H|(v) = M(v) / (A(v)/3)` with `M(v) = 1/4 sum_i |e_i| beta_i`, the
  sum over the interior edges `e_i` at `v`, `beta_i` in `[0, pi]` the angle between the normals of
  the two triangles at `e_i` (their model: each edge rounded off by a cylinder of small radius,
  whose mean curvature integrates to `|e| beta / 2`, half of it to each end vertex).

The paper compares three cost functions derived from these curvatures. Each cost below integrates
a curvature density over the surface with the barycentric area `A(v)/3` of each vertex, so that
the areas cancel where they can:
*/
enum class Discrete_curvature_cost {
  /// Total absolute mean curvature, `sum_v (A(v)/3) |H|(v) = sum_v M(v) = 1/2 sum_e |e| beta_e`
  /// over the interior edges: a cost on edges (zero exactly on planar meshes).
  absolute_mean_curvature,
  /// Total absolute Gaussian curvature, `sum_v (A(v)/3) |K(v)| = sum_v |G(v)|`. The deficits of
  /// `a`, `b`, `c`, `d` have the same sum before and after a swap (the two triangles' angles sum
  /// to `2 pi` either way), so this cost changes only where a deficit changes sign: other swaps
  /// are exact ties, which the interval stage cannot certify (`EQUAL`, counted), e.g. every swap
  /// on a convex polyhedron, whose cost is `4 pi` whatever its triangulation.
  absolute_gaussian_curvature,
  /// Total absolute curvature `|kappa_1| + |kappa_2|`, which is `2 |H|` where `K >= 0` and
  /// `2 sqrt(H^2 - K)` where `K < 0`: `sum_v 2 sqrt(M(v)^2 + (A(v)/3) max(-G(v), 0))`.
  absolute_curvature,
  /// Total curvature `kappa_1^2 + kappa_2^2 = 4 H^2 - 2 K`: `sum_v (4 M(v)^2 / (A(v)/3) - 2 G(v))`.
  total_curvature
};

/*!
\ingroup PkgDataDependentTriangulationCriteria

The discrete-curvature swap criteria of Dyn, Hormann, Kim and Levin (2001, see
`Discrete_curvature_cost`) on a triangle mesh in R^3: a swap is made when it lowers the chosen
global cost. The change of the global cost is computed locally and exactly as a sum over what the
swap changes: for `absolute_mean_curvature` the six edges whose normal angle changes (the removed
diagonal `(a, b)`, the new one `(c, d)` and the four sides of the quadrilateral, whose faces across
are read from the mesh), for the vertex costs the four vertices `a`, `b`, `c`, `d`, whose
angle deficits, areas and edge sums are recomputed from their one-rings in the mesh. The criterion
therefore keeps a reference to the mesh and must be evaluated on its current state, before the
swap, as `optimize_triangle_mesh()` does.

Certified decisions: angles are transcendental, so no exact arithmetic decides ties. Every
quantity is enclosed with interval arithmetic (`Interval_nt`; the angles with `atan2` on the
interval bounds, using its monotonicity and a relative safety margin of 2^-40 for the libm
error). `comparison` is `SMALLER` only when the interval of the change of cost lies below zero, so
the cost certainly decreases; `LARGER` when it lies above; otherwise `EQUAL`: near-ties (the
interval contains 0) never swap, and `number_of_filter_failures()` counts them (an exact zero,
as on planar meshes for `absolute_mean_curvature`, is not counted). For `absolute_mean_curvature` on
points whose coordinates are doubles, a first stage computes the change once in plain double with
a certified error bound and answers `LARGER` when the bound proves that the cost rises (the common
answer near a local optimum); it never answers otherwise, so the swaps made and their order are
those of the interval stage alone (a `LARGER` of this stage carries the double value as its
approximate decrease; where the interval would have contained zero it is not counted as a filter
failure). As every swap of the flipper then strictly lowers a cost that only depends on the
triangulation, and a mesh has finitely many triangulations, the flipper terminates.

A model of `SwapCriterion`, for `optimize_triangle_mesh()`. `uses_vertex_rings` is `true`: the
evaluation depends on the one-rings of `a`, `b`, `c`, `d`, so after each swap the flipper revisits
every edge incident to or opposite a vertex of the new faces (those whose evaluation the swap
changed), and re-evaluates a queued candidate before swapping it. Both flip orders therefore end
at a local optimum.

Degenerate input: a degenerate triangle in a one-ring has undefined angles; their enclosure is
then all of `[0, pi]` and the decision is made only if it holds for every value in it (usually
not: `EQUAL`). For `total_curvature` a vertex whose triangles have zero total area has an
unbounded cost: never `SMALLER`.

Complexity: `O(1)` per evaluation for `absolute_mean_curvature`, `O(deg a + deg b + deg c +
deg d)` for the other costs.

\tparam TriangleMesh a model of `FaceGraph` (halfedge graph) with triangle faces
\tparam VertexPointMap a `ReadablePropertyMap` from the vertex descriptor to the point type
        (default: the internal `vertex_point` map)
\tparam GeomTraits a kernel with `Compute_x_3`, `Compute_y_3`, `Compute_z_3` (default: the
        kernel of the point type); any number type with `to_interval()` (`Epick`, `Epeck`,
        `Simple_cartesian<double>`)
*/
template <class TriangleMesh,
          class VertexPointMap =
              typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type,
          class GeomTraits = typename Kernel_traits<
              typename boost::property_traits<VertexPointMap>::value_type>::Kernel>
class Discrete_curvature_criterion_3 {
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef internal::Curvature_interval Interval;

public:
  /// The faces across the sides are read from the mesh; asking the flipper for them makes it
  /// refresh the candidates around each swap (see above).
  static constexpr bool uses_outer_vertices = true;
  /// Vertex costs reach the whole one-rings of the quadrilateral's vertices (see above).
  static constexpr bool uses_vertex_rings = true;

  /// \param mesh the mesh, which must outlive the criterion; evaluations read its current state
  /// \param cost the global cost to lower
  /// \param vpm its points, the same as the flipper's `vertex_point_map`
  /// \param traits the kernel
  Discrete_curvature_criterion_3(const TriangleMesh& mesh, Discrete_curvature_cost cost,
                                 VertexPointMap vpm, const GeomTraits& traits = GeomTraits())
      : mesh_(mesh), cost_(cost), vpm_(vpm), traits_(traits) {}

  /// With the internal points of the mesh, `get(CGAL::vertex_point, mesh)` (the default
  /// `VertexPointMap`).
  Discrete_curvature_criterion_3(const TriangleMesh& mesh, Discrete_curvature_cost cost)
      : Discrete_curvature_criterion_3(mesh, cost, get(CGAL::vertex_point, mesh)) {}

  /// See `SwapCriterion`: `compare(cost after, cost before)`, certified (see above). The
  /// approximate decrease is the midpoint of the certified interval of `cost before - cost
  /// after` (the double evaluation if the interval is unbounded, or if the double stage
  /// decided).
  /// \pre `(a, b)` is an interior edge of the mesh with faces `(a, b, c)` and `(b, a, d)`, and the
  /// edge `(c, d)` does not exist
  template <class VertexHandle, class Point>
  Swap_evaluation evaluate(const Swap_configuration<VertexHandle, Point>& q) const {
    const Quadrilateral r = quadrilateral(q);
    Swap_evaluation result;
    double rise;
    if (cost_ == Discrete_curvature_cost::absolute_mean_curvature &&
        mean_curvature_certainly_rises(r, rise)) {
      result.comparison = LARGER; // the double stage: no swap, so no queue position either
      result.approximate_decrease = -rise;
      return result;
    }
    Interval change = Interval::largest(); // after - before
    // No exact stage (the costs are transcendental): what the intervals cannot decide is EQUAL.
    result.comparison = internal::filtered_decision(
        [&] {
          change = cost_change<Interval>(r);
          return CGAL::compare(change, Interval(0));
        },
        [] { return EQUAL; }, &filter_failures_);
    const double middle = -(change.inf() + change.sup()) / 2;
    result.approximate_decrease = std::isfinite(middle) ? middle : approximate_decrease(q);
    return result;
  }

  /// `cost before - cost after` of the swap, in double (also for uphill swaps).
  /// \pre as for `evaluate()`
  template <class VertexHandle, class Point>
  double approximate_decrease(const Swap_configuration<VertexHandle, Point>& q) const {
    Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    return -cost_change<double>(quadrilateral(q));
  }

  /// `true` for `absolute_mean_curvature`, whose evaluation reads only the quadrilateral and its
  /// outer vertices (not the vertex rings): `optimize_triangle_mesh()` then answers repeated
  /// evaluations of an unchanged configuration from a memo.
  bool evaluation_reads_only_configuration() const {
    return cost_ == Discrete_curvature_cost::absolute_mean_curvature;
  }

  /// Comparisons that the interval stage could not certify (answered `EQUAL`, no swap).
  std::size_t number_of_filter_failures() const { return filter_failures_; }

  /// The global cost of the current mesh, in double (`O(size of the mesh)`).
  double global_cost() const {
    Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
    double sum = 0;
    if (cost_ == Discrete_curvature_cost::absolute_mean_curvature) {
      for (auto e : edges(mesh_)) {
        const halfedge_descriptor h = halfedge(e, mesh_);
        if (!is_border_edge(h, mesh_))
          sum += bending_of<double>(h) / 2;
      }
      return sum;
    }
    for (auto v : vertices(mesh_)) {
      Ring_sums<double> s;
      add_ring<double>(v, s, nullptr);
      sum += vertex_cost(s, is_border(v, mesh_) != boost::none);
    }
    return sum;
  }

private:
  template <class NT> struct Ring_sums {
    NT angle = NT(0);   // sum of the angles at the vertex
    NT bending = NT(0); // sum of |e| beta over the interior edges at the vertex (4 M)
    NT area = NT(0);    // total area of the triangles at the vertex (A)
  };

  template <class NT> internal::Coordinates_3<NT> coordinates(vertex_descriptor v) const {
    const auto& p = get(vpm_, v);
    const auto x = traits_.compute_x_3_object();
    const auto y = traits_.compute_y_3_object();
    const auto z = traits_.compute_z_3_object();
    if constexpr (std::is_same<NT, double>::value)
      return {{CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p))}};
    else
      return {
          {NT(CGAL::to_interval(x(p))), NT(CGAL::to_interval(y(p))), NT(CGAL::to_interval(z(p)))}};
  }

  vertex_descriptor third(halfedge_descriptor h) const { return target(next(h, mesh_), mesh_); }

  // |e| beta of the interior edge of h.
  template <class NT> NT bending_of(halfedge_descriptor h) const {
    return internal::edge_bending(coordinates<NT>(source(h, mesh_)),
                                  coordinates<NT>(target(h, mesh_)), coordinates<NT>(third(h)),
                                  coordinates<NT>(third(opposite(h, mesh_))));
  }

  // Adds the contributions of the one-ring of v, except the faces in `skip_faces` and the edges
  // to `skip_vertices` (both of size 2 and 4 when given).
  template <class NT>
  void add_ring(vertex_descriptor v, Ring_sums<NT>& s,
                const std::array<vertex_descriptor, 4>* skip_vertices,
                const std::array<face_descriptor, 2>* skip_faces = nullptr) const {
    if (halfedge(v, mesh_) == Graph_traits::null_halfedge())
      return; // isolated vertex
    const internal::Coordinates_3<NT> pv = coordinates<NT>(v);
    for (halfedge_descriptor h : halfedges_around_target(halfedge(v, mesh_), mesh_)) {
      const vertex_descriptor u = source(h, mesh_);
      const face_descriptor f = face(h, mesh_);
      if (!is_border(h, mesh_) &&
          (skip_faces == nullptr || (f != (*skip_faces)[0] && f != (*skip_faces)[1]))) {
        const internal::Coordinates_3<NT> pu = coordinates<NT>(u), pw = coordinates<NT>(third(h));
        s.angle += internal::corner_angle(pv, pu, pw);
        s.area += internal::triangle_area(pv, pu, pw);
      }
      if (is_border_edge(h, mesh_))
        continue;
      if (skip_vertices != nullptr && (u == (*skip_vertices)[0] || u == (*skip_vertices)[1] ||
                                       u == (*skip_vertices)[2] || u == (*skip_vertices)[3]))
        continue;
      s.bending += bending_of<NT>(h);
    }
  }

  template <class NT> NT vertex_cost(const Ring_sums<NT>& s, bool on_border) const {
    const NT pi = internal::pi_value(NT(0));
    const NT deficit = (on_border ? pi : NT(2) * pi) - s.angle;
    const NT mean = s.bending / NT(4);
    const NT area = s.area / NT(3);
    switch (cost_) {
    case Discrete_curvature_cost::absolute_mean_curvature:
      return mean;
    case Discrete_curvature_cost::absolute_gaussian_curvature:
      return internal::absolute_value(deficit);
    case Discrete_curvature_cost::absolute_curvature:
      return NT(2) *
             internal::square_root(mean * mean + area * internal::positive_part(NT(0) - deficit));
    case Discrete_curvature_cost::total_curvature:
      return NT(4) * mean * mean / area - NT(2) * deficit;
    }
    return NT(0);
  }

  // The quadrilateral of the swap as seen in the mesh.
  struct Quadrilateral {
    std::array<vertex_descriptor, 4> v;      // a, b, c, d
    halfedge_descriptor ab;                  // a -> b, in the face (a, b, c)
    std::array<halfedge_descriptor, 4> side; // c -> a, b -> c, a -> d, d -> b (Outer_edge order)
  };

  template <class VertexHandle, class Point>
  Quadrilateral quadrilateral(const Swap_configuration<VertexHandle, Point>& q) const {
    Quadrilateral r;
    r.v = {{q.vertices[0], q.vertices[1], q.vertices[2], q.vertices[3]}};
    const auto found = halfedge(r.v[0], r.v[1], mesh_);
    CGAL_precondition(found.second && !is_border_edge(found.first, mesh_));
    r.ab = found.first;
    const halfedge_descriptor ba = opposite(r.ab, mesh_);
    CGAL_precondition(third(r.ab) == r.v[2] && third(ba) == r.v[3]);
    CGAL_precondition(!halfedge(r.v[2], r.v[3], mesh_).second);
    r.side = {{prev(r.ab, mesh_), next(r.ab, mesh_), next(ba, mesh_), prev(ba, mesh_)}};
    return r;
  }

  // The coordinates of v, if they are doubles exactly: always with Epick, and with Epeck where
  // its lazy values are doubles.
  bool exact_double_coordinates(vertex_descriptor v, internal::Coordinates_3<double>& out) const {
    const auto& p = get(vpm_, v);
    const std::pair<double, double> x = CGAL::to_interval(traits_.compute_x_3_object()(p));
    const std::pair<double, double> y = CGAL::to_interval(traits_.compute_y_3_object()(p));
    const std::pair<double, double> z = CGAL::to_interval(traits_.compute_z_3_object()(p));
    out = {{x.first, y.first, z.first}};
    return x.first == x.second && y.first == y.second && z.first == z.second;
  }

  // The double stage of absolute_mean_curvature (Mean_curvature_double_stage.h): true if the
  // cost certainly rises; `rise` receives the double value of the change.
  bool mean_curvature_certainly_rises(const Quadrilateral& r, double& rise) const {
    typedef internal::Coordinates_3<double> C;
    std::array<C, 8> p; // a, b, c, d, then the outer apexes
    std::array<const C*, 4> outer = {{nullptr, nullptr, nullptr, nullptr}};
    bool exact = true;
    for (int i = 0; i < 4; ++i)
      exact = exact && exact_double_coordinates(r.v[i], p[i]);
    for (int i = 0; i < 4 && exact; ++i) {
      const halfedge_descriptor across = opposite(r.side[i], mesh_);
      if (is_border(across, mesh_))
        continue;
      exact = exact_double_coordinates(third(across), p[4 + i]);
      outer[i] = &p[4 + i];
    }
    return exact && internal::mean_curvature_certainly_rises(p[0], p[1], p[2], p[3], outer, rise);
  }

  // cost after - cost before.
  template <class NT> NT cost_change(const Quadrilateral& r) const {
    typedef internal::Coordinates_3<NT> C;
    const C a = coordinates<NT>(r.v[0]), b = coordinates<NT>(r.v[1]), c = coordinates<NT>(r.v[2]),
            d = coordinates<NT>(r.v[3]);

    // Bending |e| beta of the six changed edges, before and after (zero for a border side), each
    // side against its unchanged outer face (q, p, o).
    std::array<NT, 4> side_before, side_after;
    const auto sides = internal::swap_sides(a, b, c, d);
    for (int i = 0; i < 4; ++i) {
      const halfedge_descriptor across = opposite(r.side[i], mesh_);
      if (is_border(across, mesh_)) {
        side_before[i] = side_after[i] = NT(0);
        continue;
      }
      const C o = coordinates<NT>(third(across));
      const C &p = *sides[i][0], &pq = *sides[i][1];
      side_before[i] = internal::edge_bending(p, pq, *sides[i][2], o);
      side_after[i] = internal::edge_bending(p, pq, *sides[i][3], o);
    }
    const NT ab_before = internal::edge_bending(a, b, c, d);
    const NT cd_after = internal::edge_bending(d, c, a, b);

    if (cost_ == Discrete_curvature_cost::absolute_mean_curvature) {
      const NT before =
          ab_before + side_before[0] + side_before[1] + side_before[2] + side_before[3];
      const NT after = cd_after + side_after[0] + side_after[1] + side_after[2] + side_after[3];
      return (after - before) / NT(2);
    }

    // Vertex costs: the unchanged part of each one-ring, plus the changed angles, areas and
    // bendings before and after.
    const std::array<face_descriptor, 2> quad_faces = {
        {face(r.ab, mesh_), face(opposite(r.ab, mesh_), mesh_)}};
    const NT abc = internal::triangle_area(a, b, c), bad = internal::triangle_area(b, a, d);
    const NT adc = internal::triangle_area(a, d, c), bcd = internal::triangle_area(b, c, d);
    enum { CA = 0, BC = 1, AD = 2, DB = 3 };
    std::array<Ring_sums<NT>, 4> before, after;
    // a
    before[0].angle = internal::corner_angle(a, b, c) + internal::corner_angle(a, d, b);
    after[0].angle = internal::corner_angle(a, d, c);
    before[0].area = abc + bad;
    after[0].area = adc;
    before[0].bending = ab_before + side_before[CA] + side_before[AD];
    after[0].bending = side_after[CA] + side_after[AD];
    // b
    before[1].angle = internal::corner_angle(b, c, a) + internal::corner_angle(b, a, d);
    after[1].angle = internal::corner_angle(b, c, d);
    before[1].area = abc + bad;
    after[1].area = bcd;
    before[1].bending = ab_before + side_before[BC] + side_before[DB];
    after[1].bending = side_after[BC] + side_after[DB];
    // c
    before[2].angle = internal::corner_angle(c, a, b);
    after[2].angle = internal::corner_angle(c, a, d) + internal::corner_angle(c, d, b);
    before[2].area = abc;
    after[2].area = adc + bcd;
    before[2].bending = side_before[CA] + side_before[BC];
    after[2].bending = side_after[CA] + side_after[BC] + cd_after;
    // d
    before[3].angle = internal::corner_angle(d, b, a);
    after[3].angle = internal::corner_angle(d, c, a) + internal::corner_angle(d, b, c);
    before[3].area = bad;
    after[3].area = adc + bcd;
    before[3].bending = side_before[AD] + side_before[DB];
    after[3].bending = side_after[AD] + side_after[DB] + cd_after;

    NT change(0);
    for (int i = 0; i < 4; ++i) {
      Ring_sums<NT> fixed;
      add_ring<NT>(r.v[i], fixed, &r.v, &quad_faces);
      before[i].angle += fixed.angle;
      before[i].area += fixed.area;
      before[i].bending += fixed.bending;
      after[i].angle += fixed.angle;
      after[i].area += fixed.area;
      after[i].bending += fixed.bending;
      const bool on_border = is_border(r.v[i], mesh_) != boost::none;
      change += vertex_cost(after[i], on_border) - vertex_cost(before[i], on_border);
    }
    return change;
  }

  const TriangleMesh& mesh_;
  Discrete_curvature_cost cost_;
  VertexPointMap vpm_;
  GeomTraits traits_;
  mutable std::size_t filter_failures_ = 0;
};

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_DISCRETE_CURVATURE_CRITERION_3_H
