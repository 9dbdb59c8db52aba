#pragma once

#include <string_view>

namespace rinscal {

// Files of resources/ compiled into core (defaults that must work with no
// installation), by their path under resources/, e.g. "paths/table2.json".
// Throws std::out_of_range for an unknown name.
std::string_view embedded_resource(std::string_view name);

}  // namespace rinscal
