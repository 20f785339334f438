// Precompiled header for the ddt tool: the expensive CGAL headers shared by its sources.
#ifndef DDT_TOOL_PCH_H
#define DDT_TOOL_PCH_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
// CGAL 5.5 (Debian 12) has no <CGAL/IO/polygon_mesh_io.h>; read_polygon_mesh/write_polygon_mesh
// live here.
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <string>
#include <vector>

#endif // DDT_TOOL_PCH_H
