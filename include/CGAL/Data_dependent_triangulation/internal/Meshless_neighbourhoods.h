// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The neighbourhoods of `meshless_parameterize()` in flat storage: index lists in compressed
// rows (one offset per point, no heap block per point), the k nearest neighbours or the points
// within a radius of every point (kd-tree queries, one per point, in parallel with oneTBB under
// `CGAL::Parallel_tag`), and the symmetrized neighbourhood graph. Every list is sorted the same
// way whatever the schedule, so parallel and sequential runs give the same lists.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_NEIGHBOURHOODS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_NEIGHBOURHOODS_H

#include <CGAL/Data_dependent_triangulation/internal/Meshless_parameterization_impl.h>

#include <CGAL/Data_dependent_triangulation/internal/Concurrency.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

/// Calls `f(i)` for every i in [0, n), in parallel under `CGAL::Parallel_tag`. The calls must
/// write disjoint data.
template <class ConcurrencyTag, class F> void meshless_for_each_point(std::size_t n, const F& f) {
  for_each_index<ConcurrencyTag>(0, n, f, 512);
}

/// Lists of point indices in compressed rows: list i is items[offsets[i] .. offsets[i+1]).
struct Meshless_index_lists {
  std::vector<std::size_t> offsets{0};
  std::vector<std::size_t> items;

  std::size_t size() const { return offsets.size() - 1; }
  std::size_t size(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  const std::size_t* begin(std::size_t i) const { return items.data() + offsets[i]; }
  const std::size_t* end(std::size_t i) const { return items.data() + offsets[i + 1]; }
  std::vector<std::size_t> list(std::size_t i) const { return {begin(i), end(i)}; }
};

/// The kd-tree of `meshless_parameterize()` over point indices, with its two queries.
class Meshless_point_search {
  typedef Meshless_kernel::Point_3 Point_3;
  typedef CGAL::Pointer_property_map<Point_3>::const_type Index_map;
  typedef CGAL::Search_traits_3<Meshless_kernel> Base_traits;
  typedef CGAL::Search_traits_adapter<std::size_t, Index_map, Base_traits> Traits;
  typedef CGAL::Distance_adapter<std::size_t, Index_map, CGAL::Euclidean_distance<Base_traits>>
      Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance> Search;

public:
  explicit Meshless_point_search(const std::vector<Point_3>& points)
      : points_(points), index_map_(CGAL::make_property_map(points)), ids_(indices(points.size())),
        tree_(ids_.begin(), ids_.end(), typename Search::Splitter(), Traits(index_map_)) {
    tree_.build();
  }
  Meshless_point_search(const Meshless_point_search&) = delete;
  Meshless_point_search& operator=(const Meshless_point_search&) = delete;

  /// The `count` nearest other points of point i, sorted by (distance, index): deterministic.
  /// Safe to call concurrently (the tree is built in the constructor).
  void nearest(std::size_t i, std::size_t count, std::vector<std::size_t>& out) const {
    std::vector<std::pair<double, std::size_t>> sorted;
    Search search(tree_, points_[i], unsigned(count + 1), 0, true, Distance(index_map_));
    for (const auto& hit : search)
      if (hit.first != i)
        sorted.emplace_back(CGAL::squared_distance(points_[i], points_[hit.first]), hit.first);
    sort_into(sorted, count, out);
  }

  /// The other points within distance `radius` of point i (inclusive), sorted by (distance,
  /// index).
  void within(std::size_t i, double radius, std::vector<std::size_t>& out) const {
    std::vector<std::size_t> found;
    CGAL::Fuzzy_sphere<Traits> ball(points_[i], radius, 0., Traits(index_map_));
    tree_.search(std::back_inserter(found), ball);
    std::vector<std::pair<double, std::size_t>> sorted;
    for (std::size_t j : found)
      if (j != i)
        sorted.emplace_back(CGAL::squared_distance(points_[i], points_[j]), j);
    sort_into(sorted, sorted.size(), out);
  }

private:
  static std::vector<std::size_t> indices(std::size_t n) {
    std::vector<std::size_t> ids(n);
    for (std::size_t i = 0; i < n; ++i)
      ids[i] = i;
    return ids;
  }

  static void sort_into(std::vector<std::pair<double, std::size_t>>& sorted, std::size_t count,
                        std::vector<std::size_t>& out) {
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() > count)
      sorted.resize(count);
    out.clear();
    for (const auto& e : sorted)
      out.push_back(e.second);
  }

