// What the three modes of `ddt_study` share: the planar types (Epick; the robustness mode also
// instantiates them for other kernels), reading samples and query points, command-line options,
// and a stopwatch. CSV and JSON come from the `ddt` tool's own readers and writers.
#ifndef DDT_STUDY_COMMON_H
#define DDT_STUDY_COMMON_H

#include "csv.h"
#include "errors.h"
#include "json_report.h"
#include "stopwatch.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <boost/property_map/function_property_map.hpp>

#include <array>
#include <fstream>
#include <limits>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ddt_study {

using ddt::Input_error;

/// Planar samples: sites, values and (when the file has them) exact gradients, by row.
struct Samples {
  std::vector<std::array<double, 2>> points;
  std::vector<double> f, fx, fy;
  bool has_gradients() const { return fx.size() == points.size() && !points.empty(); }
};

/// Reads x,y[,f[,fx,fy]] under a header; `required` lists the columns that must be there.
inline Samples read_samples(const std::string& path, const std::set<std::string>& required) {
  ddt::Csv_reader csv(path);
  for (const std::string& name : required)
    if (!csv.has(name))
      throw Input_error(path + ": no column '" + name + "' in the header");
  csv.note_unused_columns({"x", "y", "f", "fx", "fy"}, "x,y,f,fx,fy");
  const bool values = csv.has("f"), gradients = csv.has("fx") && csv.has("fy");
  Samples s;
  std::vector<double> row;
  while (csv.next_row(row)) {
    s.points.push_back({{row[csv.index_of("x")], row[csv.index_of("y")]}});
    if (values)
      s.f.push_back(row[csv.index_of("f")]);
    if (gradients) {
      s.fx.push_back(row[csv.index_of("fx")]);
      s.fy.push_back(row[csv.index_of("fy")]);
    }
  }
  if (s.points.empty())
    throw Input_error(path + ": no data rows");
  return s;
}

/// `--name value` options; every option takes a value. Unknown names are an error.
class Options {
public:
  Options(const std::vector<std::string>& args, const std::set<std::string>& known) {
    for (std::size_t i = 0; i < args.size(); i += 2) {
      if (!known.count(args[i]))
        throw Input_error("unknown option '" + args[i] + "'");
      if (i + 1 == args.size())
        throw Input_error("option " + args[i] + " needs a value");
      values_[args[i]] = args[i + 1];
    }
  }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end())
      throw Input_error("missing option " + name);
    return it->second;
  }
  std::string get(const std::string& name, const std::string& fallback) const {
    return has(name) ? get(name) : fallback;
  }
  std::size_t get_size(const std::string& name, std::size_t fallback) const {
    if (!has(name))
      return fallback;
    double v;
    if (!ddt::parse_double(get(name), v) || v < 0 || v != double(std::size_t(v)))
      throw Input_error("option " + name + " needs a non-negative integer, not '" + get(name) +
                        "'");
    return std::size_t(v);
  }

private:
  std::map<std::string, std::string> values_;
};

using ddt::Stopwatch;

/// Writes a JSON report; an unwritable path is an Input_error naming it.
inline void write_json(const std::string& path, const ddt::Json_object& report) {
  std::ofstream out(path);
  out << report.str() << '\n';
  if (!out)
    throw Input_error("cannot write " + path);
}

