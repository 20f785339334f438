// The `ddt fit` subcommand: a Clough-Tocher spline through the given data, evaluated on request.
#ifndef DDT_TOOL_FIT_H
#define DDT_TOOL_FIT_H

#include <string>
#include <vector>

namespace ddt {

/// Runs `ddt fit` with the arguments after "fit"; returns the exit status. Bad usage or input
/// throws Input_error.
int fit_command(const std::vector<std::string>& args);

} // namespace ddt

#endif // DDT_TOOL_FIT_H
