# A minimal consumer of the installed package, as a user would write it.
cmake_minimum_required(VERSION 3.16)
project(ddt_downstream LANGUAGES CXX)

find_package(Data_dependent_triangulation REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app CGAL::Data_dependent_triangulation)
