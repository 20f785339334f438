// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Parameterization of a disk-topology triangle mesh (Hormann, "From scattered samples to smooth
// surfaces", section 2) through CGAL's Surface_mesh_parameterization package, with a topology
// check before the solve (those methods assume a disk), a normalisation of the result to the unit
// square and distortion measures.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERIZE_DISK_MESH_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERIZE_DISK_MESH_H

#ifndef CGAL_EIGEN3_ENABLED
#error                                                                                             \
    "parameterize_disk_mesh.h needs Eigen: link CGAL::Eigen3_support (defines CGAL_EIGEN3_ENABLED)"
#endif

#include <CGAL/Data_dependent_triangulation/Choice_names.h>
#include <CGAL/Data_dependent_triangulation/internal/Mesh_parameterization_helpers.h>
#include <CGAL/Data_dependent_triangulation/internal/Nested_dissection_lu.h>
#include <CGAL/Data_dependent_triangulation/internal/Square_border_corners.h>
#include <CGAL/Data_dependent_triangulation/parameters.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Iterative_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// The parameterization methods of CGAL's `Surface_mesh_parameterization` package that
/// `parameterize_disk_mesh()` offers. The first five and the last fix the border on a convex curve
/// (`Parameter_domain_border`); `lscm` and `arap` pin two border vertices and leave the rest free.
enum class Mesh_parameterization_method {
  /// Tutte's barycentric mapping (uniform weights): one-to-one (Tutte, Floater).
  tutte_barycentric,
  /// Floater's mean value coordinates: positive weights, one-to-one, reproduces planar meshes.
  mean_value,
  /// Discrete conformal map (cotangent, harmonic weights): may fold with obtuse angles.
  discrete_conformal,
  /// Discrete authalic map (Desbrun et al.): may fold.
  discrete_authalic,
  /// Least squares conformal maps (Lévy et al.), two pinned vertices, free border.
  lscm,
  /// As-rigid-as-possible (Liu et al.), CGAL's default lambda 1000, free border.
  arap,
  /// Iterative authalic parameterization (Jain et al.), fixed border.
  iterative_authalic
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// The names of the `Mesh_parameterization_method` choices, the default first (see `Choice_name`).
inline const std::array<Choice_name<Mesh_parameterization_method>, 7>&
choice_names(Mesh_parameterization_method) {
  static const std::array<Choice_name<Mesh_parameterization_method>, 7> names{
      {{"mean-value", Mesh_parameterization_method::mean_value},
       {"tutte", Mesh_parameterization_method::tutte_barycentric},
       {"conformal", Mesh_parameterization_method::discrete_conformal},
       {"authalic", Mesh_parameterization_method::discrete_authalic},
       {"iterative-authalic", Mesh_parameterization_method::iterative_authalic},
       {"lscm", Mesh_parameterization_method::lscm},
       {"arap", Mesh_parameterization_method::arap}}};
  return names;
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// Outcome of `parameterize_disk_mesh()`.
enum class Mesh_parameterization_status {
  /// The uv map is written and no triangle is flipped.
  success,
  /// A face has more or fewer than three vertices.
  not_a_triangle_mesh,
  /// The mesh has no face.
  empty_mesh,
  /// Not one component with one border cycle and Euler characteristic 1 (the counts are in the
  /// message).
  not_a_topological_disk,
  /// CGAL's parameterizer returned an error (its `Error_code` text is in the message).
  solver_failed,
  /// The uv map is written but some uv triangles are flipped or degenerate (their number is in
  /// the distortion and in the message).
  flipped_triangles
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// A short English description of a status.
inline const char* status_message(Mesh_parameterization_status status) {
  switch (status) {
  case Mesh_parameterization_status::success:
    return "success";
  case Mesh_parameterization_status::not_a_triangle_mesh:
    return "the mesh has a face that is not a triangle";
  case Mesh_parameterization_status::empty_mesh:
    return "the mesh has no face";
  case Mesh_parameterization_status::not_a_topological_disk:
    return "the mesh is not a topological disk";
  case Mesh_parameterization_status::solver_failed:
    return "the parameterizer failed";
  case Mesh_parameterization_status::flipped_triangles:
    return "the parameterization has flipped or degenerate triangles";
  }
  return "unknown status";
}

/// \ingroup PkgDataDependentTriangulationPipeline
/// Distortion of a parameterization, computed in double by
/// `compute_mesh_parameterization_distortion()`. A triangle that is degenerate in 3D or in uv
/// makes the area distortion and the stretch infinite.
struct Mesh_parameterization_distortion {
  /// Mean over all triangle corners of |angle in uv - angle in 3D|, in degrees.
  double mean_angle_distortion_deg = 0;
  /// Maximum over all triangle corners of |angle in uv - angle in 3D|, in degrees.
  double max_angle_distortion_deg = 0;
  /// Mean (unweighted, over triangles) of |log((a_uv / a_3d) (A_3d / A_uv))|, a_ the triangle
  /// areas and A_ the total areas: 0 for a uniform scaling.
  double mean_area_distortion = 0;
  /// Maximum over the triangles of |log((a_uv / a_3d) (A_3d / A_uv))|.
  double max_area_distortion = 0;
  /// Sander et al.'s L2 stretch of the map uv -> 3D, normalised by sqrt(A_uv / A_3d): 1 for a
  /// similarity, larger otherwise. (CGAL's undocumented `compute_L2_stretch()` measures vertex
  /// area ratios instead, so it is not used.)
  double l2_stretch = 1;
  /// Triangles whose uv orientation (exact sign) is not that of the total signed uv area,
  /// degenerate uv triangles included.
  std::size_t flipped_triangles = 0;
};

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `parameterize_disk_mesh()` did.
struct Mesh_parameterization_result {
  /// `success` or what went wrong.
  Mesh_parameterization_status status = Mesh_parameterization_status::success;
  /// Why it failed (topology counts, CGAL's error text), empty on success.
  std::string message;
  /// Distortion of the uv map written (only when a uv map was written: `success` or
  /// `flipped_triangles`).
  Mesh_parameterization_distortion distortion;
  /// Fixed-border methods on the square: the border chords (interior edges between two border
  /// vertices) that CGAL's corners put on one side of the square, making their triangles
  /// degenerate unless the corners move (see `parameterize_disk_mesh()`); 0 otherwise.
  std::size_t chords_on_one_side = 0;
  /// Whether the corners were moved so that no chord is on one side.
  bool corners_moved = false;
};

namespace internal_np {
struct separate_border_chords_t {};
} // namespace internal_np

namespace parameters {
/// \ingroup PkgDataDependentTriangulationPipeline
/// Named parameter of `parameterize_disk_mesh()`: when `true` (default `false`), the corners of the
/// square border move when CGAL's would put both ends of a border chord on one side (see there).
/// `separate_border_chords(b, more)` puts it in front of the parameter chain `more`.
CGAL_DDT_PACKAGE_PARAMETER(separate_border_chords, bool)
} // namespace parameters

namespace internal {

/// Serialises CGAL 5.5's iterative authalic parameterizer, which writes last_solve.off into the
/// current directory.
inline std::mutex& iterative_authalic_debug_file_mutex() {
  static std::mutex mutex;
  return mutex;
}

template <class TriangleMesh, class UVMap, class VertexPointMap>
Mesh_parameterization_distortion parameterization_distortion(const TriangleMesh& mesh, UVMap uv,
                                                             VertexPointMap vpm) {
  Mesh_parameterization_distortion d;
  const double infinity = std::numeric_limits<double>::infinity();
  struct Face_data {
    double area_3d, area_uv, stretch_squared; // stretch: (|S_s|^2 + |S_t|^2) / 2
  };
  std::vector<Face_data> data;
  double total_signed_uv = 0, total_3d = 0, total_uv = 0;
  std::size_t corners = 0;
  double angle_sum = 0;
  std::vector<CGAL::Orientation> orientations;
  for (auto f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    const auto v0 = source(h, mesh), v1 = target(h, mesh), v2 = target(next(h, mesh), mesh);
    const Point3d q[3] = {to_point3(get(vpm, v0)), to_point3(get(vpm, v1)),
                          to_point3(get(vpm, v2))};
    const Point3d t[3] = {to_point3_2d(get(uv, v0)), to_point3_2d(get(uv, v1)),
                          to_point3_2d(get(uv, v2))};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const double a3 = angle3(q[j] - q[i], q[k] - q[i]);
      const double a2 = angle3(t[j] - t[i], t[k] - t[i]);
      const double e = std::abs(a2 - a3) * 180.0 / CGAL_PI;
      angle_sum += e;
      d.max_angle_distortion_deg = (std::max)(d.max_angle_distortion_deg, e);
      ++corners;
    }
    const double area_3d = 0.5 * length3(CGAL::cross_product(q[1] - q[0], q[2] - q[0]));
    const double signed_uv = signed_area_2(get(uv, v0), get(uv, v1), get(uv, v2));
    // Sander et al.: partial derivatives of the linear map uv -> 3D on the triangle.
    double stretch_squared = infinity;
    if (signed_uv != 0) {
      Vector3d ss = CGAL::NULL_VECTOR, st = CGAL::NULL_VECTOR;
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        ss = ss + (t[j].y() - t[k].y()) * (q[i] - CGAL::ORIGIN);
        st = st + (t[k].x() - t[j].x()) * (q[i] - CGAL::ORIGIN);
      }
      const double s = 1 / (2 * signed_uv);
      stretch_squared = 0.5 * (ss.squared_length() + st.squared_length()) * s * s;
    }
    data.push_back({area_3d, std::abs(signed_uv), stretch_squared});
    orientations.push_back(uv_orientation(get(uv, v0), get(uv, v1), get(uv, v2)));
    total_signed_uv += signed_uv;
    total_3d += area_3d;
    total_uv += std::abs(signed_uv);
  }
  if (data.empty())
    return d;
  d.mean_angle_distortion_deg = angle_sum / double(corners);
  const CGAL::Orientation majority = total_signed_uv < 0 ? CGAL::NEGATIVE : CGAL::POSITIVE;
  for (CGAL::Orientation o : orientations)
    if (o != majority)
      ++d.flipped_triangles;
  double area_sum = 0, stretch_sum = 0;
  for (const Face_data& f : data) {
    const double e = (f.area_3d > 0 && f.area_uv > 0 && total_uv > 0)
                         ? std::abs(std::log((f.area_uv / f.area_3d) * (total_3d / total_uv)))
                         : infinity;
    area_sum += e;
    d.max_area_distortion = (std::max)(d.max_area_distortion, e);
    stretch_sum += f.stretch_squared * f.area_3d;
  }
  d.mean_area_distortion = area_sum / double(data.size());
  d.l2_stretch =
      total_3d > 0 ? std::sqrt(stretch_sum / total_3d) * std::sqrt(total_uv / total_3d) : infinity;
  return d;
}

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

Computes the distortion of the parameterization `uv_map` of the triangle mesh `mesh`: angle
distortion per triangle corner, area distortion per triangle (normalised by the total areas),
Sander et al.'s L2 stretch and the number of flipped uv triangles (exact orientation of the uv
points rounded to double). Linear in the number of faces.

\tparam TriangleMesh a model of `FaceListGraph` with triangle faces
\tparam UVMap a `ReadablePropertyMap` from vertex descriptors to a `Point_2`
\param mesh the mesh
\param uv_map the parameter point of each vertex
\param np optional `vertex_point_map` (default `get(vertex_point, mesh)`)
\pre `mesh` is a triangle mesh
*/
template <class TriangleMesh, class UVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_parameterization_distortion compute_mesh_parameterization_distortion(
    const TriangleMesh& mesh, UVMap uv_map,
    const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  return internal::parameterization_distortion(mesh, uv_map, vpm);
}

namespace internal {

namespace SMP = CGAL::Surface_mesh_parameterization;

// Detaches std::cout from its buffer while alive (not thread safe: std::cout is global).
class Silence_standard_output {
public:
  Silence_standard_output() : m_buffer(std::cout.rdbuf(nullptr)) {}
  ~Silence_standard_output() { std::cout.rdbuf(m_buffer); } // rdbuf() also clears badbit
  Silence_standard_output(const Silence_standard_output&) = delete;
  Silence_standard_output& operator=(const Silence_standard_output&) = delete;

private:
  std::streambuf* m_buffer;
};

// CGAL 5.5's Eigen_sparse_matrix(rows, columns) constructor reads its member m_is_symmetric before
// initializing it (undefined behaviour, fatal under -fsanitize=undefined with
// -fno-sanitize-recover); Iterative_authalic_parameterizer_3 uses that constructor for its square
// matrices. This matrix goes through the square (dimension, symmetric) constructor instead.
struct Square_eigen_sparse_matrix : CGAL::Eigen_sparse_matrix<double> {
  Square_eigen_sparse_matrix(std::size_t rows, std::size_t columns, bool symmetric = false)
      : CGAL::Eigen_sparse_matrix<double>(static_cast<int>(rows), symmetric) {
    CGAL_precondition(rows == columns);
    CGAL_USE(columns);
  }
};

typedef Eigen::BiCGSTAB<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::IncompleteLUT<double>>
    BiCGSTAB_incomplete_lut;

// CGAL's default solver of the iterative authalic method, with the matrix above.
struct Iterative_authalic_solver_traits : CGAL::Eigen_solver_traits<BiCGSTAB_incomplete_lut> {
  typedef Square_eigen_sparse_matrix Matrix;
};

// A 64-bit fingerprint (FNV-1a) of a sparse matrix's size, pattern and value bits: the solver
// traits below factorize again only for another matrix.
template <class SparseMatrix> std::uint64_t sparse_matrix_fingerprint(const SparseMatrix& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) {
    h ^= x;
    h *= 1099511628211ull;
  };
  mix(std::uint64_t(m.rows()));
  for (Eigen::Index c = 0; c < m.outerSize(); ++c)
    for (typename SparseMatrix::InnerIterator it(m, c); it; ++it) {
      std::uint64_t bits;
      const double value = it.value();
      std::memcpy(&bits, &value, sizeof bits);
      mix(std::uint64_t(it.index()) ^ (std::uint64_t(c) << 32));
      mix(bits);
    }
  return h;
}

// Solver traits for CGAL's fixed-border methods, which call the solver twice on the same matrix
// (for u, then v): these factorize (or precondition) only for another matrix (another address or
// other entries: a 64-bit fingerprint of the pattern and the values). The factors are shared by
// copies of the traits: CGAL copies its solver traits, and a factorization cannot be copied.
// Factorization: a class with the type Factors and static compute(Factors&, matrix) and
// solve(const Factors&, b, x), each false on failure.
template <class Factorization>
struct Factorize_once_traits : CGAL::Eigen_solver_traits<BiCGSTAB_incomplete_lut> {
  typedef CGAL::Eigen_solver_traits<BiCGSTAB_incomplete_lut> Base;
  using Base::Matrix;
  using Base::NT;
  using Base::Vector;

  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    D = 1; // CGAL does not use homogeneous coordinates
    const std::uint64_t print = sparse_matrix_fingerprint(A.eigen_object());
    if (!cache_)
      cache_ = std::make_shared<Cache>();
    Cache& c = *cache_;
    if (c.matrix != &A || c.fingerprint != print || !c.ok) {
      c.matrix = &A;
      c.fingerprint = print;
      c.ok = Factorization::compute(c.factors, A.eigen_object());
      if (!c.ok)
        return false;
    }
    return Factorization::solve(c.factors, B, X);
  }

private:
  struct Cache {
    typename Factorization::Factors factors;
    const Matrix* matrix = nullptr;
    std::uint64_t fingerprint = 0;
    bool ok = false;
  };
  std::shared_ptr<Cache> cache_;
};

