// `ddt reconstruct`: Hormann's pipeline from a point cloud of a disk-like surface to a
// triangulation of the samples, a regular remesh and a smooth surface.
#ifndef DDT_TOOL_RECONSTRUCT_H
#define DDT_TOOL_RECONSTRUCT_H

#include <string>
#include <vector>

namespace ddt {

/// Runs `ddt reconstruct` with the arguments after the command name; returns the exit status.
int reconstruct_command(const std::vector<std::string>& args);

} // namespace ddt

#endif // DDT_TOOL_RECONSTRUCT_H
