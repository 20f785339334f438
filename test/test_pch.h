// Precompiled header for ddt_tests: the heavy third-party headers almost every test uses.
#ifndef DDT_TEST_PCH_H
#define DDT_TEST_PCH_H

#include <gtest/gtest.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#endif // DDT_TEST_PCH_H