// CGAL's default solver of the fixed-border methods: BiCGSTAB with an incomplete LU
// preconditioner, Eigen's default tolerance. Same preconditioner, same iterations: through
// Factorize_once_traits the solutions are those of CGAL's default bit for bit, at one
// preconditioner instead of two.
struct Incomplete_lut_bicgstab {
  typedef BiCGSTAB_incomplete_lut Factors;
  template <class SparseMatrix> static bool compute(Factors& solver, const SparseMatrix& a) {
    solver.compute(a);
    return solver.info() == Eigen::Success;
  }
  template <class Vector> static bool solve(const Factors& solver, const Vector& b, Vector& x) {
    x = solver.solve(b);
    return solver.info() == Eigen::Success;
  }
};
typedef Factorize_once_traits<Incomplete_lut_bicgstab> Factorize_once_solver_traits;

// The fixed-border methods' systems solved directly (Nested_dissection_lu, with METIS): exact to
// rounding where BiCGSTAB stops at its tolerance or iteration limit, and faster on large meshes.
// The barycentric and mean value weights give diagonally dominant M-matrices (pivots on the
// diagonal); where the cotangent weights of the conformal and authalic maps are negative, the
// pivot threshold lets the factorization leave the diagonal.
struct Nested_dissection_factorization {
  typedef Nested_dissection_lu Factors;
  template <class SparseMatrix> static bool compute(Factors& lu, const SparseMatrix& a) {
    return lu.compute(a);
  }
  template <class Vector> static bool solve(const Factors& lu, const Vector& b, Vector& x) {
    const Eigen::MatrixXd solution = lu.solve(b);
    if (!solution.allFinite())
      return false;
    x = solution.col(0);
    return true;
  }
};
typedef Factorize_once_traits<Nested_dissection_factorization> Nested_dissection_solver_traits;