  const std::vector<Point_3>& points_;
  Index_map index_map_;
  std::vector<std::size_t> ids_;
  typename Search::Tree tree_;
};

/// The neighbours N_i of every point: its k nearest (every list has k entries), or the points
/// within `radius` if it is positive.
template <class ConcurrencyTag>
Meshless_index_lists meshless_neighbours(const Meshless_point_search& search, std::size_t n,
                                         std::size_t k, double radius) {
  Meshless_index_lists lists;
  if (radius > 0) {
    // Lists of unknown sizes: gathered per point, then packed.
    std::vector<std::vector<std::size_t>> found(n);
    meshless_for_each_point<ConcurrencyTag>(n, [&](std::size_t i) {
      search.within(i, radius, found[i]);
      found[i].shrink_to_fit();
    });
    lists.offsets.resize(n + 1);
    for (std::size_t i = 0; i < n; ++i)
      lists.offsets[i + 1] = lists.offsets[i] + found[i].size();
    lists.items.reserve(lists.offsets[n]);
    for (std::vector<std::size_t>& f : found) {
      lists.items.insert(lists.items.end(), f.begin(), f.end());
      std::vector<std::size_t>().swap(f);
    }
    return lists;
  }
  lists.offsets.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    lists.offsets[i] = i * k;
  lists.items.resize(n * k);
  meshless_for_each_point<ConcurrencyTag>(n, [&](std::size_t i) {
    std::vector<std::size_t> nearest;
    search.nearest(i, k, nearest);
    std::copy(nearest.begin(), nearest.end(), lists.items.begin() + std::ptrdiff_t(i * k));
  });
  return lists;
}

/// Which weights the rings carry: none (distance weights on N_i), Floater's shape-preserving or
/// mean value weights.
enum class Meshless_ring_weights { none, shape_preserving, mean_value };

/// The weights of the origin on a closed ring, if they are all finite and positive.
inline bool finite_positive_ring_weights(Meshless_ring_weights kind,
                                         const std::vector<std::array<double, 2>>& coordinates,
                                         std::vector<double>& weights) {
  bool ok = kind == Meshless_ring_weights::shape_preserving
                ? shape_preserving_weights(coordinates, weights)
                : mean_value_weights(coordinates, weights);
  for (double x : weights)
    ok = ok && std::isfinite(x) && x > 0;
  return ok;
}

/// The local rings of all points (see `compute_local_ring()`) in flat storage: the ring points
/// and, where `has_weights`, their ring weights; no per-point coordinates are kept.
struct Meshless_rings {
  Meshless_index_lists points;
  std::vector<double> weights; // parallel to points.items
  std::vector<Meshless_kernel::Vector_3> normals;
  std::vector<char> closed, has_weights;
};

/// Computes the ring (and ring weights) of every point from its neighbours, in parallel under
/// `CGAL::Parallel_tag`. Returns the smallest index whose neighbours are collinear in its plane
/// (no ring), or n if there is none.
template <class ConcurrencyTag>
std::size_t meshless_rings(const std::vector<Meshless_kernel::Point_3>& p,
                           const Meshless_index_lists& neighbours, Meshless_ring_weights kind,
                           Meshless_rings& rings) {
  const std::size_t n = neighbours.size();
  // A ring is a subset of the neighbours: fill with their offsets, then close the gaps.
  rings.points.offsets = neighbours.offsets;
  rings.points.items.assign(neighbours.items.size(), 0);
  rings.weights.assign(kind == Meshless_ring_weights::none ? 0 : neighbours.items.size(), 0.);
  rings.normals.assign(n, Meshless_kernel::Vector_3(0., 0., 1.));
  rings.closed.assign(n, 0);
  rings.has_weights.assign(n, 0);
  std::vector<std::size_t> size(n, 0);
  std::vector<char> degenerate(n, 0);
  meshless_for_each_point<ConcurrencyTag>(n, [&](std::size_t i) {
    Meshless_local_ring r;
    if (!compute_local_ring(p, i, neighbours.begin(i), neighbours.end(i), r)) {
      degenerate[i] = 1;
      return;
    }
    size[i] = r.ring.size();
    std::copy(r.ring.begin(), r.ring.end(),
              rings.points.items.begin() + std::ptrdiff_t(neighbours.offsets[i]));
    rings.normals[i] = r.normal;
    rings.closed[i] = r.closed;
    std::vector<double> w;
    if (kind != Meshless_ring_weights::none && r.closed &&
        finite_positive_ring_weights(kind, r.ring_coordinates, w)) {
      rings.has_weights[i] = 1;
      std::copy(w.begin(), w.end(), rings.weights.begin() + std::ptrdiff_t(neighbours.offsets[i]));
    }
  });
  const std::size_t first_degenerate =
      std::size_t(std::find(degenerate.begin(), degenerate.end(), 1) - degenerate.begin());
  std::size_t write = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t read = rings.points.offsets[i];
    rings.points.offsets[i] = write;
    for (std::size_t a = 0; a < size[i]; ++a, ++write) {
      rings.points.items[write] = rings.points.items[read + a];
      if (!rings.weights.empty())
        rings.weights[write] = rings.weights[read + a];
    }
  }
  rings.points.offsets[n] = write;
  rings.points.items.resize(write);
  rings.points.items.shrink_to_fit();
  if (!rings.weights.empty()) {
    rings.weights.resize(write);
    rings.weights.shrink_to_fit();
  }
  return first_degenerate;
}

