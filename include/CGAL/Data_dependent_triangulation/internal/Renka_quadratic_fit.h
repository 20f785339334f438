// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Renka's weighted least-squares quadratic fit of the local gradient estimator (ACM TOMS
// Algorithm 660, QSHEP2D, subroutine QSHEP2). Its own header: the Eigen factorisations it
// instantiates cost a program that does not use the local fit seconds of compilation.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_RENKA_QUADRATIC_FIT_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_RENKA_QUADRATIC_FIT_H

#include <CGAL/Data_dependent_triangulation/Gradient_estimation.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// One neighbour of the node of a local fit: offset and value difference.
struct Fit_neighbour {
  double dx, dy, df, squared_distance;
};

struct Quadratic_fit_result {
  double gx = 0, gy = 0;
  Gradient_estimation_status status = Gradient_estimation_status::ok;
  /// The last position of `neighbours` the fit read (a squared distance, at least); the fit
  /// depends on nothing beyond it.
  std::size_t last_neighbour_read = 0;
};

/// The Householder QR factorisation of `a` (at least `Columns` rows) in place, stored as
/// `Eigen::HouseholderQR` stores it (R on and above the diagonal, the reflectors below), and Q^T
/// applied to `b`. It is Eigen's own unblocked kernel, called as `HouseholderQR`'s blocked
/// driver calls it when the matrix has fewer than 48 columns, and the reflectors applied to `b`
/// as `HouseholderQR::solve` applies them, so the bits are `HouseholderQR`'s (tested). The driver
/// and `solve` would also instantiate the block-reflector products (GEMM) that never run on so
/// few columns: seconds of compilation for every program that calls the local fit.
template <int Columns>
void householder_triangularize(Eigen::Matrix<double, Eigen::Dynamic, Columns>& a,
                               Eigen::VectorXd& b) {
  typedef Eigen::Matrix<double, Eigen::Dynamic, Columns> Matrix;
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, Columns, 1> Coefficients;
  Coefficients tau(Columns);
  Eigen::Matrix<double, 1, Columns> workspace;
  Eigen::Block<Matrix, Eigen::Dynamic, Eigen::Dynamic> whole = a.block(0, 0, a.rows(), Columns);
  Eigen::Block<Coefficients, Eigen::Dynamic, 1> taus = tau.segment(0, Columns);
  Eigen::internal::householder_qr_inplace_unblocked(whole, taus, workspace.data());
  const Matrix& reflectors = a;
  for (Eigen::Index k = 0; k < Columns; ++k) {
    const Eigen::Block<const Matrix, Eigen::Dynamic, 1> essential(reflectors, k + 1, k,
                                                                  a.rows() - k - 1, 1);
    double scratch;
    b.bottomRows(a.rows() - k).applyHouseholderOnTheLeft(essential, tau(k), &scratch);
  }
}

/// The least-squares solution R^-1 (Q^T b) after `householder_triangularize(a, b)`, as
/// `HouseholderQR::solve` computes it (R must be invertible).
template <int Columns>
Eigen::Matrix<double, Columns, 1>
solve_triangularized(const Eigen::Matrix<double, Eigen::Dynamic, Columns>& a, Eigen::VectorXd b) {
  a.topLeftCorner(Columns, Columns)
      .template triangularView<Eigen::Upper>()
      .solveInPlace(b.topRows(Columns));
  return b.topRows(Columns);
}