// The solver of the fixed-border methods: the direct one where METIS is linked.
typedef std::conditional_t<nested_dissection_lu_available, Nested_dissection_solver_traits,
                           Factorize_once_solver_traits>
    Fixed_border_solver_traits;

// Runs one CGAL parameterizer on a mesh whose internal vertex_point map holds the points; the
// fixed-border methods map the border with `border`.
template <class Border, class TriangleMesh, class Halfedge, class UVMap>
SMP::Error_code run_cgal_parameterizer(TriangleMesh& mesh, Halfedge bhd, UVMap uv,
                                       Mesh_parameterization_method method, unsigned int iterations,
                                       const Border& border = Border()) {
  switch (method) {
  case Mesh_parameterization_method::tutte_barycentric:
    return SMP::parameterize(
        mesh,
        SMP::Barycentric_mapping_parameterizer_3<TriangleMesh, Border, Fixed_border_solver_traits>(
            border),
        bhd, uv);
  case Mesh_parameterization_method::mean_value:
    return SMP::parameterize(
        mesh,
        SMP::Mean_value_coordinates_parameterizer_3<TriangleMesh, Border,
                                                    Fixed_border_solver_traits>(border),
        bhd, uv);
  case Mesh_parameterization_method::discrete_conformal:
    return SMP::parameterize(
        mesh,
        SMP::Discrete_conformal_map_parameterizer_3<TriangleMesh, Border,
                                                    Fixed_border_solver_traits>(border),
        bhd, uv);
  case Mesh_parameterization_method::discrete_authalic:
    return SMP::parameterize(
        mesh,
        SMP::Discrete_authalic_parameterizer_3<TriangleMesh, Border, Fixed_border_solver_traits>(
            border),
        bhd, uv);
  case Mesh_parameterization_method::lscm:
    return SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<TriangleMesh>(), bhd, uv);
  case Mesh_parameterization_method::arap: {
    typedef SMP::ARAP_parameterizer_3<TriangleMesh> Arap;
    Arap arap(typename Arap::Border_parameterizer(), typename Arap::Solver_traits(), 1000.,
              iterations, 1e-6);
    return SMP::parameterize(mesh, arap, bhd, uv);
  }
  case Mesh_parameterization_method::iterative_authalic: {
    // Not copyable, so not through SMP::parameterize(). CGAL 5.5 hard-codes a debug trace of
    // every iteration to std::cout (DEBUG_L0 1): silence it for the call.
    SMP::Iterative_authalic_parameterizer_3<TriangleMesh, Border, Iterative_authalic_solver_traits>
        authalic(border);
    Silence_standard_output silence;
    return authalic.parameterize(mesh, bhd, uv, iterations);
  }
  }
  return SMP::ERROR_WRONG_PARAMETER;
}

