#pragma once
// What went wrong in a transaction, as a driver reports it: the errno (or EPROTO for a device
// that answered nonsense) and which step on which device it was.
//
//   if (std::optional<IoError> failed = board.set_motor(1, 0.5)) log(failed->text());

#include "i2c/i2c_bus.hpp"

#include <optional>
#include <string>

namespace diddy::hw {

struct IoError {
    int error = 0;     // errno value
    std::string what;  // "set motor 1 of the ThunderBorg at 0x15 on /dev/i2c-1"

    std::string text() const { return what + ": " + errno_text(error); }
};

using IoResult = std::optional<IoError>;  // nullopt: it worked

// "0x15"
std::string hex_byte(unsigned value);

}  // namespace diddy::hw
