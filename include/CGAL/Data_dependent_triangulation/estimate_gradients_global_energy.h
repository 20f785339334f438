// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_ESTIMATE_GRADIENTS_GLOBAL_ENERGY_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_ESTIMATE_GRADIENTS_GLOBAL_ENERGY_H

#include <CGAL/Data_dependent_triangulation/Clough_tocher_spline_traits_2.h>
#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>
#include <CGAL/Data_dependent_triangulation/internal/Concurrent_status_reduction.h>
#include <CGAL/Data_dependent_triangulation/internal/Gradient_estimation_helpers.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/tags.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// The thin-plate energy of one reduced Clough-Tocher element with zero vertex values, as a
/// quadratic form in the gradients g = (g0x, g0y, g1x, g1y, g2x, g2y): E = g^T Q g. The
/// coefficients are linear in the data and the energy is a quadratic form in the coefficients, so
/// E is exactly a quadratic form; Q is recovered by polarisation from energies of the element
/// evaluated in double:
///   Q_ii = E(e_i),  Q_ij = [E(e_i + e_j) - E(e_i - e_j)] / 4,
/// with the unit vectors scaled by 1 / L (L the longest edge), so that every probe is a spline of
/// unit size. The triangle is translated to p0 = 0 first (the energy is invariant).
///
/// General values reduce to this case: the element reproduces linear functions and the energy
/// ignores them, so E(f, g) = (g - a)^T Q (g - a) with a the gradient of the linear interpolant of
/// f, repeated at the three vertices (`linear_interpolant_gradient()`). Writing the energy this way
/// keeps the null space of linear functions exact, whatever the rounding of Q: linear data give
/// g = a exactly even on slivers whose Q entries reach 1e17.
/// (This and the assembly and solve below are templates, `Coordinates` = `std::array<double, 2>`,
/// so that a program that includes the header without calling the estimator does not compile the
/// sparse factorisation.)
template <class Coordinates>
Eigen::Matrix<double, 6, 6> clough_tocher_energy_form(const std::array<Coordinates, 3>& p) {
  typedef CGAL::Simple_cartesian<double> DK;
  typedef DK::Point_2 Point;
  typedef DK::Vector_2 Vector;
  const Clough_tocher_spline_traits_2<DK> traits;
  const auto construct = traits.construct_bezier_coefficients_object();
  const auto energy = traits.compute_thin_plate_energy_object();
  const Point q0(0, 0), q1(p[1][0] - p[0][0], p[1][1] - p[0][1]),
      q2(p[2][0] - p[0][0], p[2][1] - p[0][1]);
  const double length = std::sqrt(
      std::max({q1.x() * q1.x() + q1.y() * q1.y(), q2.x() * q2.x() + q2.y() * q2.y(),
                (q2.x() - q1.x()) * (q2.x() - q1.x()) + (q2.y() - q1.y()) * (q2.y() - q1.y())}));
  const double scale = 1.0 / length;
  auto e = [&](const std::array<double, 6>& g) {
    return energy(q0, q1, q2,
                  construct(q0, q1, q2, 0.0, 0.0, 0.0, Vector(g[0], g[1]), Vector(g[2], g[3]),
                            Vector(g[4], g[5])));
  };
  Eigen::Matrix<double, 6, 6> form;
  std::array<double, 6> x;
  for (int i = 0; i < 6; ++i) {
    x.fill(0.0);
    x[i] = scale;
    form(i, i) = e(x);
    for (int j = i + 1; j < 6; ++j) {
      x[j] = scale;
      const double plus = e(x);
      x[j] = -scale;
      const double minus = e(x);
      x[j] = 0.0;
      form(i, j) = form(j, i) = (plus - minus) / 4.0;
    }
  }
  return form / (scale * scale);
}

