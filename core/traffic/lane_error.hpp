#pragma once
// What goes wrong with a lane graph: its file, the lane or the node, and the fix.

#include <stdexcept>

namespace diddy::traffic {

class LaneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace diddy::traffic
