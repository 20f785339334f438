// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The exact "can this edge be swapped?" predicates of the flippers, for every kernel: a kernel with
// exact predicates (Epick, Epeck, an exact field) answers itself; a plain floating-point kernel
// (Simple_cartesian<double>) is answered by Epick's filtered predicates on its coordinates, which
// are exactly its doubles.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SWAP_VALIDITY_PREDICATES_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SWAP_VALIDITY_PREDICATES_H

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Data_dependent_triangulation/internal/Compare_swap_energy_impl.h>
#include <CGAL/Data_dependent_triangulation/internal/Filtered_decision.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_23/internal/Has_boolean_tags.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <type_traits>

namespace CGAL {
namespace Data_dependent_triangulation {
namespace internal {

template <class K>
struct Has_exact_predicates
    : std::integral_constant<bool,
                             CGAL::internal::Has_filtered_predicates<K>::value ||
                                 Algebraic_structure_traits<typename K::FT>::Is_exact::value> {};

// The planar coordinates of a triangulation point: a Point_2 itself, or x and y of a Point_3 (the
// projection traits `Projection_traits_xy_3`).
template <class P> double planar_x(const P& p) { return to_double(p.x()); }
template <class P> double planar_y(const P& p) { return to_double(p.y()); }

// Exact orientation of three points of a planar triangulation whose traits are `Gt`.
template <class Gt, class Point = typename Gt::Point_2,
          bool exact = Has_exact_predicates<typename Kernel_traits<Point>::Kernel>::value>
class Exact_orientation_2 {
public:
  explicit Exact_orientation_2(const Gt& gt) : orientation_(gt.orientation_2_object()) {}
  Orientation operator()(const Point& p, const Point& q, const Point& r) const {
    return orientation_(p, q, r);
  }

private:
  typename Gt::Orientation_2 orientation_;
};

template <class Gt, class Point> class Exact_orientation_2<Gt, Point, false> {
  typedef Exact_predicates_inexact_constructions_kernel Epick;

public:
  explicit Exact_orientation_2(const Gt&) {}
  Orientation operator()(const Point& p, const Point& q, const Point& r) const {
    return Epick::Orientation_2()(convert(p), convert(q), convert(r));
  }

private:
  static Epick::Point_2 convert(const Point& p) { return Epick::Point_2(planar_x(p), planar_y(p)); }
};

// Exact in-circle test of four points of a planar triangulation whose traits are `Gt`.
template <class Gt, class Point = typename Gt::Point_2,
          bool exact = Has_exact_predicates<typename Kernel_traits<Point>::Kernel>::value>
class Exact_side_of_oriented_circle_2 {
public:
  explicit Exact_side_of_oriented_circle_2(const Gt& gt = Gt())
      : side_(gt.side_of_oriented_circle_2_object()) {}
  Oriented_side operator()(const Point& p, const Point& q, const Point& r, const Point& s) const {
    return side_(p, q, r, s);
  }

private:
  typename Gt::Side_of_oriented_circle_2 side_;
};

template <class Gt, class Point> class Exact_side_of_oriented_circle_2<Gt, Point, false> {
  typedef Exact_predicates_inexact_constructions_kernel Epick;

public:
  explicit Exact_side_of_oriented_circle_2(const Gt& = Gt()) {}
  Oriented_side operator()(const Point& p, const Point& q, const Point& r, const Point& s) const {
    return Epick::Side_of_oriented_circle_2()(convert(p), convert(q), convert(r), convert(s));
  }

private:
  static Epick::Point_2 convert(const Point& p) { return Epick::Point_2(planar_x(p), planar_y(p)); }
};

// Exact collinearity of three points in R^3 of kernel K.
template <class K, bool exact = Has_exact_predicates<K>::value> struct Exact_collinear_3 {
  bool operator()(const typename K::Point_3& p, const typename K::Point_3& q,
                  const typename K::Point_3& r) const {
    return typename K::Collinear_3()(p, q, r);
  }
};

template <class K> struct Exact_collinear_3<K, false> {
  typedef Exact_predicates_inexact_constructions_kernel Epick;
  bool operator()(const typename K::Point_3& p, const typename K::Point_3& q,
                  const typename K::Point_3& r) const {
    return Epick::Collinear_3()(convert(p), convert(q), convert(r));
  }
  static Epick::Point_3 convert(const typename K::Point_3& p) {
    return Epick::Point_3(to_double(p.x()), to_double(p.y()), to_double(p.z()));
  }
};

// Whether q lies strictly between p and r on their line (exact; through Epick's filtered
// predicates for a kernel whose predicates are not exact).
template <class K, bool exact = Has_exact_predicates<K>::value> struct Exact_strictly_between_3 {
  bool operator()(const typename K::Point_3& p, const typename K::Point_3& q,
                  const typename K::Point_3& r) const {
    return typename K::Collinear_3()(p, q, r) &&
           typename K::Collinear_are_strictly_ordered_along_line_3()(p, q, r);
  }
};

template <class K> struct Exact_strictly_between_3<K, false> {
  typedef Exact_predicates_inexact_constructions_kernel Epick;
  bool operator()(const typename K::Point_3& p, const typename K::Point_3& q,
                  const typename K::Point_3& r) const {
    return Exact_strictly_between_3<Epick>()(Exact_collinear_3<K>::convert(p),
                                             Exact_collinear_3<K>::convert(q),
                                             Exact_collinear_3<K>::convert(r));
  }
};

// Polynomial sign tests of the mesh flipper (no division, no square root), written once for an
// interval and an exact rational kernel and evaluated by `filtered_test` below.
template <class K> struct Mesh_swap_tests_impl {
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;
  typedef typename Same_uncertainty_nt<bool, FT>::type result_type;

  static Vector_3 normal(const Point_3& p, const Point_3& q, const Point_3& r) {
    return CGAL::cross_product(q - p, r - p);
  }

  // Conjunction and disjunction that evaluate both sides: with interval arithmetic result_type is
  // Uncertain<bool>, whose & and | keep the uncertainty (CGAL's convention); through these
  // functions the plain-bool instantiation does not trip Clang's -Wbitwise-instead-of-logical.
  static result_type both(result_type p, result_type q) { return p & q; }
  static result_type either(result_type p, result_type q) { return p | q; }

  // u . v >= c |u| |v|, decided by squaring with the signs taken apart.
  static result_type angle_within(const Vector_3& u, const Vector_3& v, const FT& c) {
    const FT uv = u * v;
    const FT right_squared = c * c * (u * u) * (v * v);
    if (c >= FT(0)) // then u . v must be non-negative and (u . v)^2 >= c^2 |u|^2 |v|^2
      return both(uv >= FT(0), uv * uv >= right_squared);
    // c < 0: holds if u . v >= 0, otherwise iff (u . v)^2 <= c^2 |u|^2 |v|^2
    return either(uv >= FT(0), uv * uv <= right_squared);
  }

  // The swap of a-b in (a, b, c), (b, a, d) keeps the orientation of the old pair: each new
  // normal, of (a, d, c) and of (b, c, d), has a positive dot product with each old normal.
  struct Keeps_orientation {
    result_type operator()(const Point_3& a, const Point_3& b, const Point_3& c,
                           const Point_3& d) const {
      const Vector_3 n0 = normal(a, b, c), n1 = normal(b, a, d);
      const Vector_3 n2 = normal(a, d, c), n3 = normal(b, c, d);
      return both(both(n2 * n0 > FT(0), n2 * n1 > FT(0)), both(n3 * n0 > FT(0), n3 * n1 > FT(0)));
    }
  };

  // The swap of a-b in the ear (a, b, c) (c on the border with its edges to a and b, so the ear
  // has no other neighbour) and (b, a, d) agrees with the face across, whatever the ear's own
  // normal: the new normals, of (a, d, c) and of (b, c, d), have positive dot products with the
  // normal of (b, a, d) and with each other. (A sliver ear folded onto its neighbour fails
  // `Keeps_orientation`, although the swap removes the fold.)
  struct Ear_swap_keeps_neighbour_orientation {
    result_type operator()(const Point_3& a, const Point_3& b, const Point_3& c,
                           const Point_3& d) const {
      const Vector_3 n1 = normal(b, a, d), n2 = normal(a, d, c), n3 = normal(b, c, d);
      return both(both(n2 * n1 > FT(0), n3 * n1 > FT(0)), n2 * n3 > FT(0));
    }
  };

  // The normals of (p, q, r) and (s, t, u) make an angle whose cosine is at least `cosine`.
  struct Normal_angle_within {
    result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s,
                           const Point_3& t, const Point_3& u, const FT& cosine) const {
      return angle_within(normal(p, q, r), normal(s, t, u), cosine);
    }
  };
};

// Evaluates `Mesh_swap_tests_impl<.>::Test` for points of kernel K (and trailing doubles, passed as
// numbers of the stage's kernel): intervals, then exact rationals (filtered_decision()).
template <class K, template <class> class Test> struct Filtered_mesh_test {
  typedef Swap_energy_stages<K> Stages;
  template <class... Args> bool operator()(const Args&... args) const {
    typedef typename Stages::Approximate_kernel AK;
    typedef typename Stages::Exact_kernel EK;
    return filtered_decision(
        [&] { return Test<AK>()(stage_argument<AK, typename Stages::To_approximate>(args)...); },
        [&] { return Test<EK>()(stage_argument<EK, typename Stages::To_exact>(args)...); });
  }

private:
  template <class SK, class Converter, class T> static auto stage_argument(const T& t) {
    if constexpr (std::is_same<T, double>::value)
      return typename SK::FT(t);
    else
      return Converter()(t);
  }
};

template <class K> struct Keeps_orientation_test {
  typedef typename Mesh_swap_tests_impl<K>::Keeps_orientation type;
};
template <class K> using Keeps_orientation = typename Keeps_orientation_test<K>::type;
template <class K> struct Ear_swap_test {
  typedef typename Mesh_swap_tests_impl<K>::Ear_swap_keeps_neighbour_orientation type;
};
template <class K> using Ear_swap_keeps_neighbour_orientation = typename Ear_swap_test<K>::type;
template <class K> struct Normal_angle_within_test {
  typedef typename Mesh_swap_tests_impl<K>::Normal_angle_within type;
};
template <class K> using Normal_angle_within = typename Normal_angle_within_test<K>::type;

} // namespace internal
} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_INTERNAL_SWAP_VALIDITY_PREDICATES_H
