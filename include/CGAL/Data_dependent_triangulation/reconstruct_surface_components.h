// Copyright (c) 2026 The Data_dependent_triangulation authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A scan of several separate pieces: `reconstruct_surface_from_points()` on each component that
// `point_cloud_components()` finds, and the pieces' meshes joined into one of each kind.

#ifndef CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_COMPONENTS_H
#define CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_COMPONENTS_H

#include <CGAL/Data_dependent_triangulation/point_cloud_components.h>
#include <CGAL/Data_dependent_triangulation/reconstruct_surface_from_points.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Data_dependent_triangulation {

/// \ingroup PkgDataDependentTriangulationPipeline
/// What `reconstruct_surface_components()` computed: the components and one
/// `Surface_reconstruction` per component, and on success the meshes of all components joined
/// (`triangulation()`, `parameters()`, `remesh()`, `surface()`, which need `success()`). On
/// failure the reconstructions before the failing one are complete, the failing one stops at its
/// failed stage.
template <class Kernel> struct Surface_component_reconstruction {
  typedef Surface_reconstruction<Kernel> Component; ///< one component's reconstruction
  typedef typename Component::Mesh Mesh;            ///< the meshes
  typedef typename Kernel::Point_2 Point_2;         ///< a parameter point
  typedef typename Kernel::Vector_2 Vector_2;       ///< a translation of the parameter domain

  Surface_reconstruction_status status = Surface_reconstruction_status::success; ///< outcome
  /// why it failed: the failing component's message, its samples named by their input indices,
  /// after "component c of m (s samples, from sample i): " when there are several; empty on
  /// success
  std::string message;
  Point_cloud_components components; ///< the components that were reconstructed
  /// `reconstructions[c]` is component c's; its sample (and vertex) j is input sample
  /// `components.samples[c][j]`
  std::vector<Component> reconstructions;
  /// the translation of component c's parameter domain in `parameters()`: the domains side by
  /// side along u, a tenth of the widest apart (0 for the first component)
  std::vector<Vector_2> parameter_offsets;

  /// Whether every component was reconstructed.
  bool success() const { return status == Surface_reconstruction_status::success; }

  /// The optimized triangulations of all components in one mesh: vertex i is input sample i (at
  /// its position in the triangulation: smoothed if the samples were denoised).
  Mesh triangulation() const {
    if (reconstructions.size() == 1)
      return reconstructions[0].triangulation;
    Mesh mesh;
    std::vector<typename Mesh::Vertex_index> vertex(components.component.size());
    std::vector<std::size_t> rank(vertex.size()); // j of sample i in its component
    for (const std::vector<std::size_t>& samples : components.samples)
      for (std::size_t j = 0; j < samples.size(); ++j)
        rank[samples[j]] = j;
    for (std::size_t i = 0; i < vertex.size(); ++i)
      vertex[i] = mesh.add_vertex(reconstructions[components.component[i]].triangulation.point(
          typename Mesh::Vertex_index(typename Mesh::size_type(rank[i]))));
    for (std::size_t c = 0; c < reconstructions.size(); ++c) {
      const Mesh& own = reconstructions[c].triangulation;
      for (auto f : own.faces()) {
        std::vector<typename Mesh::Vertex_index> corners;
        for (auto v : vertices_around_face(own.halfedge(f), own))
          corners.push_back(vertex[components.samples[c][std::size_t(v)]]);
        mesh.add_face(corners);
      }
    }
    return mesh;
  }

  /// The parameter point of each input sample: component c's mesh parameterization translated
  /// by `parameter_offsets[c]`.
  std::vector<Point_2> parameters() const {
    std::vector<Point_2> uv(components.component.size());
    for (std::size_t c = 0; c < reconstructions.size(); ++c)
      for (std::size_t j = 0; j < components.samples[c].size(); ++j)
        uv[components.samples[c][j]] = reconstructions[c].parameters[j] + parameter_offsets[c];
    return uv;
  }

  /// The remeshes of the components in one mesh, component after component.
  Mesh remesh() const {
    return joined([](const Component& r) -> const Mesh& { return r.remesh; });
  }

  /// The sampled smooth surfaces of the components in one mesh, component after component.
  Mesh surface() const {
    return joined([](const Component& r) -> const Mesh& { return r.surface; });
  }

  /// The distances of the input samples to their own component's smooth surface.
  Point_set_distances sample_distances() const {
    if (reconstructions.size() == 1)
      return reconstructions[0].sample_distances;
    Point_set_distances d;
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t c = 0; c < reconstructions.size(); ++c) {
      const Point_set_distances& own = reconstructions[c].sample_distances;
      const std::size_t m = components.samples[c].size();
      sum += own.rms * own.rms * double(m);
      n += m;
      d.max = (std::max)(d.max, own.max);
    }
    d.rms = n ? std::sqrt(sum / double(n)) : 0;
    return d;
  }