/// The symmetrized graph of the neighbourhoods: j is adjacent to i iff j in N_i or i in N_j;
/// each list sorted, without repetitions.
inline Meshless_index_lists symmetrized(const Meshless_index_lists& neighbours) {
  const std::size_t n = neighbours.size();
  std::vector<std::size_t> count(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    count[i] += neighbours.size(i);
    for (const std::size_t* j = neighbours.begin(i); j != neighbours.end(i); ++j)
      ++count[*j];
  }
  Meshless_index_lists graph;
  graph.offsets.resize(n + 1);
  for (std::size_t i = 0; i < n; ++i)
    graph.offsets[i + 1] = graph.offsets[i] + count[i];
  graph.items.resize(graph.offsets[n]);
  std::vector<std::size_t> fill(graph.offsets.begin(), graph.offsets.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (const std::size_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
      graph.items[fill[i]++] = *j;
      graph.items[fill[*j]++] = i;
    }
  // Sort and drop repetitions in place, then close the gaps.
  std::size_t write = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto first = graph.items.begin() + std::ptrdiff_t(graph.offsets[i]);
    auto last = graph.items.begin() + std::ptrdiff_t(graph.offsets[i + 1]);
    std::sort(first, last);
    last = std::unique(first, last);
    graph.offsets[i] = write;
    for (auto it = first; it != last; ++it)
      graph.items[write++] = *it;
  }
  graph.offsets[n] = write;
  graph.items.resize(write);
  graph.items.shrink_to_fit();
  return graph;
}

/// The number of points reached from point 0 in `graph`; `first_unreached` receives the smallest
/// index not reached (n if all are).
inline std::size_t reached_from_first_point(const Meshless_index_lists& graph,
                                            std::size_t& first_unreached) {
  const std::size_t n = graph.size();
  std::vector<char> reached(n, 0);
  std::vector<std::size_t> stack{0};
  reached[0] = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j)
      if (!reached[*j]) {
        reached[*j] = 1;
        ++count;
        stack.push_back(*j);
      }
  }
  first_unreached = 0;
  while (first_unreached < n && reached[first_unreached])
    ++first_unreached;
  return count;
}

/// Appends the normalised distance weights d^-q of point i on its neighbours [first, last)
/// (sorted by distance) to a row.
inline void append_distance_weights(const std::vector<Meshless_kernel::Point_3>& p, std::size_t i,
                                    const std::size_t* first, const std::size_t* last, double q,
                                    std::vector<std::size_t>& row_points,
                                    std::vector<double>& row_weights) {
  // Distances relative to the nearest neighbour: the normalised weights are the same, and d^-q
  // cannot overflow for tiny clouds.
  const double nearest_distance = std::sqrt(CGAL::squared_distance(p[i], p[*first]));
  const std::size_t begin = row_weights.size();
  double sum = 0;
  for (const std::size_t* j = first; j != last; ++j) {
    const double d = std::sqrt(CGAL::squared_distance(p[i], p[*j]));
    const double wij = q == 0 ? 1. : std::pow(d / nearest_distance, -q);
    row_points.push_back(*j);
    row_weights.push_back(wij);
    sum += wij;
  }
  for (std::size_t a = begin; a < row_weights.size(); ++a)
    row_weights[a] /= sum;
}

