// Mesh files written by the ddt program, chosen by the extension: OFF, PLY, OBJ and STL through
// CGAL's IO, legacy VTK (read by ParaView and VisIt) here; with full precision, complete or not
// at all (Staged_output).
#ifndef DDT_TOOL_MESH_OUTPUT_H
#define DDT_TOOL_MESH_OUTPUT_H

#include "errors.h"
#include "output_files.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace ddt {

/// Throws unless `path` names a mesh format that write_mesh() writes; `option` names the option.
inline void check_mesh_output_name(const std::string& option, const std::string& path) {
  const std::string e = lowercase_extension(path);
  if (e != "off" && e != "ply" && e != "obj" && e != "stl" && e != "vtk")
    throw Input_error(option + " needs a file name ending in .off, .ply, .obj, .stl or .vtk, got " +
                      quote_input(path));
}

/// Legacy VTK polydata (ASCII): the points, the faces and, if the mesh has it, the vertex
/// property "v:value" as point data "value".
template <class Point>
bool write_legacy_vtk(std::ostream& out, const CGAL::Surface_mesh<Point>& mesh) {
  typedef CGAL::Surface_mesh<Point> M;
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nddt mesh\nASCII\nDATASET POLYDATA\nPOINTS "
      << mesh.number_of_vertices() << " double\n";
  std::vector<std::size_t> index(mesh.num_vertices()); // storage slot -> number in the file
  std::size_t next = 0;
  for (typename M::Vertex_index v : mesh.vertices()) {
    index[std::size_t(v)] = next++;
    const Point& p = mesh.point(v);
    out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  std::size_t entries = 0;
  for (typename M::Face_index f : mesh.faces())
    entries += 1 + mesh.degree(f);
  out << "POLYGONS " << mesh.number_of_faces() << ' ' << entries << '\n';
  for (typename M::Face_index f : mesh.faces()) {
    out << mesh.degree(f);
    for (typename M::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f)))
      out << ' ' << index[std::size_t(v)];
    out << '\n';
  }
  const auto value = mesh.template property_map<typename M::Vertex_index, double>("v:value");
  if (value.second) {
    out << "POINT_DATA " << mesh.number_of_vertices() << "\nSCALARS value double 1\n"
        << "LOOKUP_TABLE default\n";
    for (typename M::Vertex_index v : mesh.vertices())
      out << value.first[v] << '\n';
  }
  return bool(out);
}

/// Writes a mesh in the format of its extension (see check_mesh_output_name()); an unwritable
/// path is an Input_error naming it.
template <class Point>
void write_mesh(const std::string& path, const CGAL::Surface_mesh<Point>& mesh) {
  Staged_output file(path);
  bool written = false;
  if (lowercase_extension(path) == "vtk") {
    std::ofstream out(file.path());
    written = out && write_legacy_vtk(out, mesh);
    out.close();
    written = written && bool(out);
  } else {
    // probe first: CGAL's writer would add its own message on stderr for an unwritable path
    written =
        bool(std::ofstream(file.path())) &&
        CGAL::IO::write_polygon_mesh(file.path(), mesh, CGAL::parameters::stream_precision(17));
  }
  if (!written)
    throw Input_error("cannot write " + path);
  file.commit();
}

} // namespace ddt

#endif // DDT_TOOL_MESH_OUTPUT_H
