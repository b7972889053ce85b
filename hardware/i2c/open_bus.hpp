#pragma once
// The bus a driver's `bus` setting names: "/dev/i2c-N" (Linux i2c-dev) or "fake:NAME", the
// fake bus a fake world component made in the same host (hardware/fakes/fake_bus_registry.hpp).

#include "i2c/i2c_bus.hpp"

#include <memory>
#include <string>

namespace diddy::hw {

// Throws std::runtime_error with the value and the fix when the bus cannot be opened.
std::shared_ptr<I2cBus> open_bus(const std::string& name);

}  // namespace diddy::hw