// Whether two points of the unit square's boundary lie on one side of it.
template <class Point_2> bool on_one_side_of_unit_square(const Point_2& p, const Point_2& q) {
  return (p.x() == q.x() && (p.x() == 0 || p.x() == 1)) ||
         (p.y() == q.y() && (p.y() == 0 || p.y() == 1));
}

// After a fixed-border parameterization onto the square with CGAL's corners: counts the border
// chords with both ends on one side (their triangles are degenerate in uv); with `move`,
// parameterizes again with corners that separate every chord, if there are such corners among the
// candidates of `square_corners_separating_chords()` (Floater's condition for a one-to-one map;
// see internal/Square_border_corners.h).
template <class TriangleMesh, class Halfedge, class UVMap>
SMP::Error_code separate_chords_on_square(TriangleMesh& mesh, Halfedge bhd, UVMap uv,
                                          Mesh_parameterization_method method,
                                          unsigned int iterations, bool move,
                                          Mesh_parameterization_result& result) {
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const auto vpm = get(CGAL::vertex_point, mesh);
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  auto position = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
  for (vertex_descriptor v : vertices(mesh))
    put(position, v, none);
  std::vector<vertex_descriptor> loop;
  std::vector<double> arc(1, 0.);
  std::array<std::size_t, 4> corners{};
  std::size_t number_of_corners = 0;
  for (Halfedge h : halfedges_around_face(bhd, mesh)) {
    const vertex_descriptor v = source(h, mesh);
    const auto p = get(uv, v);
    if ((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1) && number_of_corners < 4)
      corners[number_of_corners++] = loop.size();
    put(position, v, loop.size());
    loop.push_back(v);
    arc.push_back(arc.back() + std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                   get(vpm, v), get(vpm, target(h, mesh))))));
  }
  std::vector<Border_chord> chords;
  for (auto e : edges(mesh)) {
    const Halfedge h = halfedge(e, mesh);
    const std::size_t i = get(position, source(h, mesh)), j = get(position, target(h, mesh));
    if (is_border_edge(h, mesh) || i == none || j == none)
      continue;
    chords.emplace_back((std::min)(i, j), (std::max)(i, j));
    if (on_one_side_of_unit_square(get(uv, loop[i]), get(uv, loop[j])))
      ++result.chords_on_one_side;
  }
  if (!move || result.chords_on_one_side == 0 || number_of_corners != 4)
    return SMP::OK;
  const auto moved = square_corners_separating_chords(arc, chords, corners);
  if (!moved)
    return SMP::OK;
  result.corners_moved = true;
  const SMP::Square_border_arc_length_parameterizer_3<TriangleMesh> border(
      loop[(*moved)[0]], loop[(*moved)[1]], loop[(*moved)[2]], loop[(*moved)[3]]);
  return run_cgal_parameterizer(mesh, bhd, uv, method, iterations, border);
}

