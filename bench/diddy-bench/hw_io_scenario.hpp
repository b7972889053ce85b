#pragma once
// The Raspberry Pi drivers' I2C traffic per control step, in-process on the fakes (no bus, no
// host): 60 s of a 100 Hz control loop in simulated time. Each 10 ms step the XLoBorg driver
// reads both chips (Xloborg::read) and the ThunderBorg's motor driver gets one engine power
// (FORWARD, ROTATE_LEFT, BREAKING, ROTATE_RIGHT, changing every 2 s) and one tick, all on one
// FakeI2cBus as on the robot's /dev/i2c-1. Its counters give transactions and data bytes per
// step, the sensors' and the motor board's apart; the bus time they need follows from the
// I2C framing at 100 kHz (the Pi's default) and 400 kHz:
//   START (1 bit) + address byte (9 bits with ACK) + 9 bits per data byte + STOP (1 bit),
//   and for a write_read a repeated START (1 bit) and a second address byte (9 bits).
// The kernel's per-transaction overhead on the Pi (ioctl, the controller's interrupt, clock
// stretching) is not in it: it cannot be measured without the Pi.

#include "bench_setup.hpp"

#include <cstdint>
#include <vector>

namespace diddy::bench {

struct HwIoTraffic {
    double transactions_per_step = 0;  // mean over the steps
    double write_reads_per_step = 0;   // of them, combined write-reads (one more address byte)
    double bytes_per_step = 0;         // data bytes, the address bytes not counted
    std::vector<double> bits;          // per step: the bits on the wire by the framing above
};

struct HwIoMeasurement {
    double seconds = 0;           // simulated
    int64_t step_us = 0;          // the control period
    int64_t steps = 0;
    HwIoTraffic sensors, motors;  // the XLoBorg's two chips; the ThunderBorg
    int64_t io_errors = 0;        // any is a fault of the fakes or drivers: the figures are then suspect
};

HwIoMeasurement measure_hw_io(const BenchOptions& options);

// Microseconds the bits take at `clock_hz`.
inline double bus_time_us(double bits, double clock_hz) { return bits / clock_hz * 1e6; }

}  // namespace diddy::bench
