// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_BORDER_CHORDS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_BORDER_CHORDS_H

#include <CGAL/Data_dependent_triangulation/internal/Swap_validity_predicates.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationPipeline

Swaps away the *border chords* of a triangle mesh: the interior edges whose two vertices are both
on the border. A fixed-border parameterization (Tutte, mean value, ...) maps a triangle mesh
one-to-one onto a convex polygon only if no such edge joins two border vertices that land on the
same straight side (Floater 2003): on a square border, a chord between two vertices of one side
makes its triangles degenerate in the parameter domain. The Delaunay triangulation of parameter
points on a square has none on a side, but edge swaps in R<sup>3</sup> (curvature or energy
criteria) may create them, and a border that turns at other vertices than the square's corners
puts ears on a side.

The chord `(a, b)` of the faces `(a, b, c)` and `(b, a, d)` is swapped to `(c, d)` when `c` and
`d` are not both on the border, the edge `(c, d)` does not exist, neither new triangle is
degenerate and the orientation is kept (each new normal has a positive dot product with each old
normal), all decided exactly (filtered, as in `optimize_triangle_mesh()`). When `(a, b, c)` is an
ear (its edges at `c` are border edges), the ear's own normal is not asked: the new normals need
only agree with that of `(b, a, d)` and with each other. A sliver ear folded onto its neighbour
(measured on nefertiti.off: an angle of 172 degrees at the tip, normals 140 degrees apart) is
then swapped away, which removes the fold. Each swap replaces a
chord by an edge with an interior vertex, so the number of chords drops and the function
terminates after at most that many swaps.

\tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces
\param mesh the mesh, modified in place (its vertices and points do not change)
\param np optional `vertex_point_map` and `geom_traits`
\returns the number of chords left (those no valid swap removes)
*/
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t flip_border_chords(TriangleMesh& mesh,
                               const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Kernel;
  CGAL_precondition(CGAL::is_triangle_mesh(mesh));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, mesh));
  auto on_border = [&](typename GT::vertex_descriptor v) { return bool(is_border(v, mesh)); };
  auto is_chord = [&](halfedge_descriptor h) {
    return !is_border_edge(h, mesh) && on_border(source(h, mesh)) && on_border(target(h, mesh));
  };
  const internal::Exact_collinear_3<Kernel> collinear;
  const internal::Filtered_mesh_test<Kernel, internal::Keeps_orientation> keeps_orientation;
  const internal::Filtered_mesh_test<Kernel, internal::Ear_swap_keeps_neighbour_orientation>
      ear_swap_keeps_orientation;
  // Whether the third vertex of the face of h (a -> b) is the tip of an ear: the face's two other
  // edges are border edges.
  auto is_ear = [&](halfedge_descriptor h) {
    return is_border_edge(next(h, mesh), mesh) && is_border_edge(prev(h, mesh), mesh);
  };

  std::size_t left = 0;
  for (bool swapped = true; swapped;) {
    swapped = false;
    left = 0;
    std::vector<edge_descriptor> chords;
    for (edge_descriptor e : edges(mesh))
      if (is_chord(halfedge(e, mesh)))
        chords.push_back(e);
    for (edge_descriptor e : chords) {
      const halfedge_descriptor h = halfedge(e, mesh);
      if (!is_chord(h)) // an earlier swap of this pass changed it
        continue;
      const auto a = source(h, mesh), b = target(h, mesh);
      const auto c = target(next(h, mesh), mesh), d = target(next(opposite(h, mesh), mesh), mesh);
      const auto pa = get(vpm, a), pb = get(vpm, b), pc = get(vpm, c), pd = get(vpm, d);
      // h is (a, b) in the face (a, b, c): the faces are (a, b, c) and (b, a, d)
      const bool orientation_kept =
          keeps_orientation(pa, pb, pc, pd) ||
          (is_ear(h) && ear_swap_keeps_orientation(pa, pb, pc, pd)) ||
          (is_ear(opposite(h, mesh)) && ear_swap_keeps_orientation(pb, pa, pd, pc));
      const bool valid = c != d && !(on_border(c) && on_border(d)) &&
                         !halfedge(c, d, mesh).second && !collinear(pa, pd, pc) &&
                         !collinear(pb, pc, pd) && orientation_kept;
      if (!valid) {
        ++left;
        continue;
      }
      CGAL::Euler::flip_edge(h, mesh);
      swapped = true;
    }
  }
  return left;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_BORDER_CHORDS_H