inline bool has_fixed_border(Mesh_parameterization_method method) {
  return method != Mesh_parameterization_method::lscm &&
         method != Mesh_parameterization_method::arap;
}

// Orientation: CGAL's square border runs counterclockwise in uv along the (clockwise) border
// cycle, so it mirrors the mesh; makes the uv triangles counterclockwise for the mesh's face
// orientation. Then the free-border maps are scaled uniformly into [0,1]^2.
template <class TriangleMesh, class UVMap>
void orient_and_normalize_uv(const TriangleMesh& mesh, UVMap uv_map, bool fixed_border) {
  typedef typename boost::property_traits<UVMap>::value_type Point_2;
  double signed_area = 0, umin = std::numeric_limits<double>::infinity(), vmin = umin;
  double umax = -umin, vmax = -umin;
  for (auto f : faces(mesh)) {
    const auto h = halfedge(f, mesh);
    const Point_2 a = get(uv_map, source(h, mesh)), b = get(uv_map, target(h, mesh)),
                  c = get(uv_map, target(next(h, mesh), mesh));
    signed_area += signed_area_2(a, b, c);
  }
  for (auto v : vertices(mesh)) {
    const Point_2 p = get(uv_map, v);
    umin = (std::min)(umin, CGAL::to_double(p.x()));
    umax = (std::max)(umax, CGAL::to_double(p.x()));
    vmin = (std::min)(vmin, CGAL::to_double(p.y()));
    vmax = (std::max)(vmax, CGAL::to_double(p.y()));
  }
  const bool mirror = signed_area < 0;
  if (fixed_border) {
    // The domain is already the unit square or its inscribed circle: only mirror (v -> 1 - v).
    if (mirror)
      for (auto v : vertices(mesh)) {
        const Point_2 p = get(uv_map, v);
        put(uv_map, v, Point_2(p.x(), 1 - p.y()));
      }
  } else {
    const double extent = (std::max)(umax - umin, vmax - vmin);
    const double scale = extent > 0 ? 1 / extent : 1;
    for (auto v : vertices(mesh)) {
      const Point_2 p = get(uv_map, v);
      const double u = (CGAL::to_double(p.x()) - umin) * scale;
      const double w = (CGAL::to_double(p.y()) - vmin) * scale;
      put(uv_map, v, Point_2(u, mirror ? (vmax - vmin) * scale - w : w));
    }
  }
}

