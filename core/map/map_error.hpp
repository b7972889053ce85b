#pragma once
// What is wrong with a map: the file, the YAML line or the pixel, and what to do about it.
// Every error of the map library is one, so a caller (the simulator, diddy-ctl) catches one
// type and stops the run with its message.

#include <stdexcept>

namespace diddy::map {

class MapError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace diddy::map
