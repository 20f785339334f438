// reconstruct_surface_from_points() for Epick points, compiled once: this header declares the
// pipeline's stages as instantiated elsewhere (in the ddt_instantiations library, which a program
// including it must link), so that the tool, the Python module and the tests do not each
// instantiate and optimise the whole pipeline again. The calls are unchanged; without this header
// the same functions are instantiated where they are used.
#ifndef DDT_INSTANTIATIONS_RECONSTRUCT_SURFACE_FROM_POINTS_EPICK_H
#define DDT_INSTANTIATIONS_RECONSTRUCT_SURFACE_FROM_POINTS_EPICK_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Data_dependent_triangulation/reconstruct_surface_from_points.h>
#include <CGAL/tags.h>

#include <vector>

// The stages that take a concurrency tag, for one tag (EXTERN: `extern` or nothing).
#define DDT_RECONSTRUCTION_TAGGED_STAGES(EXTERN, Tag)                                              \
  EXTERN template bool                                                                             \
  CGAL::Data_dependent_triangulation::internal::meshless_stage<Tag, CGAL::Epick>(                  \
      const std::vector<CGAL::Epick::Point_3>&,                                                    \
      const CGAL::Data_dependent_triangulation::Surface_reconstruction_options&,                   \
      CGAL::Data_dependent_triangulation::internal::Meshless_index_lists*,                         \
      std::vector<CGAL::Epick::Point_2>&,                                                          \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);                   \
  EXTERN template bool                                                                             \
  CGAL::Data_dependent_triangulation::internal::edge_swap_stage<Tag, CGAL::Epick>(                 \
      const CGAL::Data_dependent_triangulation::Surface_reconstruction_options&,                   \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);                   \
  EXTERN template bool                                                                             \
  CGAL::Data_dependent_triangulation::internal::smooth_surface_stage<Tag, CGAL::Epick>(            \
      const std::vector<CGAL::Epick::Point_3>&,                                                    \
      const CGAL::Data_dependent_triangulation::Surface_reconstruction_options&,                   \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);

// The stages that do not.
#define DDT_RECONSTRUCTION_UNTAGGED_STAGES(EXTERN)                                                 \
  EXTERN template bool CGAL::Data_dependent_triangulation::internal::triangulation_stage<CGAL::Epick>( \
      const std::vector<CGAL::Epick::Point_3>&, const std::vector<CGAL::Epick::Point_2>&,          \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);                  \
  EXTERN template bool                                                                             \
  CGAL::Data_dependent_triangulation::internal::mesh_parameterization_stage<CGAL::Epick>(          \
      const CGAL::Data_dependent_triangulation::Surface_reconstruction_options&,                  \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);                  \
  EXTERN template bool CGAL::Data_dependent_triangulation::internal::remesh_stage<CGAL::Epick>(    \
      const CGAL::Data_dependent_triangulation::Surface_reconstruction_options&,                  \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);                  \
  EXTERN template bool CGAL::Data_dependent_triangulation::internal::distances_stage<CGAL::Epick>( \
      const std::vector<CGAL::Epick::Point_3>&,                                                    \
      CGAL::Data_dependent_triangulation::Surface_reconstruction<CGAL::Epick>&);

// Both tags where oneTBB is linked (Parallel_if_available_tag is then Parallel_tag).
#ifdef CGAL_LINKED_WITH_TBB
#define DDT_RECONSTRUCTION_STAGES(EXTERN)                                                          \
  DDT_RECONSTRUCTION_TAGGED_STAGES(EXTERN, CGAL::Sequential_tag)                                  \
  DDT_RECONSTRUCTION_TAGGED_STAGES(EXTERN, CGAL::Parallel_tag)                                    \
  DDT_RECONSTRUCTION_UNTAGGED_STAGES(EXTERN)
#else
#define DDT_RECONSTRUCTION_STAGES(EXTERN)                                                          \
  DDT_RECONSTRUCTION_TAGGED_STAGES(EXTERN, CGAL::Sequential_tag)                                  \
  DDT_RECONSTRUCTION_UNTAGGED_STAGES(EXTERN)
#endif

#ifndef DDT_INSTANTIATING_RECONSTRUCTION
DDT_RECONSTRUCTION_STAGES(extern)
#endif

#endif // DDT_INSTANTIATIONS_RECONSTRUCT_SURFACE_FROM_POINTS_EPICK_H
