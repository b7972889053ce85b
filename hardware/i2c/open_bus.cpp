#include "i2c/open_bus.hpp"

#include "fakes/fake_bus_registry.hpp"
#include "i2c/linux_i2c_bus.hpp"

#include <stdexcept>

namespace diddy::hw {

std::shared_ptr<I2cBus> open_bus(const std::string& name) {
    if (name.starts_with("fake:")) {
        if (auto bus = fakes::find_fake_bus(name)) return bus;
        throw std::runtime_error("no fake bus '" + name + "' in this host: load fakes/fake_world.so into the same " +
                                 "host first (it makes the bus), or set bus = \"/dev/i2c-1\" on the robot");
    }
    if (!name.starts_with("/dev/")) {
        throw std::runtime_error("bus = \"" + name + "\": expected an i2c-dev device such as \"/dev/i2c-1\" or a " +
                                 "fake bus \"fake:NAME\"");
    }
    return std::make_shared<LinuxI2cBus>(name);
}

}  // namespace diddy::hw
