// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A direct sparse solve for the matrices of the parameterizations (the meshless system, CGAL's
// fixed-border mesh parameterizations): rows and columns are reordered together by a nested
// dissection of the matrix graph (METIS_NodeND on the pattern of A + A^T), and Eigen's SparseLU
// factors the reordered matrix with pivots that stay on the diagonal unless it is smaller than a
// tenth of the largest entry of its column.
//
// Why not SparseLU's own orderings: COLAMD orders the columns only and lets partial pivoting pick
// the rows, which on these graphs gives about three times the fill (see
// benchmark/results/reconstruct_scale.md); a symmetric ordering (AMD, METIS) given to SparseLU as
// a column ordering alone puts the pivots off the diagonal, and that factorization did not finish
// in minutes at 10^5 samples. The meshless system and the barycentric and mean value mesh systems
// are diagonally dominant M-matrices: elimination on the diagonal is stable for them (the Schur
// complements stay diagonally dominant), so the symmetric reordering keeps its fill.
//
// Only with METIS (CGAL_METIS_ENABLED, the target CGAL::METIS_support); without it
// `nested_dissection_lu_available` is false and the callers keep their other solvers.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_NESTED_DISSECTION_LU_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_NESTED_DISSECTION_LU_H

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#ifdef CGAL_METIS_ENABLED
#include <metis.h>
#endif

#include <algorithm>
#include <cstddef>
#include <mutex>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

#ifdef CGAL_METIS_ENABLED
constexpr bool nested_dissection_lu_available = true;
#else
constexpr bool nested_dissection_lu_available = false;
#endif

/// The pivot threshold of `Nested_dissection_lu`: the diagonal entry is the pivot unless it is
/// smaller than this fraction of the largest entry of its column.
constexpr double nested_dissection_pivot_threshold = 0.1;

/// Sparse LU with a nested-dissection ordering of rows and columns (see the file comment).
class Nested_dissection_lu {
public:
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Permutation;

  /// Orders and factors the square matrix `a`; false if METIS is not available, the ordering
  /// failed or the matrix is singular to the factorization.
  bool compute(const Matrix& a) {
    m_ok = false;
    if (a.rows() != a.cols() || !nested_dissection_order(a, m_permutation))
      return false;
    const Matrix reordered = m_permutation.transpose() * a * m_permutation;
    m_lu.setPivotThreshold(nested_dissection_pivot_threshold);
    m_lu.analyzePattern(reordered);
    m_lu.factorize(reordered);
    m_ok = m_lu.info() == Eigen::Success;
    return m_ok;
  }

  bool ok() const { return m_ok; }

  /// x with `a` x = `b`, for the last successful `compute(a)`; `b` has one column per
  /// right-hand side.
  template <class Rhs> Eigen::MatrixXd solve(const Rhs& b) const {
    const Eigen::MatrixXd reordered_b = m_permutation.transpose() * b;
    const Eigen::MatrixXd y = m_lu.solve(reordered_b);
    return m_permutation * y;
  }

  /// The number of entries of the factors (L and U), a measure of the fill.
  std::size_t number_of_factor_entries() const {
    return m_ok ? std::size_t(m_lu.nnzL() + m_lu.nnzU()) : 0;
  }

  /// The nested-dissection ordering of the graph of `a` + `a`^T: `permutation`^T `a`
  /// `permutation` is `a` reordered. False without METIS or if METIS fails.
  static bool nested_dissection_order(const Matrix& a, Permutation& permutation);

private:
  Permutation m_permutation;
  Eigen::SparseLU<Matrix, Eigen::NaturalOrdering<int>> m_lu;
  bool m_ok = false;
};

#ifdef CGAL_METIS_ENABLED
/// The adjacency of the graph of `a` + `a`^T without loops, in METIS's compressed rows.
inline void symmetrized_graph(const Nested_dissection_lu::Matrix& a, std::vector<idx_t>& offsets,
                              std::vector<idx_t>& neighbours) {
  const Eigen::Index n = a.cols();
  std::vector<idx_t> degree(std::size_t(n) + 1, 0);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Nested_dissection_lu::Matrix::InnerIterator it(a, c); it; ++it)
      if (it.index() != c) {
        ++degree[std::size_t(c)];
        ++degree[std::size_t(it.index())];
      }
  offsets.assign(std::size_t(n) + 1, 0);
  for (Eigen::Index i = 0; i < n; ++i)
    offsets[std::size_t(i) + 1] = offsets[std::size_t(i)] + degree[std::size_t(i)];
  neighbours.resize(std::size_t(offsets.back()));
  std::vector<idx_t> next(offsets.begin(), offsets.end() - 1);
  for (Eigen::Index c = 0; c < n; ++c)
    for (Nested_dissection_lu::Matrix::InnerIterator it(a, c); it; ++it)
      if (it.index() != c) {
        neighbours[std::size_t(next[std::size_t(c)]++)] = idx_t(it.index());
        neighbours[std::size_t(next[std::size_t(it.index())]++)] = idx_t(c);
      }
  // Entries present in both a and a^T appear twice: keep each neighbour once.
  idx_t kept = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto first = neighbours.begin() + offsets[std::size_t(i)];
    const auto last = neighbours.begin() + offsets[std::size_t(i) + 1];
    std::sort(first, last);
    const idx_t start = kept;
    for (auto j = first; j != last; ++j)
      if (j == first || *j != *(j - 1))
        neighbours[std::size_t(kept++)] = *j;
    offsets[std::size_t(i)] = start;
  }
  offsets[std::size_t(n)] = kept;
  neighbours.resize(std::size_t(kept));
}

// METIS keeps its random generator (and its memory bookkeeping) in global state: concurrent
// calls give other orderings (other rounding) or worse. Our calls take turns; a program that
// calls METIS elsewhere at the same time is not covered.
inline std::mutex& metis_mutex() {
  static std::mutex mutex;
  return mutex;
}

inline bool Nested_dissection_lu::nested_dissection_order(const Matrix& a,
                                                          Permutation& permutation) {
  std::vector<idx_t> offsets, neighbours;
  symmetrized_graph(a, offsets, neighbours);
  idx_t n = idx_t(a.cols());
  std::vector<idx_t> order(static_cast<std::size_t>(n)), inverse(static_cast<std::size_t>(n));
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options); // a fixed seed: the same ordering on every run
  const std::lock_guard<std::mutex> turn(metis_mutex());
  if (n > 0 && METIS_NodeND(&n, offsets.data(), neighbours.data(), nullptr, options, order.data(),
                            inverse.data()) != METIS_OK)
    return false;
  // METIS: row i of the reordered matrix is row order[i] of a; (P^T a P)(i, j) is
  // a(P.indices()(i), P.indices()(j)).
  permutation.resize(Eigen::Index(n));
  for (idx_t i = 0; i < n; ++i)
    permutation.indices()(Eigen::Index(i)) = int(order[std::size_t(i)]);
  return true;
}
#else
inline bool Nested_dissection_lu::nested_dissection_order(const Matrix&, Permutation&) {
  return false;
}
#endif

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_NESTED_DISSECTION_LU_H