private:
  template <class MeshOf> Mesh joined(const MeshOf& mesh_of) const {
    if (reconstructions.size() == 1)
      return mesh_of(reconstructions[0]);
    Mesh mesh;
    for (const Component& r : reconstructions)
      mesh += mesh_of(r);
    return mesh;
  }
};

namespace internal {

/// `message` with the sample numbers of one component (after "point ", "sample " or "samples ",
/// and after " and " following such a number) replaced by the input numbers `samples[j]`.
inline std::string with_input_sample_numbers(const std::string& message,
                                             const std::vector<std::size_t>& samples) {
  static const char* const prefixes[] = {"point ", "sample ", "samples "};
  std::string out;
  std::size_t i = 0;
  auto digits_at = [&](std::size_t k) {
    return k < message.size() && std::isdigit(static_cast<unsigned char>(message[k]));
  };
  // Copies the number at i, renumbered if it is a sample of the component.
  auto renumber = [&] {
    std::size_t end = i;
    while (digits_at(end))
      ++end;
    const std::string number = message.substr(i, end - i);
    // more than 18 digits: not a sample of the component (and no overflow)
    const std::size_t j = number.size() <= 18 ? std::size_t(std::stoull(number)) : samples.size();
    out += j < samples.size() ? std::to_string(samples[j]) : number;
    i = end;
  };
  while (i < message.size()) {
    bool matched = false;
    for (const char* prefix : prefixes) {
      const std::string p(prefix);
      if (message.compare(i, p.size(), p) == 0 && digits_at(i + p.size())) {
        out += p;
        i += p.size();
        renumber();
        if (message.compare(i, 5, " and ") == 0 && digits_at(i + 5)) {
          out += " and ";
          i += 5;
          renumber();
        }
        matched = true;
        break;
      }
    }
    if (!matched)
      out += message[i++];
  }
  return out;
}

/// The message of component c of `count` (its `samples`): "component c+1 of count (s samples,
/// from sample i): " and `message` with the input sample numbers.
inline std::string component_message(std::size_t c, std::size_t count,
                                     const std::vector<std::size_t>& samples,
                                     const std::string& message) {
  return "component " + std::to_string(c + 1) + " of " + std::to_string(count) + " (" +
         std::to_string(samples.size()) + " samples, from sample " +
         std::to_string(samples.front()) + "): " + with_input_sample_numbers(message, samples);
}

/// The parameter domains side by side along u, in component order, a tenth of the widest apart.
template <class Kernel>
std::vector<typename Kernel::Vector_2>
side_by_side_offsets(const std::vector<Surface_reconstruction<Kernel>>& reconstructions) {
  std::vector<Bbox_2> boxes;
  double widest = 0;
  for (const Surface_reconstruction<Kernel>& r : reconstructions) {
    Bbox_2 box = r.parameters.empty() ? Bbox_2(0, 0, 0, 0) : r.parameters.front().bbox();
    for (const typename Kernel::Point_2& q : r.parameters)
      box += q.bbox();
    boxes.push_back(box);
    widest = (std::max)(widest, box.xmax() - box.xmin());
  }
  std::vector<typename Kernel::Vector_2> offsets;
  double next = boxes.empty() ? 0 : boxes.front().xmin(); // where the next domain starts
  for (const Bbox_2& box : boxes) {
    offsets.emplace_back(next - box.xmin(), 0);
    next += box.xmax() - box.xmin() + widest / 10;
  }
  return offsets;
}

/// An observer that ignores the stages.
struct Ignore_component_stages {
  template <class Reconstruction>
  void operator()(std::size_t, Reconstruction_stage, bool, const Reconstruction&) const {}
};

} // namespace internal