// The whole algorithm on a mesh with internal points; `vpm` is that internal map.
template <class TriangleMesh, class UVMap, class VertexPointMap>
Mesh_parameterization_result
parameterize_disk_mesh_impl(TriangleMesh& mesh, UVMap uv_map, VertexPointMap vpm,
                            Mesh_parameterization_method method, Parameter_domain_border border,
                            unsigned int iterations, bool separate_chords) {
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  Mesh_parameterization_result result;
  const Disk_topology topology = compute_disk_topology(mesh);
  if (topology.faces == 0) {
    result.status = Mesh_parameterization_status::empty_mesh;
    result.message = status_message(result.status);
    return result;
  }
  if (topology.non_triangle_faces != 0) {
    result.status = Mesh_parameterization_status::not_a_triangle_mesh;
    result.message = std::string(status_message(result.status)) + ": " +
                     std::to_string(topology.non_triangle_faces) + " faces are not triangles";
    return result;
  }
  if (!topology.is_disk()) {
    result.status = Mesh_parameterization_status::not_a_topological_disk;
    result.message = std::string(status_message(result.status)) + ": " + topology.description();
    return result;
  }

  // The border halfedge whose source is the sharpest border corner (smallest sum of incident
  // face angles): the first corner of the square border, so that a square mesh keeps its corners.
  const halfedge_descriptor bhd = sharpest_border_halfedge(mesh, vpm);

  namespace SMP = CGAL::Surface_mesh_parameterization;
  // CGAL 5.5's iterative authalic parameterizer also writes "last_solve.off" into the current
  // directory (a debug leftover, DEBUG_L0): never let it overwrite a file of the user's, and
  // remove the one it writes.
  const char* const debug_file = "last_solve.off";
  const bool writes_debug_file = method == Mesh_parameterization_method::iterative_authalic;
  // One such run at a time in a process: two threads would meet each other's file. (Two
  // processes in one directory still do: the second one fails with the message below.)
  std::unique_lock<std::mutex> one_at_a_time(internal::iterative_authalic_debug_file_mutex(),
                                             std::defer_lock);
  if (writes_debug_file)
    one_at_a_time.lock();
  if (writes_debug_file && std::ifstream(debug_file)) {
    result.status = Mesh_parameterization_status::solver_failed;
    result.message = std::string(status_message(result.status)) +
                     ": CGAL 5.5's iterative authalic parameterizer writes its debug file "
                     "last_solve.off into the current directory, which has a file of that name "
                     "(not overwritten; run elsewhere or remove it)";
    return result;
  }
  SMP::Error_code code;
  if (!has_fixed_border(method) || border == Parameter_domain_border::circle)
    code = run_cgal_parameterizer<SMP::Circular_border_arc_length_parameterizer_3<TriangleMesh>>(
        mesh, bhd, uv_map, method, iterations);
  else {
    code = run_cgal_parameterizer<SMP::Square_border_arc_length_parameterizer_3<TriangleMesh>>(
        mesh, bhd, uv_map, method, iterations);
    if (code == SMP::OK)
      code =
          separate_chords_on_square(mesh, bhd, uv_map, method, iterations, separate_chords, result);
  }
  if (writes_debug_file)
    std::remove(debug_file);
  if (code != SMP::OK) {
    result.status = Mesh_parameterization_status::solver_failed;
    result.message = std::string(status_message(result.status)) + ": " +
                     SMP::get_error_message(int(code)) + " (method " + choice_name(method) + ")";
    return result;
  }

  orient_and_normalize_uv(mesh, uv_map, has_fixed_border(method));
  result.distortion = parameterization_distortion(mesh, uv_map, vpm);
  if (result.distortion.flipped_triangles != 0) {
    result.status = Mesh_parameterization_status::flipped_triangles;
    result.message = std::string(status_message(result.status)) + ": " +
                     std::to_string(result.distortion.flipped_triangles) + " of " +
                     std::to_string(topology.faces) + " (method " + choice_name(method) + ")";
  }
  return result;
}