/// The smallest index of a point that does not reach the boundary `loop` through positive row
/// weights (i reaches j if row i has j with a positive weight), or n if every point does.
inline std::size_t first_point_not_reaching(const Meshless_index_lists& rows,
                                            const std::vector<double>& weights,
                                            const std::vector<std::size_t>& loop) {
  const std::size_t n = rows.size();
  Meshless_index_lists reverse; // reverse.list(j): the rows with a positive weight on j
  reverse.offsets.assign(n + 1, 0);
  for (std::size_t e = 0; e < rows.items.size(); ++e)
    if (weights[e] > 0)
      ++reverse.offsets[rows.items[e] + 1];
  for (std::size_t j = 0; j < n; ++j)
    reverse.offsets[j + 1] += reverse.offsets[j];
  reverse.items.resize(reverse.offsets[n]);
  std::vector<std::size_t> fill(reverse.offsets.begin(), reverse.offsets.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t e = rows.offsets[i]; e < rows.offsets[i + 1]; ++e)
      if (weights[e] > 0)
        reverse.items[fill[rows.items[e]]++] = i;
  std::vector<char> reached(n, 0);
  for (std::size_t j : loop)
    reached[j] = 1;
  std::vector<std::size_t> stack(loop);
  while (!stack.empty()) {
    const std::size_t j = stack.back();
    stack.pop_back();
    for (const std::size_t* i = reverse.begin(j); i != reverse.end(j); ++i)
      if (!reached[*i]) {
        reached[*i] = 1;
        stack.push_back(*i);
      }
  }
  return std::size_t(std::find(reached.begin(), reached.end(), 0) - reached.begin());
}

/// Signs s_i = +-1 that orient the `normals` consistently: propagated from point 0 (s_0 = 1) along
/// Prim's maximum spanning tree of |n_i . n_j| over `graph`, s_j = s_i sign(n_i . n_j) for the
/// tree edge (i, j). Candidate edges are ordered by (|n_i . n_j|, i, j), largest first. An
/// indexed heap keeps the best candidate of each point outside the tree (O(n) memory; a heap of
/// all candidate edges would hold one entry per graph edge).
inline std::vector<int>
propagated_normal_signs(const Meshless_index_lists& graph,
                        const std::vector<Meshless_kernel::Vector_3>& normals) {
  const std::size_t n = graph.size();
  std::vector<int> sign(n, 0);
  struct Candidate {
    double weight = -1;
    std::size_t from = 0;
  };
  std::vector<Candidate> best(n);
  std::vector<std::size_t> heap, position(n, meshless_no_index);
  auto before = [&](std::size_t a, std::size_t b) { // a has a lower priority than b
    if (best[a].weight != best[b].weight)
      return best[a].weight < best[b].weight;
    if (best[a].from != best[b].from)
      return best[a].from < best[b].from;
    return a < b;
  };
  auto place = [&](std::size_t slot, std::size_t j) {
    heap[slot] = j;
    position[j] = slot;
  };
  auto sift_up = [&](std::size_t slot) {
    const std::size_t j = heap[slot];
    while (slot > 0 && before(heap[(slot - 1) / 2], j)) {
      place(slot, heap[(slot - 1) / 2]);
      slot = (slot - 1) / 2;
    }
    place(slot, j);
  };
  auto sift_down = [&](std::size_t slot) {
    const std::size_t j = heap[slot];
    for (;;) {
      std::size_t child = 2 * slot + 1;
      if (child >= heap.size())
        break;
      if (child + 1 < heap.size() && before(heap[child], heap[child + 1]))
        ++child;
      if (!before(j, heap[child]))
        break;
      place(slot, heap[child]);
      slot = child;
    }
    place(slot, j);
  };
  auto relax_from = [&](std::size_t i) {
    for (const std::size_t* j = graph.begin(i); j != graph.end(i); ++j) {
      if (sign[*j] != 0)
        continue;
      const Candidate c{std::abs(normals[i] * normals[*j]), i};
      const Candidate& old = best[*j];
      if (position[*j] != meshless_no_index &&
          (c.weight < old.weight || (c.weight == old.weight && c.from < old.from)))
        continue;
      best[*j] = c;
      if (position[*j] == meshless_no_index) {
        heap.push_back(*j);
        position[*j] = heap.size() - 1;
      }
      sift_up(position[*j]);
    }
  };
  sign[0] = 1;
  relax_from(0);
  while (!heap.empty()) {
    const std::size_t j = heap.front();
    position[j] = meshless_no_index;
    if (heap.size() > 1) {
      place(0, heap.back());
      heap.pop_back();
      sift_down(0);
    } else {
      heap.pop_back();
    }
    const std::size_t i = best[j].from;
    sign[j] = normals[i] * normals[j] >= 0 ? sign[i] : -sign[i];
    relax_from(j);
  }
  return sign;
}

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_MESHLESS_NEIGHBOURHOODS_H
