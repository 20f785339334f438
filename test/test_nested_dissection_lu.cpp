// The nested-dissection LU of the parameterizations' sparse systems
// (internal/Nested_dissection_lu.h), checked against Eigen's SparseLU with its own COLAMD ordering
// and partial pivoting, and against the definitions: the ordering is a permutation whose reordered
// matrix has the reordered diagonal, and the solution's residual is at rounding level.
#include <CGAL/Data_dependent_triangulation/internal/Nested_dissection_lu.h>

#include <gtest/gtest.h>

#include "test_random.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cstring>
#include <thread>
#include <vector>

namespace nested_dissection_lu_test {

namespace DDT = CGAL::Data_dependent_triangulation;
typedef DDT::internal::Nested_dissection_lu Solver;
typedef Solver::Matrix Matrix;

/// The matrix of a meshless-like system on a jittered `side` x `side` grid: each unknown is a
/// convex combination of its grid neighbours and of a few random farther points (so the pattern
/// is not symmetric), the points on the grid's border moved to the right-hand side: a
/// non-singular, weakly row diagonally dominant M-matrix. With `negative`, some weights are
/// negative (as cotangent weights can be) and the diagonal is the sum of their absolute values.
Matrix grid_system(int side, std::uint64_t seed, bool negative = false) {
  Portable_rng rng(seed);
  const int n = side * side;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    const int x = i % side, y = i / side;
    std::vector<int> neighbours;
    for (int d : {-1, 1}) {
      if (x + d >= 0 && x + d < side)
        neighbours.push_back(i + d);
      if (y + d >= 0 && y + d < side)
        neighbours.push_back(i + d * side);
    }
    neighbours.push_back(rng.integer(0, n - 1));
    double total = 0;
    for (int j : neighbours) {
      if (j == i)
        continue;
      double w = rng.uniform(0.1, 1.0);
      if (negative && rng.uniform(0, 1) < 0.1)
        w = -0.2 * w;
      entries.emplace_back(i, j, -w);
      total += std::abs(w);
    }
    // A border row also weighs the fixed border points: strictly dominant.
    const bool border = x == 0 || y == 0 || x == side - 1 || y == side - 1;
    entries.emplace_back(i, i, border ? total + 1 : total);
  }
  Matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  return a;
}

Eigen::MatrixXd right_hand_sides(Eigen::Index n, std::uint64_t seed) {
  Portable_rng rng(seed);
  Eigen::MatrixXd b(n, 2);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int c = 0; c < 2; ++c)
      b(i, c) = rng.uniform(-1, 1);
  return b;
}

#ifdef CGAL_METIS_ENABLED

TEST(NestedDissectionLu, OrderingIsAPermutationThatReordersRowsAndColumnsTogether) {
  const Matrix a = grid_system(40, 1);
  Solver::Permutation p;
  ASSERT_TRUE(Solver::nested_dissection_order(a, p));
  ASSERT_EQ(p.size(), a.rows());
  std::vector<int> sorted(p.indices().data(), p.indices().data() + p.size());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i)
    ASSERT_EQ(sorted[i], int(i));
  const Matrix reordered = p.transpose() * a * p;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    ASSERT_EQ(reordered.coeff(i, i), a.coeff(p.indices()(i), p.indices()(i))) << i;
  // Not the identity: the ordering does reorder.
  EXPECT_FALSE(std::is_sorted(p.indices().data(), p.indices().data() + p.size()));
}

TEST(NestedDissectionLu, SolvesAsColamdPartialPivotingDoesToRounding) {
  for (int side : {3, 17, 60})
    for (bool negative : {false, true}) {
      const Matrix a = grid_system(side, 10 + side, negative);
      const Eigen::MatrixXd b = right_hand_sides(a.rows(), 20 + side);
      Solver solver;
      ASSERT_TRUE(solver.compute(a)) << side;
      const Eigen::MatrixXd x = solver.solve(b);
      Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>> reference;
      reference.compute(a);
      ASSERT_EQ(reference.info(), Eigen::Success);
      const Eigen::MatrixXd y = reference.solve(b);
      const double scale = y.cwiseAbs().maxCoeff();
      EXPECT_LE((x - y).cwiseAbs().maxCoeff(), 1e-12 * scale) << side << " " << negative;
      EXPECT_LE((a * x - b).cwiseAbs().maxCoeff(), 1e-13 * b.cwiseAbs().maxCoeff())
          << side << " " << negative;
    }
}

TEST(NestedDissectionLu, SameSolutionBitForBitOnEveryRun) {
  const Matrix a = grid_system(50, 3);
  const Eigen::MatrixXd b = right_hand_sides(a.rows(), 4);
  Solver first, second;
  ASSERT_TRUE(first.compute(a));
  ASSERT_TRUE(second.compute(a));
  const Eigen::MatrixXd x = first.solve(b), y = second.solve(b);
  ASSERT_EQ(x.size(), y.size());
  EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * std::size_t(x.size())), 0);
}

// METIS keeps global state (its random generator): concurrent solves must still order alike.
// Many small solves, so that the orderings overlap: with the mutex around METIS removed, this
// failed in 5 of 6 runs (2026-12-25), in about a second each.
TEST(NestedDissectionLu, ConcurrentSolvesEqualTheSequentialOneBitForBit) {
  const Matrix a = grid_system(30, 6);
  const Eigen::MatrixXd b = right_hand_sides(a.rows(), 7);
  Solver reference;
  ASSERT_TRUE(reference.compute(a));
  const Eigen::MatrixXd expected = reference.solve(b);
  std::vector<Eigen::MatrixXd> results(4);
  std::vector<std::thread> threads;
  for (Eigen::MatrixXd& result : results)
    threads.emplace_back([&a, &b, &result] {
      for (int round = 0; round < 40; ++round) {
        Solver solver;
        if (solver.compute(a))
          result = solver.solve(b);
      }
    });
  for (std::thread& t : threads)
    t.join();
  for (const Eigen::MatrixXd& result : results) {
    ASSERT_EQ(result.size(), expected.size());
    EXPECT_EQ(
        std::memcmp(result.data(), expected.data(), sizeof(double) * std::size_t(expected.size())),
        0);
  }
}

TEST(NestedDissectionLu, SingularMatricesAreRefused) {
  Matrix a = grid_system(10, 5);
  // Column 7 all zero: no pivot.
  for (Eigen::Index c = 7; c < 8; ++c)
    for (Matrix::InnerIterator it(a, c); it; ++it)
      it.valueRef() = 0;
  Solver solver;
  EXPECT_FALSE(solver.compute(a));
  EXPECT_FALSE(solver.ok());
  EXPECT_EQ(solver.number_of_factor_entries(), 0u);
  Matrix rectangular(3, 4);
  EXPECT_FALSE(solver.compute(rectangular));
}

#else

TEST(NestedDissectionLu, UnavailableWithoutMetis) {
  static_assert(!DDT::internal::nested_dissection_lu_available, "");
  Solver solver;
  EXPECT_FALSE(solver.compute(grid_system(5, 1)));
}

#endif

} // namespace nested_dissection_lu_test