/// The minimum-norm least-squares solution of the n x 2 system `a` x = `b`, singular values
/// below `threshold` times the largest counting as zero (`Eigen::JacobiSVD`'s rule): the 2 x 2
/// R factor by Givens rotations, one row at a time, then its SVD. `Eigen::JacobiSVD` of `a`
/// itself, with its QR preconditioners, costs a program about 9 s of compilation at -O2. (A
/// template, `Matrix` = `Eigen::Matrix<double, Eigen::Dynamic, 2>`, so that only a program that
/// fits compiles it.)
template <class Matrix>
Eigen::Vector2d minimum_norm_solution(const Matrix& a, const Eigen::VectorXd& b, double threshold) {
  Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
  Eigen::Vector2d qtb = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    double row[2] = {a(i, 0), a(i, 1)}, rhs = b(i);
    for (int k = 0; k < 2; ++k) { // rotate row i against row k of R to zero its entry k
      if (row[k] == 0)
        continue;
      const double h = std::hypot(r(k, k), row[k]), cs = r(k, k) / h, sn = row[k] / h;
      for (int j = k; j < 2; ++j) {
        const double t = r(k, j);
        r(k, j) = cs * t + sn * row[j];
        row[j] = cs * row[j] - sn * t;
      }
      const double t = qtb(k);
      qtb(k) = cs * t + sn * rhs;
      rhs = cs * rhs - sn * t;
    }
  }
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(threshold);
  return svd.solve(qtb);
}

