// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The sparse solve of `meshless_parameterize()`: (I - Lambda) x = b for the interior points, two
// right-hand sides (u and v). Lambda is row-stochastic with positive weights, so the matrix is a
// non-singular M-matrix (every interior point reaches the boundary), but not symmetric.
//
// The default is a direct LU factorization after a nested-dissection ordering of rows and columns
// (Nested_dissection_lu.h; with METIS), else after a COLAMD ordering of the columns; both are
// exact to rounding. On 10^6 samples of the wavy height field (2-core machine,
// benchmark/results/reconstruct_scale.md) the meshless stage of `ddt reconstruct` took 72 s with
// the first against 98 s with the second. BiCGSTAB with an incomplete LU preconditioner (computed
// once for both right-hand sides) is offered as the alternative: 26-28 iterations per right-hand
// side at 10^5 samples and 86 at 10^6, each about a triangular solve of the preconditioner's
// (fill factor 10) factors; slower than the COLAMD-ordered LU at both sizes.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_LINEAR_SOLVE_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_LINEAR_SOLVE_H

#include <CGAL/Data_dependent_triangulation/internal/Meshless_neighbourhoods.h>
#include <CGAL/Data_dependent_triangulation/internal/Nested_dissection_lu.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The linear solver of `meshless_parameterize()` (named parameter
/// `parameters::meshless_linear_solver()`).
enum class Meshless_linear_solver {
  /// The default: `nested_dissection_lu` where METIS is linked (`CGAL_METIS_ENABLED`), else
  /// `sparse_lu` (the fastest at 10^5 and 10^6 samples).
  automatic,
  /// `Eigen::SparseLU` with the COLAMD ordering of the columns and partial pivoting: exact to
  /// rounding.
  sparse_lu,
  /// `Eigen::BiCGSTAB` with an `Eigen::IncompleteLUT` preconditioner, to a relative residual
  /// |A x - b| <= 1e-12 |b| (2-norm, each right-hand side); falls back to `sparse_lu` if it does
  /// not converge.
  iterative,
  /// `Eigen::SparseLU` after a nested-dissection ordering (METIS) of rows and columns, pivots on
  /// the diagonal: exact to rounding, about a third of the fill of `sparse_lu` on 10^6 samples.
  /// Without METIS, `sparse_lu`.
  nested_dissection_lu
};

namespace internal {

/// The relative residual of the iterative solve (see `Meshless_linear_solver::iterative`).
constexpr double meshless_iterative_tolerance = 1e-12;

typedef Eigen::SparseMatrix<double> Meshless_matrix;

inline bool meshless_solve_by_lu(const Meshless_matrix& matrix, const Eigen::MatrixXd& rhs,
                                 Eigen::MatrixXd& x, std::string& message) {
  Eigen::SparseLU<Meshless_matrix, Eigen::COLAMDOrdering<int>> solver;
  solver.analyzePattern(matrix);
  solver.factorize(matrix);
  if (solver.info() != Eigen::Success) {
    message = "sparse LU factorisation failed: " + solver.lastErrorMessage();
    return false;
  }
  x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) {
    message = "sparse LU solve failed";
    return false;
  }
  return true;
}

// False (and x untouched) if the preconditioner fails or an iteration does not converge.
inline bool meshless_solve_iteratively(const Meshless_matrix& matrix, const Eigen::MatrixXd& rhs,
                                       Eigen::MatrixXd& x) {
  Eigen::BiCGSTAB<Meshless_matrix, Eigen::IncompleteLUT<double>> solver;
  solver.setTolerance(meshless_iterative_tolerance);
  solver.compute(matrix);
  if (solver.info() != Eigen::Success)
    return false;
  Eigen::MatrixXd y(rhs.rows(), rhs.cols());
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    y.col(c) = solver.solve(rhs.col(c));
    if (solver.info() != Eigen::Success)
      return false;
  }
  if (!y.allFinite())
    return false;
  x = std::move(y);
  return true;
}

// False (and x untouched) without METIS or if the factorization fails.
inline bool meshless_solve_by_nested_dissection(const Meshless_matrix& matrix,
                                                const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) {
  Nested_dissection_lu solver;
  if (!solver.compute(matrix))
    return false;
  Eigen::MatrixXd y = solver.solve(rhs);
  if (!y.allFinite())
    return false;
  x = std::move(y);
  return true;
}

/// Solves `matrix x = rhs` with `solver`. Returns false with a message if no solution was found.
inline bool solve_meshless_system(const Meshless_matrix& matrix, const Eigen::MatrixXd& rhs,
                                  Eigen::MatrixXd& x, Meshless_linear_solver solver,
                                  std::string& message) {
  if (solver == Meshless_linear_solver::iterative && meshless_solve_iteratively(matrix, rhs, x))
    return true;
  if ((solver == Meshless_linear_solver::automatic ||
       solver == Meshless_linear_solver::nested_dissection_lu) &&
      meshless_solve_by_nested_dissection(matrix, rhs, x))
    return true;
  return meshless_solve_by_lu(matrix, rhs, x, message);
}

/// Solves for the parameter points of the non-boundary points: u_i - sum_j w_ij u_j = 0, the
/// boundary points' (given in `solution`) moved to the right-hand side. Writes the interior
/// points to `solution`; false with a message if the system could not be solved to a relative
/// residual of 1e-8 (maximum norm).
inline bool
solve_meshless_interior(const Meshless_index_lists& rows, const std::vector<double>& weights,
                        const std::vector<char>& on_boundary, Meshless_linear_solver linear_solver,
                        std::vector<std::array<double, 2>>& solution, std::string& message) {
  const std::size_t n = rows.size();
  std::vector<std::size_t> unknown(n, meshless_no_index);
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!on_boundary[i])
      unknown[i] = m++;
  if (m == 0)
    return true;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(rows.items.size() + m);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(m), 2);
  for (std::size_t i = 0; i < n; ++i) {
    if (on_boundary[i])
      continue;
    const Eigen::Index row = Eigen::Index(unknown[i]);
    triplets.emplace_back(row, row, 1.);
    for (std::size_t e = rows.offsets[i]; e < rows.offsets[i + 1]; ++e) {
      const std::size_t j = rows.items[e];
      if (on_boundary[j]) {
        rhs(row, 0) += weights[e] * solution[j][0];
        rhs(row, 1) += weights[e] * solution[j][1];
      } else {
        triplets.emplace_back(row, Eigen::Index(unknown[j]), -weights[e]);
      }
    }
  }
  Meshless_matrix matrix(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);
  matrix.makeCompressed();
  Eigen::MatrixXd x;
  if (!solve_meshless_system(matrix, rhs, x, linear_solver, message))
    return false;
  const double residual = (matrix * x - rhs).cwiseAbs().maxCoeff();
  const double scale = std::max(1., rhs.cwiseAbs().maxCoeff());
  if (!(residual <= 1e-8 * scale)) {
    message = "the solution's residual " + std::to_string(residual) + " is too large";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!on_boundary[i])
      solution[i] = {{x(Eigen::Index(unknown[i]), 0), x(Eigen::Index(unknown[i]), 1)}};
  return true;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_LINEAR_SOLVE_H