/// The gradient of the linear interpolant of the values f at the triangle p.
inline std::array<double, 2>
linear_interpolant_gradient(const std::array<std::array<double, 2>, 3>& p,
                            const std::array<double, 3>& f) {
  const double ux = p[1][0] - p[0][0], uy = p[1][1] - p[0][1];
  const double vx = p[2][0] - p[0][0], vy = p[2][1] - p[0][1];
  const double det = ux * vy - uy * vx;
  const double df1 = f[1] - f[0], df2 = f[2] - f[0];
  return {{(df1 * vy - df2 * uy) / det, (df2 * ux - df1 * vx) / det}};
}

/// Solves the SPD `system` by `Eigen::SimplicialLDLT` (AMD ordering) and one step of
/// iterative refinement: `ok`, or `singular_system` when a pivot is not positive.
template <class SparseMatrix, class Vector>
Gradient_estimation_status solve_directly(const SparseMatrix& system, const Vector& rhs,
                                          Vector& g) {
  Eigen::SimplicialLDLT<SparseMatrix> solver(system);
  if (solver.info() != Eigen::Success)
    return Gradient_estimation_status::singular_system;
  const Vector d = solver.vectorD();
  // Only the sign: the pivots legitimately span many orders of magnitude (a hull sliver of
  // 1e-17 relative area has gradient energies of 1e17), and LDL^T of an SPD matrix is stable.
  if (!(d.minCoeff() > 0) || !std::isfinite(d.maxCoeff()))
    return Gradient_estimation_status::singular_system;
  g = solver.solve(rhs);
  g += solver.solve(rhs - system * g); // one step of iterative refinement
  return solver.info() == Eigen::Success ? Gradient_estimation_status::ok
                                         : Gradient_estimation_status::singular_system;
}

/// One finite face's vertex numbers, energy form and linear interpolant's gradient, and its
/// circle ratio.
struct Face_energy {
  std::array<std::size_t, 3> id;
  Eigen::Matrix<double, 6, 6> form;
  std::array<double, 2> a;
  double circle_ratio;
};

/// Inradius over circumradius of the triangle p: 1/2 for an equilateral triangle, 0 for a
/// degenerate one. With r = 2A / (a + b + c) and R = abc / (4A): r / R = 8 A^2 / ((a + b + c) abc).
inline double circle_ratio(const std::array<std::array<double, 2>, 3>& p) {
  auto length = [&](int i, int j) { return std::hypot(p[j][0] - p[i][0], p[j][1] - p[i][1]); };
  const double a = length(1, 2), b = length(0, 2), c = length(0, 1);
  const double twice_area = std::abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                                     (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  return 2 * twice_area * twice_area / ((a + b + c) * a * b * c);
}

/// The faces' energies in iteration order (computed in parallel with ConcurrencyTag: the forms
/// are most of the assembly); empty if a face is degenerate once rounded to double.
template <class ConcurrencyTag, class Triangulation>
std::vector<Face_energy> face_energies(const Triangulation& tr,
                                       const Indexed_vertices<Triangulation>& data) {
  std::vector<typename Triangulation::Face_handle> handles;
  handles.reserve(std::size_t(tr.number_of_faces()));
  for (auto f : tr.finite_face_handles())
    handles.push_back(f);
  std::vector<Face_energy> faces(handles.size());
  const Gradient_estimation_status status = reduce_status_over_blocks<ConcurrencyTag>(
      faces.size(), 256, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
          Face_energy& face = faces[k];
          std::array<std::array<double, 2>, 3> p;
          for (int i = 0; i < 3; ++i) {
            face.id[i] = data.index.at(handles[k]->vertex(i));
            p[i] = data.points[face.id[i]];
          }
          if ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                  (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]) ==
              0.0)
            return Gradient_estimation_status::singular_system;
          face.form = clough_tocher_energy_form(p);
          face.circle_ratio = circle_ratio(p);
          face.a = linear_interpolant_gradient(
              p, {{data.values[face.id[0]], data.values[face.id[1]], data.values[face.id[2]]}});
        }
        return Gradient_estimation_status::ok;
      });
  if (status != Gradient_estimation_status::ok)
    faces.clear();
  return faces;
}