/// Renka's nodal quadratic fit of QSHEP2 (TOMS 660): the quadratic
///   Q(x, y) = a1 dx^2 + a2 dx dy + a3 dy^2 + a4 dx + a5 dy + f_k
/// interpolating the node's value, fitted by weighted least squares to the nearest neighbours,
/// returns (a4, a5). The rules are QSHEP2's:
/// * the radius RQ is the distance to the first neighbour beyond the `nq` nearest (neighbours
///   whose squared distances differ by a relative 1e-5 count as equidistant), so exactly the
///   neighbours strictly inside RQ enter; when all `neighbours` are inside, RQ^2 = 1.1 times the
///   largest squared distance;
/// * row weights (RQ - d_i) / (RQ d_i), i.e. least-squares weights [(RQ - d_i)_+ / (RQ d_i)]^2;
/// * the quadratic columns are scaled by 1 / AV^2 and the linear ones by 1 / AV, AV the root mean
///   square distance of the initial equations;
/// * ill-conditioning: min_i |R_ii| RQ < 0.01 for the R factor of the QR factorisation; then one
///   more neighbour is added (RQ grows to the next distance), up to all `neighbours`; then the
///   second partials are damped (Marquardt, factor 1: three rows e_1, e_2, e_3 appended); if that
///   is still ill-conditioned (all neighbours collinear with the node), Renka gives up (IER = 3):
///   here the gradient is the minimum-norm weighted least-squares linear fit, reported as
///   `degenerate_neighbourhood`.
/// `neighbours` must be sorted by squared distance (ties in a stable order), distances positive.
/// (A template, `Neighbour` = `Fit_neighbour`, so that only a program that fits instantiates it.)
template <class Neighbour>
Quadratic_fit_result renka_quadratic_fit(const std::vector<Neighbour>& neighbours, std::size_t nq) {
  const double rtol = 1e-5, dtol = 0.01, sf = 1.0;
  Quadratic_fit_result result;
  const std::size_t lmax = neighbours.size();
  if (lmax == 0) {
    result.status = Gradient_estimation_status::too_few_neighbours;
    return result;
  }
  auto separated = [&](std::size_t m) { // neighbour m farther than neighbour m - 1
    const double rs = neighbours[m].squared_distance;
    return (rs - neighbours[m - 1].squared_distance) / rs >= rtol;
  };
  // Initial number of equations and radius.
  std::size_t neq = lmax;
  double rq = std::sqrt(1.1 * neighbours[lmax - 1].squared_distance);
  for (std::size_t m = std::max<std::size_t>(nq, 1); m < lmax; ++m)
    if (separated(m)) {
      neq = m;
      rq = std::sqrt(neighbours[m].squared_distance);
      break;
    }
  double sum2 = 0;
  for (std::size_t i = 0; i < neq; ++i)
    sum2 += neighbours[i].squared_distance;
  const double avsq = sum2 / double(neq), av = std::sqrt(avsq);

  typedef Eigen::Matrix<double, Eigen::Dynamic, 5> Matrix;
  typedef Eigen::VectorXd Vector;
  auto assemble = [&](std::size_t rows, double radius, bool damped, Matrix& a, Vector& b) {
    a.setZero(Eigen::Index(rows + (damped ? 3 : 0)), 5);
    b.setZero(a.rows());
    for (std::size_t i = 0; i < rows; ++i) {
      const Neighbour& n = neighbours[i];
      const double d = std::sqrt(n.squared_distance);
      const double w = d < radius ? (radius - d) / (radius * d) : 0.0;
      a.row(Eigen::Index(i)) << w * n.dx * n.dx / avsq, w * n.dx * n.dy / avsq,
          w * n.dy * n.dy / avsq, w * n.dx / av, w * n.dy / av;
      b(Eigen::Index(i)) = w * n.df;
    }
    if (damped)
      for (int j = 0; j < 3; ++j)
        a(Eigen::Index(rows) + j, j) = sf;
  };
  // Factorises the system in place (Q^T into the right-hand side); false if it has fewer than
  // five rows or is ill-conditioned.
  auto factorised_and_conditioned = [&](Matrix& system, Vector& rhs, double radius) {
    if (system.rows() < 5)
      return false;
    householder_triangularize<5>(system, rhs);
    double dmin = std::abs(system(0, 0));
    for (int i = 1; i < 5; ++i)
      dmin = std::min(dmin, std::abs(system(i, i)));
    return dtol <= dmin * radius;
  };
  auto note_reads = [&]() { result.last_neighbour_read = std::min(neq, lmax - 1); };
  auto solve = [&](const Matrix& qr, const Vector& qtb) {
    const Eigen::Matrix<double, 5, 1> x = solve_triangularized<5>(qr, qtb);
    result.gx = x(3) / av;
    result.gy = x(4) / av;
  };

  Matrix a;
  Vector b;
  for (;;) {
    assemble(neq, rq, false, a, b);
    if (factorised_and_conditioned(a, b, rq)) {
      solve(a, b); // still a full quadratic fit (exact for quadratics): `ok`
      note_reads();
      return result;
    }
    if (neq == lmax)
      break;
    // Add equations until the radius grows (equidistant neighbours enter together).
    std::size_t m = neq + 1;
    while (m < lmax && !separated(m))
      ++m;
    neq = m;
    rq = m < lmax ? std::sqrt(neighbours[m].squared_distance)
                  : std::sqrt(1.1 * neighbours[lmax - 1].squared_distance);
  }
  // Damping of the second partials.
  assemble(neq, rq, true, a, b);
  result.status = Gradient_estimation_status::stabilized;
  if (factorised_and_conditioned(a, b, rq)) {
    solve(a, b);
    note_reads();
    return result;
  }
  // Degenerate: minimum-norm weighted linear fit.
  Eigen::Matrix<double, Eigen::Dynamic, 2> lin(static_cast<Eigen::Index>(neq), 2);
  Vector rhs(static_cast<Eigen::Index>(neq));
  for (std::size_t i = 0; i < neq; ++i) {
    const Neighbour& n = neighbours[i];
    const double d = std::sqrt(n.squared_distance);
    const double w = d < rq ? (rq - d) / (rq * d) : 0.0;
    lin.row(Eigen::Index(i)) << w * n.dx / av, w * n.dy / av;
    rhs(Eigen::Index(i)) = w * n.df;
  }
  // Not Eigen's CompleteOrthogonalDecomposition: on these exactly rank-deficient matrices its
  // result varied from run to run (different bits for the same input); the SVD is deterministic.
  const Eigen::Vector2d x = minimum_norm_solution(lin, rhs, 1e-8);
  result.gx = x(0) / av;
  result.gy = x(1) / av;
  result.status = Gradient_estimation_status::degenerate_neighbourhood;
  note_reads();
  return result;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_RENKA_QUADRATIC_FIT_H
