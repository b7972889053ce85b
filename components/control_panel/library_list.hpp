#pragma once
// The component libraries the page offers to install: the .so files in the given directories
// and in their subdirectories one level down (build/components/hw/ beside build/components/).

#include <set>
#include <string>

namespace diddy::panel {

// Absolute paths, sorted; directories that do not exist or cannot be read are skipped.
std::set<std::string> component_libraries(const std::set<std::string>& directories);

}  // namespace diddy::panel