/// Scales the form of every face whose circle ratio is below `threshold` by (ratio / threshold)^3.
/// The forms are scale-invariant and grow like ratio^-3 on needles (|Q| 2.3e6 at height 1e-2 of a
/// unit base, 2.3e18 at 1e-6), like ratio^-1.5 on caps: the weight bounds a needle's form near the
/// threshold's and makes a cap's vanish, and is continuous in the points (1 at the threshold).
inline void weight_slivers(std::vector<Face_energy>& faces, double threshold) {
  for (Face_energy& face : faces)
    if (face.circle_ratio < threshold)
      face.form *= std::pow(face.circle_ratio / threshold, 3);
}

/// sum Q_f, from the faces' forms in face order.
template <class Face>
Eigen::SparseMatrix<double> energy_system(const std::vector<Face>& faces, std::size_t n) {
  typedef Eigen::Triplet<double> Triplet;
  std::vector<Triplet> triplets;
  triplets.reserve(36 * faces.size());
  for (const Face& face : faces)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        triplets.emplace_back(Eigen::Index(2 * face.id[r / 2] + r % 2),
                              Eigen::Index(2 * face.id[c / 2] + c % 2), face.form(r, c));
  Eigen::SparseMatrix<double> system(Eigen::Index(2 * n), Eigen::Index(2 * n));
  system.setFromTriplets(triplets.begin(), triplets.end());
  return system;
}

/// sum Q_f a_f, summed in face order (the order of the sequential assembly: bit-identical).
template <class Face>
Eigen::VectorXd energy_right_hand_side(const std::vector<Face>& faces, std::size_t n) {
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(2 * n));
  for (const Face& face : faces)
    for (int r = 0; r < 6; ++r) {
      const Eigen::Index row = Eigen::Index(2 * face.id[r / 2] + r % 2);
      for (int c = 0; c < 6; ++c)
        rhs(row) += face.form(r, c) * face.a[c % 2];
    }
  return rhs;
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationGradients

Estimates the vertex gradients of a planar triangulation that minimise the total thin-plate energy
of the reduced Clough-Tocher spline (`Clough_tocher_interpolant_2`) for the given values, with
slivers weighted down: with `parameters::sliver_circle_ratio(0)` this is the `min_E` estimate of
matplotlib's `CubicTriInterpolator` (there with its own HCT element and energy).

Why the weights: the energy form of a face does not depend on its size but grows like the cube of
the inverse circle ratio on a needle, so on scattered nodes a few hull slivers (circle ratios of
1e-4 to 1e-8) outweigh every other face, and the minimiser bends the gradients at their vertices
to flatten them: on 1000 random nodes the plain estimate was 4000 times less accurate than local
fits (SSE/SSM 0.037 against 9e-6 inside the hull, F1-F10). A face whose circle ratio rho is below
the threshold rho0 (default 0.01) enters with weight (rho / rho0)^3; the same study gives 6.4e-6.
On node sets without such faces (grids) nothing changes. The energy is a quadratic form in the 2n
gradient components, summed over faces as E_f = (g_f - a_f)^T Q_f (g_f - a_f), with a_f the gradient
of the face's linear interpolant and Q_f a 6x6 form obtained by polarisation of the element's exact
energy
(`internal::clough_tocher_energy_form()`); the minimiser solves the sparse symmetric positive
definite system (sum Q_f) g = sum Q_f a_f, factorised by `Eigen::SimplicialLDLT` (a
direct solver with AMD ordering: no iteration that can stall, unlike matplotlib's PCG at 10^4 to
10^5 points).

