#include "fault_schedule.hpp"
#include "simulator_test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace diddy::simulator;
using diddy::simulator::test::make_bias;
using diddy::simulator::test::make_fault;

TEST_CASE("faults take effect in at_s order, and in the given order at equal times") {
    const FaultSchedule schedule({make_fault(30.0, "sim_mag", FaultKind::recover), make_fault(10.0, "sim_mag", FaultKind::silent),
                                  make_fault(10.0, "sim_mag", FaultKind::stuck), make_fault(0.0, "sim_accel", FaultKind::silent)});
    REQUIRE(schedule.faults().size() == 4);
    CHECK(schedule.faults()[0].sensor == "sim_accel");
    CHECK(schedule.faults()[1].kind == FaultKind::silent);  // the file's order among the two at 10 s
    CHECK(schedule.faults()[2].kind == FaultKind::stuck);
    CHECK(schedule.faults()[3].kind == FaultKind::recover);

    CHECK(schedule.count_by(0.0) == 1);
    CHECK(schedule.count_by(9.99) == 1);
    CHECK(schedule.count_by(10.0) == 3);
    CHECK(schedule.count_by(1e9) == 4);

    CHECK_FALSE(schedule.condition("sim_mag", 9.99).stuck);
    const SensorCondition at_ten = schedule.condition("sim_mag", 10.0);
    CHECK(at_ten.stuck);          // stuck came after silent
    CHECK_FALSE(at_ten.silent);   // and ended it
    CHECK_FALSE(schedule.condition("sim_mag", 30.0).stuck);  // recovered
    CHECK(schedule.condition("sim_accel", 0.0).silent);      // from the first step on
    CHECK(schedule.condition("sim_accel", 1e9).silent);      // nothing recovers it

    const FaultSchedule reversed({make_fault(10.0, "sim_mag", FaultKind::stuck), make_fault(10.0, "sim_mag", FaultKind::silent)});
    CHECK(reversed.condition("sim_mag", 10.0).silent);
    CHECK_FALSE(reversed.condition("sim_mag", 10.0).stuck);
}

TEST_CASE("a sensor's condition: the latest bias and noise, until it recovers; other sensors untouched") {
    const FaultSchedule schedule({make_bias(1.0, "mag_b", {1.0, 0.0, 0.0}), make_bias(2.0, "mag_b", {0.0, 2.0, 0.0}),
                                  make_fault(3.0, "mag_b", FaultKind::noise, 0.7), make_fault(4.0, "mag_b", FaultKind::recover),
                                  make_fault(5.0, "mag_b", FaultKind::noise, 0.0)});
    CHECK_FALSE(schedule.condition("mag_b", 0.5).bias);
    CHECK(schedule.condition("mag_b", 1.5).bias == Eigen::Vector3d(1.0, 0.0, 0.0));
    CHECK(schedule.condition("mag_b", 2.0).bias == Eigen::Vector3d(0.0, 2.0, 0.0));  // replaced, not added
    const SensorCondition noisy = schedule.condition("mag_b", 3.5);
    CHECK(noisy.noise_stddev == 0.7);
    CHECK(noisy.bias == Eigen::Vector3d(0.0, 2.0, 0.0));
    const SensorCondition recovered = schedule.condition("mag_b", 4.0);
    CHECK_FALSE(recovered.bias);
    CHECK_FALSE(recovered.noise_stddev);
    CHECK_FALSE(recovered.silent);
    CHECK(schedule.condition("mag_b", 5.0).noise_stddev == 0.0);  // a noise of 0 is a fault too: a perfect sensor

    const SensorCondition other = schedule.condition("sim_mag", 3.5);
    CHECK_FALSE(other.bias);
    CHECK_FALSE(other.noise_stddev);
}

TEST_CASE("the battery's voltage is piecewise linear in time, drained at each drain's rate, never below 0") {
    const FaultSchedule none;
    CHECK(none.battery_volts(1000.0, 12.0, 0.0) == 12.0);
    CHECK(none.battery_volts(10.0, 12.0, 0.1) == Approx(11.0));   // battery_drain_v_per_s from the first step
    CHECK(none.battery_volts(10.0, 12.0, -0.1) == Approx(13.0));  // negative charges
    CHECK(none.battery_volts(500.0, 12.0, 0.1) == 0.0);

    const FaultSchedule schedule({make_fault(40.0, "battery", FaultKind::drain, -1.0), make_fault(10.0, "battery", FaultKind::drain, 0.5),
                                  make_fault(60.0, "battery", FaultKind::recover), make_fault(20.0, "sim_mag", FaultKind::silent)});
    CHECK(schedule.battery_volts(9.0, 12.0, 0.0) == 12.0);
    CHECK(schedule.battery_volts(10.0, 12.0, 0.0) == 12.0);
    CHECK(schedule.battery_volts(14.0, 12.0, 0.0) == Approx(10.0));
    CHECK(schedule.battery_volts(34.0, 12.0, 0.0) == Approx(0.0).margin(1e-12));
    CHECK(schedule.battery_volts(39.0, 12.0, 0.0) == 0.0);         // flat: not below 0
    CHECK(schedule.battery_volts(42.0, 12.0, 0.0) == Approx(2.0));  // charging from 0, not from -3
    CHECK(schedule.battery_volts(60.0, 12.0, 0.0) == Approx(20.0));
    CHECK(schedule.battery_volts(100.0, 12.0, 0.0) == Approx(20.0));  // recovered: the configured rate, 0
    CHECK(schedule.battery_volts(70.0, 12.0, 0.5) == Approx(15.0));   // recovered to a configured rate of 0.5
}

TEST_CASE("each fault says what it does, for the log line") {
    CHECK(describe(make_fault(20.0, "sim_mag", FaultKind::silent)) == "sim_mag goes silent");
    CHECK(describe(make_fault(20.0, "sim_accel", FaultKind::stuck)) == "sim_accel sticks at its last reading");
    CHECK(describe(make_bias(1.0, "mag_b", {1.5, 0.0, -2.0})) == "mag_b reads with a bias of [1.5, 0, -2] uT");
    CHECK(describe(make_fault(1.0, "sim_accel", FaultKind::noise, 0.02)) == "sim_accel reads with noise of 0.02 m/s^2");
    CHECK(describe(make_fault(1.0, "mag_b", FaultKind::recover)) == "mag_b recovers");
    CHECK(describe(make_fault(1.0, "battery", FaultKind::drain, 0.01)) == "battery drains at 0.01 V/s");
    CHECK(describe(make_fault(1.0, "battery", FaultKind::drain, -0.5)) == "battery charges at 0.5 V/s");
    CHECK(fault_kind_from("stuck") == FaultKind::stuck);
    CHECK_FALSE(fault_kind_from("Stuck"));
}