/*!
\ingroup PkgDataDependentTriangulationPipeline

`reconstruct_surface_from_points()` on each of the given components of the cloud, in component
order. A cloud of one component is passed on as it is: the result is that of
`reconstruct_surface_from_points()` bit for bit. A closed component or one with holes fails as it
would alone, with its clear message; the first failing component stops the run.

The joined meshes (`Surface_component_reconstruction::triangulation()`, `parameters()`,
`remesh()`, `surface()`) keep the rule of a single reconstruction that sample i is vertex i of
the triangulation; the parameter domains of the components are laid side by side.

\tparam ConcurrencyTag as for `reconstruct_surface_from_points()`
\tparam Point_3 the point type of a CGAL kernel with exact predicates
\tparam ComponentStageObserver a callable `observer(std::size_t component, Reconstruction_stage
        stage, bool done, const Surface_reconstruction<Kernel>& result)`, called as the
        observer of `reconstruct_surface_from_points()` is, with the component's index

\param points the samples (finite, pairwise distinct, at least 3)
\param components the components of `points` that `point_cloud_components()` found (or another
       partition: every sample in exactly one component, each component's samples in increasing
       order; not checked); for one component found with k = `options.neighbours`, the
       meshless stage takes the neighbours that search found instead of querying them again
\param options the choices of each stage (`check_options()` must accept them)
\param observer told of each stage of each component
*/
template <class ConcurrencyTag = Sequential_tag, class Point_3,
          class ComponentStageObserver = internal::Ignore_component_stages>
Surface_component_reconstruction<typename Kernel_traits<Point_3>::Kernel>
reconstruct_surface_components(const std::vector<Point_3>& points,
                               Point_cloud_components components,
                               const Surface_reconstruction_options& options,
                               ComponentStageObserver observer = ComponentStageObserver()) {
  typedef typename Kernel_traits<Point_3>::Kernel Kernel;
  Surface_component_reconstruction<Kernel> result;
  result.components = std::move(components);
  result.message = check_options(options);
  if (!result.message.empty()) {
    result.status = Surface_reconstruction_status::invalid_options;
    return result;
  }
  const std::size_t count = result.components.size();
  // The neighbours the search found are the meshless stage's for a one-component cloud only (the
  // meshless stage takes them if they have its number of neighbours per sample).
  internal::Meshless_index_lists* known = count == 1 ? &result.components.neighbours : nullptr;
  if (!known)
    result.components.neighbours = internal::Meshless_index_lists();
  for (std::size_t c = 0; c < count; ++c) {
    const std::vector<std::size_t>& samples = result.components.samples[c];
    std::vector<Point_3> own;
    if (count > 1)
      for (std::size_t i : samples)
        own.push_back(points[i]);
    auto stage_observer = [&](Reconstruction_stage stage, bool done,
                              const Surface_reconstruction<Kernel>& r) {
      observer(c, stage, done, r);
    };
    result.reconstructions.push_back(internal::reconstruct_surface<ConcurrencyTag>(
        count > 1 ? own : points, options, stage_observer, known));
    const Surface_reconstruction<Kernel>& r = result.reconstructions.back();
    if (!r.success()) {
      result.status = r.status;
      result.message =
          count == 1 ? r.message : internal::component_message(c, count, samples, r.message);
      return result;
    }
  }
  result.parameter_offsets = internal::side_by_side_offsets(result.reconstructions);
  return result;
}

/*!
\ingroup PkgDataDependentTriangulationPipeline

`reconstruct_surface_components()` on the components that `point_cloud_components()` finds with
the options' `neighbours`: the meshless stage's own neighbourhood rule, so that each component's
neighbourhoods are those the whole cloud would have. Two pieces of a scan further apart than their
samples' k-th neighbours are reconstructed one by one; pieces that come closer are one component,
reconstructed as one surface (the advancing front of the boundary search may bridge the gap, or
the border rule refuses the pair as it refuses a hole).
*/
template <class ConcurrencyTag = Sequential_tag, class Point_3,
          class ComponentStageObserver = internal::Ignore_component_stages>
Surface_component_reconstruction<typename Kernel_traits<Point_3>::Kernel>
reconstruct_surface_components(const std::vector<Point_3>& points,
                               const Surface_reconstruction_options& options,
                               ComponentStageObserver observer = ComponentStageObserver()) {
  return reconstruct_surface_components<ConcurrencyTag>(
      points, point_cloud_components<ConcurrencyTag>(points, options.neighbours), options,
      observer);
}

} // namespace Data_dependent_triangulation
} // namespace CGAL

#endif // CGAL_DATA_DEPENDENT_TRIANGULATION_RECONSTRUCT_SURFACE_COMPONENTS_H