The matrix sum Q_f is positive definite for a triangulation of dimension 2: zero energy with zero
values means a C1 piecewise-linear, hence linear, function vanishing at three non-collinear points.
Hence linear data are reproduced exactly (zero energy; tested to round-off). Quadratic data are in
general *not* reproduced: the minimiser satisfies natural boundary conditions and differs from the
quadratic's gradients near the boundary (its energy is lower; tested).

Computed in double precision; deterministic (vertices numbered in iteration order, faces visited
in iteration order, a deterministic ordering and factorisation).

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` (needs oneTBB) or
        `CGAL::Parallel_if_available_tag`: the faces' energy forms are computed in parallel; the
        system is assembled and factorised sequentially, so the result is bit-identical
\tparam Triangulation a `CGAL::Triangulation_2` (points `Point_2`, or `Point_3` with projection
        traits)
\tparam ValueMap a `ReadablePropertyMap` from `Vertex_handle` to a number type
\tparam GradientMap a `WritablePropertyMap` from `Vertex_handle` to `K::Vector_2`
\param tr the triangulation
\param values the data values
\param gradients receives one gradient per finite vertex
\param np optional named parameters:
\cgalNamedParamsBegin
  \cgalParamNBegin{sliver_circle_ratio}
    \cgalParamDescription{faces whose inradius over circumradius is below this value are weighted
      by (ratio / value)^3 in the energy}
    \cgalParamType{`double`}
    \cgalParamDefault{0.01; 0 weights every face by 1}
    \cgalParamExtra{`Data_dependent_triangulation::parameters::sliver_circle_ratio()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\return `ok`; `too_few_neighbours` when the triangulation's dimension is below 2 (zero gradients
        are written); `singular_system` when the factorisation fails or a pivot is not
        positive (the system is then not numerically positive definite), or a face is
        degenerate once rounded to double (zero gradients are written); `non_finite_result`
        when the solution is not finite (zero gradients are written).

Complexity: O(n) assembly (36 element energies per face), then a sparse Cholesky factorisation
(about O(n^1.5) for planar meshes).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Triangulation, class ValueMap,
          class GradientMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
Gradient_estimation_status
estimate_gradients_global_energy(const Triangulation& tr, const ValueMap& values,
                                 GradientMap gradients,
                                 const NamedParameters& np = CGAL::parameters::default_values()) {
  internal::check_concurrency_tag<ConcurrencyTag>();
  const internal::Indexed_vertices<Triangulation> data(tr, values);
  const std::size_t n = data.size();
  auto write_zero = [&]() {
    for (auto v : data.vertices)
      internal::put_gradient_2(gradients, v, 0.0, 0.0);
  };
  if (tr.dimension() < 2 || n < 3) {
    write_zero();
    return Gradient_estimation_status::too_few_neighbours;
  }
  std::vector<internal::Face_energy> faces = internal::face_energies<ConcurrencyTag>(tr, data);
  if (faces.empty()) { // a face is degenerate once rounded to double: it has no element
    write_zero();
    return Gradient_estimation_status::singular_system;
  }
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::weight_slivers(faces,
                           choose_parameter(get_parameter(np, internal_np::sliver_circle_ratio_t()),
                                            default_sliver_circle_ratio));
  const Eigen::SparseMatrix<double> system = internal::energy_system(faces, n);
  const Eigen::VectorXd rhs = internal::energy_right_hand_side(faces, n);
  Eigen::VectorXd g;
  if (internal::solve_directly(system, rhs, g) != Gradient_estimation_status::ok) {
    write_zero();
    return Gradient_estimation_status::singular_system;
  }
  if (!g.allFinite()) { // e.g. an overflow in the assembly or the solve
    write_zero();
    return Gradient_estimation_status::non_finite_result;
  }
  for (std::size_t i = 0; i < n; ++i)
    internal::put_gradient_2(gradients, data.vertices[i], g(Eigen::Index(2 * i)),
                             g(Eigen::Index(2 * i + 1)));
  return Gradient_estimation_status::ok;
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_ESTIMATE_GRADIENTS_GLOBAL_ENERGY_H