// CGAL's parameterizers are not scale-invariant. The fixed-border methods keep the border
// vertices in the system as rows (1, uv), next to rows whose weights scale like 1/length (mean
// value) or 1/length^2 (authalic): the solver's relative residual then neglects the interior rows
// of a large mesh (measured on 400 samples at extent 1e9: uv 2e-8 off for mean value, 3e-2 for
// authalic, 1e-2 for iterative authalic, against extent 1). ARAP (the hybrid model of Liu et
// al. 2008, lambda = 1000 above) weighs squared lengths against the pure number lambda: nearly
// ASAP at extent 1e3, rigid at 1e-3. So every method runs on the points scaled by 2^-e, e the
// binary exponent of the bounding-box diagonal: exact, and every mesh then behaves as its copy of
// diagonal in [1, 2) (untouched when it is there). Returns 0 when the scaling would not be exact
// (an underflow or overflow) or the box has no positive finite diagonal.
template <class TriangleMesh, class VertexPointMap>
int bounding_box_exponent(const TriangleMesh& mesh, VertexPointMap vpm) {
  double low[3], high[3];
  for (int c = 0; c < 3; ++c) {
    low[c] = std::numeric_limits<double>::infinity();
    high[c] = -low[c];
  }
  for (auto v : vertices(mesh)) {
    const Point3d p = to_point3(get(vpm, v));
    for (int c = 0; c < 3; ++c) {
      low[c] = (std::min)(low[c], p[c]);
      high[c] = (std::max)(high[c], p[c]);
    }
  }
  const double diagonal =
      std::sqrt(CGAL::square(high[0] - low[0]) + CGAL::square(high[1] - low[1]) +
                CGAL::square(high[2] - low[2]));
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    return 0;
  const int e = std::ilogb(diagonal);
  for (auto v : vertices(mesh)) {
    const Point3d p = to_point3(get(vpm, v));
    for (int c = 0; c < 3; ++c)
      if (std::ldexp(std::ldexp(p[c], -e), e) != p[c])
        return 0;
  }
  return e;
}

// Multiplies every point of `vpm` by 2^exponent (exact when `bounding_box_exponent()` allowed it).
template <class TriangleMesh, class VertexPointMap>
void scale_points(const TriangleMesh& mesh, VertexPointMap vpm, int exponent) {
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::FT FT;
  const FT factor(std::ldexp(1., exponent));
  for (auto v : vertices(mesh))
    put(vpm, v, CGAL::ORIGIN + (get(vpm, v) - CGAL::ORIGIN) * factor);
}

// Scales the points of a mesh by 2^-exponent for its lifetime, then restores them bit for bit.
template <class TriangleMesh, class VertexPointMap> class Scoped_power_of_two_scaling {
public:
  Scoped_power_of_two_scaling(const TriangleMesh& mesh, VertexPointMap vpm, int exponent)
      : mesh_(mesh), vpm_(vpm), exponent_(exponent) {
    if (exponent_ != 0)
      scale_points(mesh_, vpm_, -exponent_);
  }
  ~Scoped_power_of_two_scaling() {
    if (exponent_ != 0)
      scale_points(mesh_, vpm_, exponent_);
  }
  Scoped_power_of_two_scaling(const Scoped_power_of_two_scaling&) = delete;
  Scoped_power_of_two_scaling& operator=(const Scoped_power_of_two_scaling&) = delete;

private:
  const TriangleMesh& mesh_;
  VertexPointMap vpm_;
  int exponent_;
};

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

Computes a parameterization of a disk-topology triangle mesh with one of CGAL's
`Surface_mesh_parameterization` methods, and writes one parameter point per vertex to `uv_map`.

Before CGAL is called, the mesh is checked: it must have faces, only triangles, one connected
component, exactly one border cycle and Euler characteristic V - E + F = 1; otherwise nothing is
written and the status says why (the counts of components, border cycles and the Euler
characteristic are in the message). CGAL's own errors give `solver_failed` with its `Error_code`
text.

