#pragma once
// The fake buses of this process, by name: the fake world component creates "fake:robot" and
// attaches its fake chips and board; a driver in the same host configured with
// bus = "fake:robot" finds it here. The registry and the fakes' code live in one shared
// library (libdiddy_hw_fakes.so) that every user links, so a bus outlives the component that
// made it for as long as a driver still holds it, and no component's unload takes code
// another component still runs.

#include "fakes/fake_i2c_bus.hpp"

#include <memory>
#include <string>
#include <vector>

namespace diddy::hw::fakes {

// The bus named `name` ("fake:robot"), made when none is there yet.
std::shared_ptr<FakeI2cBus> make_or_find_fake_bus(const std::string& name);
// The bus named `name`, or nullptr when no component of this process has made it.
std::shared_ptr<FakeI2cBus> find_fake_bus(const std::string& name);
// Forgets the bus (its users keep theirs); the next make_or_find makes a new one.
void forget_fake_bus(const std::string& name);
// In alphabetical order.
std::vector<std::string> fake_bus_names();

}  // namespace diddy::hw::fakes
