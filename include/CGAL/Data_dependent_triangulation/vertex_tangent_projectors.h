// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_VERTEX_TANGENT_PROJECTORS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_VERTEX_TANGENT_PROJECTORS_H

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/property_map.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/*!
\ingroup PkgDataDependentTriangulationRef

The tangent-plane projectors \f$I - n n^T\f$ of the unit vertex normals \f$n\f$ of a triangle
mesh (`Polygon_mesh_processing::compute_vertex_normals()`), one row per axis, by vertex index.
They are the gradients of the identity map of the surface: with the vertex coordinates as
vector-valued data, `Clough_tocher_interpolant_3` and `Thin_plate_energy_criterion_3` turn them
into the C<sup>1</sup> Clough-Tocher surface through the vertices and its thin-plate energy.

\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex index map
\tparam Vector_3 the kernel's vector type
*/
template <class Vector_3, class TriangleMesh>
std::vector<std::array<Vector_3, 3>> vertex_tangent_projectors(const TriangleMesh& mesh) {
  std::vector<Vector_3> normals(num_vertices(mesh));
  Polygon_mesh_processing::compute_vertex_normals(
      mesh, boost::make_iterator_property_map(normals.begin(), get(CGAL::vertex_index, mesh)));
  std::vector<std::array<Vector_3, 3>> projectors(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Vector_3& n = normals[i];
    projectors[i] = {{Vector_3(1, 0, 0) - n.x() * n, Vector_3(0, 1, 0) - n.y() * n,
                      Vector_3(0, 0, 1) - n.z() * n}};
  }
  return projectors;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_VERTEX_TANGENT_PROJECTORS_H
