#pragma once
// How the fakes' tests talk to a fake device: through its bus, byte by byte, as a driver does.

#include "fakes/fake_i2c_bus.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

namespace diddy::hw::fakes::testing {

// One write transaction: a register address or a command, then its values.
inline void write_bytes(FakeI2cBus& bus, uint8_t address, const std::vector<uint8_t>& bytes) {
    REQUIRE(bus.write(address, bytes) == 0);
}

// `count` registers from `first`: the address written, a repeated start, the read, as the
// XLoBorg's chips are read.
inline std::vector<uint8_t> read_registers(FakeI2cBus& bus, uint8_t address, uint8_t first, size_t count) {
    std::vector<uint8_t> into(count);
    const std::vector<uint8_t> register_address{first};
    REQUIRE(bus.write_read(address, register_address, into) == 0);
    return into;
}

inline uint8_t read_register(FakeI2cBus& bus, uint8_t address, uint8_t reg) {
    return read_registers(bus, address, reg, 1)[0];
}

// A motor board's GET: the command byte alone, then a separate read, as PiBorg's libraries do.
inline std::vector<uint8_t> board_reply(FakeI2cBus& bus, uint8_t address, uint8_t command, size_t count) {
    write_bytes(bus, address, {command});
    std::vector<uint8_t> into(count);
    REQUIRE(bus.read(address, into) == 0);
    return into;
}

using Bytes = std::vector<uint8_t>;

}  // namespace diddy::hw::fakes::testing