/// The planar triangulation types over a kernel; vertices carry their input row.
template <class K> struct Planar_types {
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vertex_base;
  typedef CGAL::Triangulation_data_structure_2<Vertex_base> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> Delaunay;
  /// What the flipper works on (Delaunay derives from it).
  typedef CGAL::Triangulation_2<K, Tds> Triangulation;
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;

  /// The Delaunay triangulation of the samples (CGAL's spatially sorted range insertion).
  static void delaunay(const Samples& s, Delaunay& dt) {
    std::vector<std::pair<Point, std::size_t>> sites;
    sites.reserve(s.points.size());
    for (std::size_t i = 0; i < s.points.size(); ++i)
      sites.emplace_back(Point(s.points[i][0], s.points[i][1]), i);
    dt.insert(sites.begin(), sites.end());
  }
  /// Values by row, converted to the kernel's number type.
  static auto value_map(const std::vector<double>& f) {
    return boost::make_function_property_map<Vertex_handle>(
        [&f](Vertex_handle v) { return typename K::FT(f[v->info()]); });
  }
  /// Gradients by row.
  static auto gradient_map(const std::vector<Vector>& g) {
    return boost::make_function_property_map<Vertex_handle>(
        [&g](Vertex_handle v) { return g[v->info()]; });
  }
  static std::vector<Vector> exact_gradients(const Samples& s) {
    std::vector<Vector> g;
    for (std::size_t i = 0; i < s.points.size(); ++i)
      g.emplace_back(s.fx[i], s.fy[i]);
    return g;
  }
};

/// Receives estimated gradients, stored by row (the vertex's info).
template <class VertexHandle, class Vector> struct Row_gradient_map {
  typedef VertexHandle key_type;
  typedef Vector value_type;
  typedef Vector& reference;
  typedef boost::writable_property_map_tag category;
  std::vector<Vector>* data;
  friend void put(const Row_gradient_map& map, VertexHandle v, const Vector& g) {
    (*map.data)[v->info()] = g;
  }
};

/// A finite face of `tr` containing `q` (a point on the hull may be located in an infinite
/// face), or a null handle outside the convex hull; `hint` starts the walk and receives the face.
template <class Triangulation>
typename Triangulation::Face_handle finite_face(const Triangulation& tr,
                                                const typename Triangulation::Point& q,
                                                typename Triangulation::Face_handle& hint) {
  typename Triangulation::Locate_type lt;
  int li;
  typename Triangulation::Face_handle f = tr.locate(q, lt, li, hint);
  if (lt == Triangulation::OUTSIDE_CONVEX_HULL || lt == Triangulation::OUTSIDE_AFFINE_HULL)
    return typename Triangulation::Face_handle();
  if (tr.is_infinite(f)) {
    if (lt == Triangulation::EDGE) {
      f = f->neighbor(li);
    } else {
      typename Triangulation::Face_circulator fc = tr.incident_faces(f->vertex(li));
      while (tr.is_infinite(fc))
        ++fc;
      f = fc;
    }
  }
  hint = f;
  return f;
}

/// The piecewise linear interpolant of the values `f` (by row) at `q`, NaN outside the hull.
template <class Triangulation>
double linear_value(const Triangulation& tr, const std::vector<double>& f,
                    const typename Triangulation::Point& q,
                    typename Triangulation::Face_handle& hint) {
  const typename Triangulation::Face_handle face = finite_face(tr, q, hint);
  if (face == typename Triangulation::Face_handle())
    return std::numeric_limits<double>::quiet_NaN();
  const auto &a = face->vertex(0)->point(), &b = face->vertex(1)->point(),
             &c = face->vertex(2)->point();
  const double area = CGAL::to_double(CGAL::area(a, b, c));
  const double la = CGAL::to_double(CGAL::area(q, b, c)) / area,
               lb = CGAL::to_double(CGAL::area(a, q, c)) / area;
  return la * f[face->vertex(0)->info()] + lb * f[face->vertex(1)->info()] +
         (1 - la - lb) * f[face->vertex(2)->info()];
}

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;

/// The types of the accuracy and performance modes (the robustness mode varies the kernel).
namespace with_epick {
typedef Planar_types<Epick> Types;
typedef Types::Delaunay Delaunay;
typedef Types::Triangulation Triangulation;
typedef Types::Vertex_handle Vertex_handle;
typedef Types::Point Point;
typedef Types::Vector Vector;
typedef Triangulation::Face_handle Face_handle;
typedef Row_gradient_map<Vertex_handle, Vector> Gradient_output;
} // namespace with_epick

int run_accuracy(const std::vector<std::string>& args);
int run_robustness(const std::vector<std::string>& args);
int run_performance(const std::vector<std::string>& args);

} // namespace ddt_study

#endif // DDT_STUDY_COMMON_H
