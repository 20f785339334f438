// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_DEGENERATE_TRIANGLES_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_DEGENERATE_TRIANGLES_H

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

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `flip_degenerate_triangles()` did.
struct Degenerate_triangle_flips {
  std::size_t flipped = 0; ///< degenerate triangles swapped away, one swap each
  std::size_t left = 0;    ///< degenerate triangles that no valid swap removes
};

/*!
\ingroup PkgDataDependentTriangulationPipeline

Swaps away the degenerate triangles of a triangle mesh in R<sup>3</sup>: the faces whose three
vertices are collinear (decided exactly). Samples along a straight line, as a scanner or a grid
gives them, make such faces when three consecutive ones are joined, for example at the corner of
a parameter domain. Their normals and angles are undefined, so no curvature or energy criterion
can judge a swap that involves them, and they make a parameterization degenerate.

Three distinct collinear points have one between the other two, so a degenerate face `(a, b, c)`
with `c` strictly between `a` and `b` is a cap whose longest edge is `(a, b)`. When `(a, b)` is an
interior edge, with face `(b, a, d)` across, and `d` is not on the line (the face across is not
degenerate) and the edge `(c, d)` does not exist, `(a, b)` is swapped to `(c, d)`: the two new
faces `(a, d, c)` and `(b, c, d)` split the face across along `c d`, so they are not degenerate and
keep its orientation. Each swap removes one degenerate face and creates none, so the function
terminates after at most that many swaps. A cap whose longest edge is on the border, or whose face
across is degenerate too with no other swap left to change it, is counted in `left`.

\tparam TriangleMesh a model of `MutableFaceGraph` with triangle faces
\param mesh the mesh, modified in place (its vertices and points do not change)
\param np optional `vertex_point_map` and `geom_traits`
*/
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Degenerate_triangle_flips
flip_degenerate_triangles(TriangleMesh& mesh,
                          const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Kernel;
  CGAL_precondition(CGAL::is_triangle_mesh(mesh));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, mesh));
  const internal::Exact_collinear_3<Kernel> collinear;
  const internal::Exact_strictly_between_3<Kernel> strictly_between;
  auto point = [&](halfedge_descriptor h) { return get(vpm, target(h, mesh)); };
  // The halfedge of the longest edge of a degenerate face: the edge (a, b) whose opposite corner c
  // lies between a and b.
  auto longest_edge = [&](face_descriptor f) {
    for (halfedge_descriptor h : halfedges_around_face(halfedge(f, mesh), mesh))
      if (strictly_between(point(prev(h, mesh)), point(next(h, mesh)), point(h)))
        return h;
    return GT::null_halfedge(); // not degenerate
  };

  Degenerate_triangle_flips result;
  for (bool swapped = true; swapped;) {
    swapped = false;
    std::vector<face_descriptor> degenerate;
    for (face_descriptor f : faces(mesh)) {
      const halfedge_descriptor h = halfedge(f, mesh);
      if (collinear(point(prev(h, mesh)), point(h), point(next(h, mesh))))
        degenerate.push_back(f);
    }
    result.left = 0;
    for (face_descriptor f : degenerate) {
      const halfedge_descriptor h = longest_edge(f); // (a, b) in (a, b, c)
      if (h == GT::null_halfedge())
        continue; // an earlier swap of this pass removed it
      const halfedge_descriptor across = opposite(h, mesh);
      const auto c = target(next(h, mesh), mesh), d = target(next(across, mesh), mesh);
      const bool valid =
          !is_border(across, mesh) && c != d && !halfedge(c, d, mesh).second &&
          !collinear(get(vpm, source(h, mesh)), get(vpm, target(h, mesh)), get(vpm, d));
      if (!valid) {
        ++result.left;
        continue;
      }
      CGAL::Euler::flip_edge(h, mesh);
      ++result.flipped;
      swapped = true;
    }
  }
  return result;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_FLIP_DEGENERATE_TRIANGLES_H
