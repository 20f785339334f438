// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_TRIANGLE_MESH_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_TRIANGLE_MESH_H

#include <CGAL/Data_dependent_triangulation/Flip_statistics.h>
#include <CGAL/Data_dependent_triangulation/internal/Face_graph_swap_adaptor.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_evaluation_cache.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_optimizer.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationFlipper

Lawson-style local optimization of a triangle mesh in R^3 for a swap criterion (Algorithm 1 of
Sharma and Sha on surface meshes): swaps interior edges with `Euler::flip_edge()` while a swap
lowers the criterion's cost, until none does or a limit is reached. Vertices and their points never
change; only the connectivity does.

The interior edge `(a, b)` of the faces `(a, b, c)` and `(b, a, d)` is swapped only if all of the
following hold, each decided exactly (the kernel's predicates when they are exact, otherwise
Epick's, or an interval stage with an exact rational fallback):
- it is not constrained (`edge_is_constrained_map`) and `c != d`;
- the edge `(c, d)` does not exist yet (the mesh stays a combinatorial surface);
- with `avoid_border_chords`, `(c, d)` is not a new border chord: `c` and `d` are not both border
  vertices, unless `a` and `b` are too (so the number of chords never grows, and a mesh without
  interior vertices, all chords, can still be optimized);
- neither new triangle `(a, d, c)`, `(b, c, d)` is degenerate (collinear points);
- the surface keeps its orientation (no fold): each new normal has a positive dot product with
  each old normal;
- with a `maximum_normal_angle`, the old diagonal, the new diagonal and the four sides of the
  quadrilateral (with their faces after the swap) all bend by at most that angle, so that no edge
  bending more than the limit (a sharp feature) is removed or created;
- the criterion answers `SMALLER` (or an old triangle is degenerate: then any valid swap is made).

Termination and monotonicity as for `optimize_triangulation_2()`: every swap strictly lowers the
criterion's cost, so the optimization ends on every input; no swap creates a degenerate triangle.
Determinism: candidates are ordered by approximate decrease, ties by the vertex indices of the
mesh (`vertex_index_map`).

A criterion may declare `bool evaluation_reads_only_configuration() const` returning `true` when
its evaluation of a `Swap_configuration` depends only on the configuration's vertices, outer
vertices and their points (as `Discrete_curvature_criterion_3` with
`Discrete_curvature_cost::absolute_mean_curvature`): the flipper then keeps the last evaluation of
each edge and answers a re-evaluation of the same configuration from it (the same decisions and
statistics, fewer evaluations; 40 bytes per halfedge).

\tparam TriangleMesh a model of `MutableFaceGraph` whose faces are all triangles
\tparam SwapCriterion a model of `SwapCriterion` for
        `Swap_configuration<vertex_descriptor, Point_3>`

\param mesh the mesh, modified in place
\param criterion the swap criterion
\param np optional named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{vertex indices, used to break ties deterministically}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the kernel}
    \cgalParamDefault{the kernel of the point type}
  \cgalParamNEnd
  \cgalParamNBegin{edge_is_constrained_map}
    \cgalParamDescription{edges that are never swapped}
    \cgalParamType{a `ReadablePropertyMap` from `edge_descriptor` to `bool`}
    \cgalParamDefault{no constrained edge}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_normal_angle}
    \cgalParamDescription{sharp-feature limit in degrees, set by
      `Data_dependent_triangulation::parameters::maximum_normal_angle()`}
    \cgalParamDefault{180 (no limit)}
  \cgalParamNEnd
  \cgalParamNBegin{avoid_border_chords}
    \cgalParamDescription{when `true`, no swap replaces an edge by an edge between two border
      vertices unless the old edge joins two border vertices too, set by
      `Data_dependent_triangulation::parameters::avoid_border_chords()`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{flip_order}
    \cgalParamDescription{as for `optimize_triangulation_2()`}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the largest number of swaps}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{as for `optimize_triangulation_2()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\pre `CGAL::is_triangle_mesh(mesh)`
\return the `Flip_statistics` of the run.
*/
template <class TriangleMesh, class SwapCriterion,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Flip_statistics
optimize_triangle_mesh(TriangleMesh& mesh, SwapCriterion& criterion,
                       const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  CGAL_precondition(CGAL::is_triangle_mesh(mesh));
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Kernel;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  typedef Static_boolean_property_map<typename GT::edge_descriptor, false> No_constraint;
  const auto ecm =
      choose_parameter<No_constraint>(get_parameter(np, CGAL::internal_np::edge_is_constrained));
  const double angle =
      choose_parameter(get_parameter(np, internal_np::maximum_normal_angle_t()), 180.);
  const bool avoid_chords =
      choose_parameter(get_parameter(np, internal_np::avoid_border_chords_t()), false);
  typedef internal::Face_graph_swap_adaptor<TriangleMesh, Kernel, std::decay_t<decltype(vpm)>,
                                            std::decay_t<decltype(vim)>,
                                            std::decay_t<decltype(ecm)>>
      Adaptor;
  Adaptor adaptor(mesh, vpm, vim, ecm, angle, avoid_chords);
  if (internal::evaluation_reads_only_configuration(criterion)) {
    // Unchanged quadrilaterals are answered from a memo of their last evaluation: the same
    // decisions, at a fraction of the evaluations.
    internal::Swap_evaluation_cache<SwapCriterion, TriangleMesh, std::decay_t<decltype(vim)>>
        cached(criterion, mesh, vim);
    return internal::optimize_with_adaptor(adaptor, cached, np);
  }
  return internal::optimize_with_adaptor(adaptor, criterion, np);
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_OPTIMIZE_TRIANGLE_MESH_H
