#pragma once
// A fake bus with one fake board at its default address, a driver on it, and the transactions
// the driver sends, as hex text ("08 7F"), for byte-exact checks.

#include "boards/picoborg_rev.hpp"
#include "boards/thunderborg.hpp"
#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_picoborg_rev.hpp"
#include "fakes/fake_thunderborg.hpp"
#include "motor_control/motor_driver.hpp"
#include "motor_control/picoborg_rev_extras.hpp"
#include "motor_control/thunderborg_extras.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace diddy::hw::testing {

inline std::string hex(const std::vector<uint8_t>& bytes) {
    std::string text;
    for (uint8_t byte : bytes) {
        char part[4];
        std::snprintf(part, sizeof part, "%02X", byte);
        text += (text.empty() ? "" : " ") + std::string(part);
    }
    return text;
}

// The writes of the recorded transactions, as hex, in order.
inline std::vector<std::string> writes(const fakes::FakeI2cBus& bus) {
    std::vector<std::string> sent;
    for (const auto& transaction : bus.transactions()) {
        if (transaction.kind == fakes::Transaction::Kind::write) sent.push_back(hex(transaction.written));
    }
    return sent;
}

inline MotorSettings unramped() {
    MotorSettings settings;
    settings.slew_per_s = 0.0;
    return settings;
}

struct ThunderBorgRig {
    explicit ThunderBorgRig(MotorSettings settings = unramped())
        : fake(std::make_shared<fakes::FakeThunderBorg>()), board(bus, 0x15), extras(board),
          driver(board, extras, settings) {
        bus.attach(0x15, fake);
    }
    fakes::FakeI2cBus bus{"fake:test"};
    std::shared_ptr<fakes::FakeThunderBorg> fake;
    ThunderBorg board;
    ThunderBorgExtras extras;
    MotorDriver driver;
};

struct PicoBorgRevRig {
    explicit PicoBorgRevRig(MotorSettings settings = unramped(), bool epo_ignore = false)
        : fake(std::make_shared<fakes::FakePicoBorgRev>()), board(bus, 0x44), extras(board, epo_ignore),
          driver(board, extras, settings) {
        bus.attach(0x44, fake);
    }
    fakes::FakeI2cBus bus{"fake:test"};
    std::shared_ptr<fakes::FakePicoBorgRev> fake;
    PicoBorgRev board;
    PicoBorgRevExtras extras;
    MotorDriver driver;
};

}  // namespace diddy::hw::testing