The result is normalised: the fixed-border methods map the border by arc length onto the unit
square's boundary (exactly [0,1]^2: CGAL's `Square_border_arc_length_parameterizer_3`) or onto the
circle of centre (1/2, 1/2) and radius 1/2; the first square corner is the border vertex with the
smallest sum of incident face angles (ties: first in `vertices(mesh)` order), the three others are
CGAL's choice (closest to a quarter, a half and three quarters of the border length). When these
corners put both ends of a border chord (an interior edge between two border vertices, such as the
third edge of an ear) on one side of the square, its triangles are degenerate in uv
(`chords_on_one_side` in the result counts such chords). With `separate_border_chords(true)` the
parameterization is then computed again with four corners that put the ends of every chord on
different sides (Floater's condition for a one-to-one map, M. S. Floater, Math. Comp. 72, 2003):
the set closest in arc length to CGAL's corners among the corners and the inner border vertices
next to the chords' ends (the tip of an ear becomes a corner; `corners_moved` in the result). If
no such set exists, the first map is kept and its flipped triangles are reported. The option is
off by default: a corner far from CGAL's choice distorts the whole map (measured in
`ddt reconstruct` on 32000 samples of a wavy height field: one ear far from CGAL's corners, mean
angle distortion 3.0 -> 5.3 degrees, rms error of the smooth surface 2.5 times larger), while the
degenerate triangle only spoils its own corner of the map. LSCM and
ARAP (two pinned vertices) are translated and scaled uniformly so that their bounding box touches
[0,1]^2 with its longer side. When the uv triangles come out clockwise for the mesh's face
orientation (CGAL's square border), v is mirrored (v -> 1 - v for the fixed borders), so on
success every uv triangle is counterclockwise.

The result does not depend on the extent of the mesh: CGAL is called on the points scaled by the
power of two that brings their bounding-box diagonal into [1, 2) (CGAL's fixed-border systems mix
unit border rows with weights that scale like 1/length or 1/length^2, and ARAP weighs squared
lengths against a fixed number). The scaling is exact, and undone exactly before the function
returns: `mesh` is unchanged. A mesh whose diagonal is already in [1, 2) is not scaled.

The linear systems of the fixed-border methods (Tutte barycentric, mean value, discrete conformal
and discrete authalic) are solved directly where METIS is linked (`CGAL_METIS_ENABLED`, CMake
target `CGAL::METIS_support`): `Eigen::SparseLU` after a nested-dissection ordering of rows and
columns, one factorization for u and v. Without METIS they are solved by CGAL's default, BiCGSTAB
with an incomplete LU preconditioner (computed once for u and v). The iterative authalic method
always uses the latter, LSCM and ARAP CGAL's own solvers.

\tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph` (CGAL attaches dynamic
        property maps to it); with a `vertex_point_map`, a model of `FaceListGraph` whose copy is
        parameterized (`CGAL::copy_face_graph()` into a `Surface_mesh`)
\tparam UVMap a `ReadWritePropertyMap` from vertex descriptors to `K::Point_2`, K the kernel of the
        points
\param mesh the mesh (non-const as CGAL's parameterizers require; unchanged on return: see above)
\param uv_map receives the parameter points
\param method the parameterization method
\param np optional named parameters:
  - `parameters::parameter_domain_border(Parameter_domain_border)`: default `circle`; ignored by
    `lscm` and `arap`;
  - `parameters::separate_border_chords(bool)`: default `false`; see above;
  - `CGAL::parameters::number_of_iterations(n)`: iterations of `arap` (default 50) and
    `iterative_authalic` (default 15);
  - `CGAL::parameters::vertex_point_map(vpm)`: default `get(vertex_point, mesh)`.

`iterative_authalic` detaches `std::cout` from its buffer during CGAL's call (CGAL 5.5 prints a
trace of every iteration there), so it must not run while another thread writes to `std::cout`.

\returns the status, a message and the distortion (`compute_mesh_parameterization_distortion()`)
         of the uv map written. `flipped_triangles` is returned when some uv triangle is flipped or
         degenerate (never for `tutte_barycentric` and `mean_value` in exact arithmetic: Tutte's
         and Floater's theorems; possible for the others).

Complexity: one or a few sparse solves (Eigen, as CGAL's defaults) plus linear work; terminates.
*/
template <class TriangleMesh, class UVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_parameterization_result
parameterize_disk_mesh(TriangleMesh& mesh, UVMap uv_map, Mesh_parameterization_method method,
                       const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Parameter_domain_border border = choose_parameter(
      get_parameter(np, internal_np::parameter_domain_border_t()), Parameter_domain_border::circle);
  const unsigned int default_iterations = method == Mesh_parameterization_method::arap ? 50u : 15u;
  const unsigned int iterations = static_cast<unsigned int>(choose_parameter(
      get_parameter(np, CGAL::internal_np::number_of_iterations), default_iterations));
  const bool separate_chords =
      choose_parameter(get_parameter(np, internal_np::separate_border_chords_t()), false);

  if constexpr (CGAL::parameters::is_default_parameter<NamedParameters,
                                                       CGAL::internal_np::vertex_point_t>::value) {
    const auto vpm = get(CGAL::vertex_point, mesh);
    const internal::Scoped_power_of_two_scaling<TriangleMesh, decltype(vpm)> scaling(
        mesh, vpm, internal::bounding_box_exponent(mesh, vpm));
    return internal::parameterize_disk_mesh_impl(mesh, uv_map, vpm, method, border, iterations,
                                                 separate_chords);
  } else {
    // CGAL's parameterizers read get(vertex_point, mesh): parameterize a copy carrying the points.
    const auto vpm = get_parameter(np, CGAL::internal_np::vertex_point);
    typedef typename boost::property_traits<std::remove_cv_t<decltype(vpm)>>::value_type Point_3;
    typedef CGAL::Surface_mesh<Point_3> Copy;
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
    typedef typename boost::graph_traits<Copy>::vertex_descriptor copy_vertex;
    typedef typename boost::property_traits<UVMap>::value_type Point_2;
    Copy copy;
    std::vector<std::pair<vertex_descriptor, copy_vertex>> vertex_pairs;
    CGAL::copy_face_graph(mesh, copy,
                          CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(
                              std::back_inserter(vertex_pairs)));
    internal::scale_points(copy, copy.points(),
                           -internal::bounding_box_exponent(copy, copy.points()));
    auto copy_uv = copy.template add_property_map<copy_vertex, Point_2>("v:ddt_uv").first;
    Mesh_parameterization_result result = internal::parameterize_disk_mesh_impl(
        copy, copy_uv, copy.points(), method, border, iterations, separate_chords);
    if (result.status == Mesh_parameterization_status::success ||
        result.status == Mesh_parameterization_status::flipped_triangles)
      for (const auto& pair : vertex_pairs)
        put(uv_map, pair.first, get(copy_uv, pair.second));
    return result;
  }
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_PARAMETERIZE_DISK_MESH_H
