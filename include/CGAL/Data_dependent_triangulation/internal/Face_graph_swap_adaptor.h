// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The swap adaptor (see Swap_optimizer.h) of a triangle mesh given as a BGL FaceGraph in R^3.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FACE_GRAPH_SWAP_ADAPTOR_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FACE_GRAPH_SWAP_ADAPTOR_H

#include <CGAL/Data_dependent_triangulation/Swap_configuration.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_optimizer.h>
#include <CGAL/Data_dependent_triangulation/internal/Swap_validity_predicates.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

template <class Mesh, class Kernel, class VertexPointMap, class VertexIndexMap,
          class EdgeIsConstrainedMap>
class Face_graph_swap_adaptor {
  typedef boost::graph_traits<Mesh> GT;

public:
  typedef typename GT::halfedge_descriptor Edge;
  typedef typename GT::vertex_descriptor Vertex_handle;
  typedef typename Kernel::Point_3 Point;
  typedef Swap_configuration<Vertex_handle, Point> Configuration;

  Face_graph_swap_adaptor(Mesh& mesh, VertexPointMap vpm, VertexIndexMap vim,
                          EdgeIsConstrainedMap ecm, double maximum_normal_angle_degrees,
                          bool avoid_border_chords = false)
      : g_(mesh), vpm_(vpm), vim_(vim), ecm_(ecm), limit_angle_(maximum_normal_angle_degrees < 180),
        cos_limit_(std::cos(maximum_normal_angle_degrees * 3.14159265358979323846 / 180)) {
    // Swaps of interior edges never change which vertices are on the border: mark them once.
    if (avoid_border_chords) {
      on_border_.assign(num_vertices(g_), false);
      for (auto h : halfedges(g_))
        if (is_border(h, g_))
          on_border_[id(target(h, g_))] = true;
    }
  }

  std::size_t id(Vertex_handle v) const { return static_cast<std::size_t>(get(vim_, v)); }
  bool less(Vertex_handle u, Vertex_handle v) const { return id(u) < id(v); }

  template <class F> void for_each_edge(F f) const {
    for (auto e : edges(g_))
      f(halfedge(e, g_));
  }

  std::pair<Vertex_handle, Vertex_handle> endpoints(Edge h) const {
    return {source(h, g_), target(h, g_)};
  }

  bool find_edge(Vertex_handle a, Vertex_handle b, Edge& e) const {
    const auto h = halfedge(a, b, g_);
    e = h.first;
    return h.second;
  }

  bool find_edge(Vertex_handle a, Vertex_handle b, Vertex_handle c, Vertex_handle d,
                 Edge& e) const {
    const auto h = halfedge(a, b, g_);
    if (!h.second || is_border_edge(h.first, g_))
      return false;
    e = h.first;
    return third(e) == c && third(opposite(e, g_)) == d;
  }

  // The configuration of the edge seen from the halfedge whose source comes before its target
  // (less): the same for both halfedges, so that a criterion's answer, and its rounding, depend on
  // the edge only.
  Swap_status configuration(Edge h, Configuration& q, bool outer) const {
    if (is_border_edge(h, g_) || get(ecm_, edge(h, g_)))
      return Swap_status::not_a_candidate;
    if (less(target(h, g_), source(h, g_)))
      h = opposite(h, g_);
    const Edge o = opposite(h, g_);
    const Vertex_handle a = source(h, g_), b = target(h, g_), c = third(h), d = third(o);
    if (c == d || halfedge(c, d, g_).second)
      return Swap_status::invalid; // the new edge would duplicate one (or close a tetrahedron)
    if (!on_border_.empty() && on_border_[id(c)] && on_border_[id(d)] &&
        !(on_border_[id(a)] && on_border_[id(b)]))
      return Swap_status::invalid; // a new border chord
    q.vertices = {{a, b, c, d}};
    q.points = {{get(vpm_, a), get(vpm_, b), get(vpm_, c), get(vpm_, d)}};
    const auto& p = q.points;
    const Exact_collinear_3<Kernel> collinear;
    if (collinear(p[0], p[3], p[2]) || collinear(p[1], p[2], p[3]))
      return Swap_status::invalid;
    if (!Filtered_mesh_test<Kernel, Keeps_orientation>()(p[0], p[1], p[2], p[3]))
      return Swap_status::invalid;
    if (outer || limit_angle_) {
      set_outer(q, Configuration::CA, prev(h, g_));
      set_outer(q, Configuration::BC, next(h, g_));
      set_outer(q, Configuration::AD, next(o, g_));
      set_outer(q, Configuration::DB, prev(o, g_));
    }
    if (limit_angle_ && !within_angle_limit(q))
      return Swap_status::invalid;
    if (collinear(p[0], p[1], p[2]) || collinear(p[1], p[0], p[3]))
      return Swap_status::repair;
    return Swap_status::valid;
  }

  Edge flip(Edge h) {
    Euler::flip_edge(h, g_); // h now runs from c to d
    return h;
  }

  template <class F> void for_each_edge_near(Edge h, Locality locality, F f) const {
    if (locality == Locality::vertex_rings) {
      // Every edge incident to a vertex of the new faces, and every edge opposite to one.
      for (Vertex_handle v : {source(h, g_), target(h, g_), third(h), third(opposite(h, g_))})
        for (Edge around : halfedges_around_target(v, g_)) {
          f(around);
          if (!is_border(around, g_))
            f(prev(around, g_));
        }
      return;
    }
    for (Edge side :
         {next(h, g_), prev(h, g_), next(opposite(h, g_), g_), prev(opposite(h, g_), g_)}) {
      f(side);
      if (locality == Locality::outer_faces && !is_border(opposite(side, g_), g_)) {
        f(next(opposite(side, g_), g_));
        f(prev(opposite(side, g_), g_));
      }
    }
  }

private:
  Vertex_handle third(Edge h) const { return target(next(h, g_), g_); }

  // Sharp features: the old diagonal, the new one and the four sides with their new faces all
  // bend by at most the limit, so that no edge bending more than the limit is removed or made.
  bool within_angle_limit(const Configuration& q) const {
    const Filtered_mesh_test<Kernel, Normal_angle_within> within;
    const auto &a = q.points[0], &b = q.points[1], &c = q.points[2], &d = q.points[3];
    const auto& o = q.outer_points;
    if (!within(a, b, c, b, a, d, cos_limit_) || !within(a, d, c, b, c, d, cos_limit_))
      return false;
    return (!q.has_outer[Configuration::CA] || within(a, d, c, a, c, o[0], cos_limit_)) &&
           (!q.has_outer[Configuration::BC] || within(b, c, d, c, b, o[1], cos_limit_)) &&
           (!q.has_outer[Configuration::AD] || within(a, d, c, d, a, o[2], cos_limit_)) &&
           (!q.has_outer[Configuration::DB] || within(b, c, d, b, d, o[3], cos_limit_));
  }

  void set_outer(Configuration& q, int slot, Edge side) const {
    const Edge across = opposite(side, g_);
    q.has_outer[slot] = !is_border(across, g_);
    if (q.has_outer[slot]) {
      q.outer_vertices[slot] = third(across);
      q.outer_points[slot] = get(vpm_, q.outer_vertices[slot]);
    }
  }

  Mesh& g_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  EdgeIsConstrainedMap ecm_;
  bool limit_angle_;
  double cos_limit_;
  std::vector<bool> on_border_; // by vertex index; empty unless border chords are avoided
};

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_FACE_GRAPH_SWAP_ADAPTOR_H
