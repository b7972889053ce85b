// The fused estimator's steps against values computed by hand (python, from the equations of
// fused_estimator.hpp: the process model drives the speed after the motor model and turns the
// bearing at the commanded rate; the accelerometer measures a + b; the compass the bearing) and
// against a small independent Eigen computation of F P F^T + Q written from those equations.

#include "fused_estimator.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace diddy::pathfinder;
using Index = FusedEstimator::Index;

namespace {

constexpr double kPi = std::numbers::pi;
double rad(double degrees) { return degrees * kPi / 180.0; }

// The values the hand computations below were made with, whatever the defaults become.
FusedSettings hand() {
    FusedSettings settings;
    settings.motor.speed_mps = {{100.0}, {0.08}};
    settings.motor.rotation_dps = {{100.0}, {23.0}};
    settings.motor.acceleration_mps2 = 0.01;
    settings.motor.braking_mps2 = 0.04;
    settings.motor.time_constant_s = 0.1;
    settings.accel_noise_mps2 = 0.0075;
    settings.compass_noise_deg = 2.0;
    settings.start_position_sd_m = 0.01;
    settings.accel_bias_sd_mps2 = 0.3;
    settings.accel_bias_drift_mps2 = 0.0005;
    settings.speed_scale_sd = 0.03;
    settings.model_acceleration_sd_mps2 = 0.003;
    settings.turn_rate_sd_dps = 1.0;
    settings.turn_rate_sd_share = 0.05;
    settings.slip_sd_m = 0.002;
    settings.still_speed_mps = 0.002;
    settings.still_spread_mps2 = 0.05;
    settings.still_after_us = 300'000;
    return settings;
}

// A filter in a known state with a known (diagonal but for px-bearing) covariance.
FusedEstimator known(double bearing_deg, double speed, double accel, double bias = 0.1, double scale = 1.0) {
    FusedEstimator filter(StartPose{}, hand());
    FusedEstimator::Saved saved;
    saved.state = FusedEstimator::Vector::Zero();  // any further state (the motors' field) 0
    saved.state[Index::px] = 1.0;
    saved.state[Index::py] = 2.0;
    saved.state[Index::bearing] = rad(bearing_deg);
    saved.state[Index::speed] = speed;
    saved.state[Index::accel] = accel;
    saved.state[Index::bias] = bias;
    saved.state[Index::scale] = scale;
    saved.covariance = FusedEstimator::Matrix::Identity() * 1e-3;  // the further states' variance
    saved.covariance(Index::px, Index::px) = 1e-4;
    saved.covariance(Index::py, Index::py) = 2e-4;
    saved.covariance(Index::bearing, Index::bearing) = 3e-4;
    saved.covariance(Index::speed, Index::speed) = 4e-6;
    saved.covariance(Index::accel, Index::accel) = 5e-6;
    saved.covariance(Index::bias, Index::bias) = 0.01;
    saved.covariance(Index::scale, Index::scale) = 9e-4;
    saved.covariance(Index::px, Index::bearing) = saved.covariance(Index::bearing, Index::px) = 1e-5;
    saved.bearing_known = true;
    filter.restore(saved, 0);
    return filter;
}

// One step of h of the process model's Jacobian and noise, from the equations:
//   px += (v + a h/2) h sin(b + w h/2), py += ... cos, b += w h, v += a h, a = model(v, s T).
struct Step {
    FusedEstimator::Matrix f = FusedEstimator::Matrix::Identity();
    FusedEstimator::Matrix q = FusedEstimator::Matrix::Zero();
};

Step step_of(double h, double bearing, double v, double a, double turn_rate, double per_speed, double per_scale,
             bool driving) {
    const FusedSettings settings = hand();
    const double mid = bearing + turn_rate * h / 2.0;
    const double d = (v + a * h / 2.0) * h;
    Step step;
    step.f(Index::px, Index::bearing) = d * std::cos(mid);
    step.f(Index::py, Index::bearing) = -d * std::sin(mid);
    step.f(Index::px, Index::speed) = h * std::sin(mid);
    step.f(Index::py, Index::speed) = h * std::cos(mid);
    step.f(Index::px, Index::accel) = h * h / 2.0 * std::sin(mid);
    step.f(Index::py, Index::accel) = h * h / 2.0 * std::cos(mid);
    step.f(Index::speed, Index::accel) = h;
    step.f(Index::accel, Index::accel) = 0.0;
    step.f(Index::accel, Index::speed) = per_speed;
    step.f(Index::accel, Index::scale) = per_scale;
    const double turn_sd = rad(settings.turn_rate_sd_dps) + settings.turn_rate_sd_share * std::abs(turn_rate);
    step.q(Index::bearing, Index::bearing) = turn_sd * turn_sd * h;
    step.q(Index::accel, Index::accel) = 0.003 * 0.003;
    step.q(Index::bias, Index::bias) = 0.0005 * 0.0005 * h;
    if (driving) step.q(Index::px, Index::px) = step.q(Index::py, Index::py) = 0.002 * 0.002 * h;
    return step;
}

void check_close(const FusedEstimator::Matrix& actual, const FusedEstimator::Matrix& expected) {
    for (int i = 0; i < FusedEstimator::kStates; ++i) {
        for (int j = 0; j < FusedEstimator::kStates; ++j) {
            CAPTURE(i, j);
            CHECK(actual(i, j) == Approx(expected(i, j)).epsilon(1e-12).margin(1e-18));
        }
    }
}

}  // namespace

TEST_CASE("fused: one 10 ms prediction speeding up and turning, by hand", "[fused]") {
    // (100, 50): common 75 % -> 0.06 m/s, differential 25 % -> 5.75 deg/s clockwise.
    FusedEstimator filter = known(30.0, 0.05, 0.004);
    const FusedEstimator::Matrix p0 = filter.covariance();
    filter.predict(0.01, {100.0, 50.0});
    const FusedEstimator::Vector& x = filter.state();
    // mid bearing 30 + 5.75 * 0.005 deg, distance (0.05 + 0.004 * 0.005) * 0.01 = 0.0005002 m
    CHECK(x[Index::px] == Approx(1.0002503173334651).epsilon(1e-14));
    CHECK(x[Index::py] == Approx(2.0004330603567251).epsilon(1e-14));
    CHECK(filter.estimate().bearing_deg == Approx(30.0575).epsilon(1e-14));
    CHECK(x[Index::speed] == Approx(0.05004).epsilon(1e-14));
    // 0.05 heading for 0.06: (0.06 - 0.05) / 0.1 = 0.1 > the 0.01 limit: the model's 0.01.
    CHECK(x[Index::accel] == 0.01);
    CHECK(x[Index::bias] == 0.1);
    CHECK(x[Index::scale] == 1.0);

    const FusedEstimator::Matrix& p = filter.covariance();
    // Written out: px's variance takes the bearing's, speed's and acceleration's through F, + slip.
    CHECK(p(Index::px, Index::px) == Approx(0.00010004881764651948).epsilon(1e-12));
    CHECK(p(Index::bearing, Index::bearing) == Approx(0.00030504950969768309).epsilon(1e-12));
    CHECK(p(Index::speed, Index::speed) == Approx(4.0005e-06).epsilon(1e-12));
    CHECK(p(Index::accel, Index::accel) == Approx(9e-6).epsilon(1e-12));  // the model's anew: only Q
    CHECK(p(Index::speed, Index::accel) == 0.0);
    CHECK(p(Index::bias, Index::bias) == Approx(0.01 + 2.5e-9).epsilon(1e-14));
    // All of it against F P F^T + Q.
    const Step step = step_of(0.01, rad(30.0), 0.05, 0.004, rad(5.75), 0.0, 0.0, true);
    check_close(p, step.f * p0 * step.f.transpose() + step.q);
    CHECK(p.isApprox(p.transpose(), 0.0));
}

TEST_CASE("fused: one 10 ms prediction within the lag, by hand", "[fused]") {
    // Heading north at 0.0795 for 0.08: within time_constant of the target, a = (0.08 - 0.0795) / 0.1
    // = 0.005, d a / d v = -10, d a / d s = 0.08 / 0.1 = 0.8.
    FusedEstimator filter = known(0.0, 0.0795, 0.0);
    const FusedEstimator::Matrix p0 = filter.covariance();
    filter.predict(0.01, {100.0, 100.0});
    const FusedEstimator::Vector& x = filter.state();
    CHECK(x[Index::px] == Approx(1.0).epsilon(1e-15));
    CHECK(x[Index::py] == Approx(2.000795).epsilon(1e-14));
    CHECK(x[Index::speed] == 0.0795);
    CHECK(x[Index::accel] == Approx(0.005).epsilon(1e-12));
    const FusedEstimator::Matrix& p = filter.covariance();
    // a' = -10 v + 0.8 s: 100 * 4e-6 + 0.64 * 9e-4 + Q 9e-6
    CHECK(p(Index::accel, Index::accel) == Approx(4e-4 + 5.76e-4 + 9e-6).epsilon(1e-12));
    CHECK(p(Index::accel, Index::scale) == Approx(0.8 * 9e-4).epsilon(1e-12));
    CHECK(p(Index::accel, Index::speed) == Approx(-10.0 * 4e-6).epsilon(1e-12));
    CHECK(p(Index::py, Index::speed) == Approx(0.01 * 4e-6 + 0.01 * 0.01 / 2.0 * 0.01 * 5e-6).epsilon(1e-12));
    const Step step = step_of(0.01, 0.0, 0.0795, 0.0, 0.0, -10.0, 0.8, true);
    check_close(p, step.f * p0 * step.f.transpose() + step.q);
}

TEST_CASE("fused: a longer interval is integrated in steps of at most 10 ms", "[fused]") {
    FusedEstimator once = known(30.0, 0.05, 0.004);
    FusedEstimator twice = known(30.0, 0.05, 0.004);
    once.predict(0.02, {100.0, 50.0});
    twice.predict(0.01, {100.0, 50.0});
    twice.predict(0.01, {100.0, 50.0});
    for (int i = 0; i < FusedEstimator::kStates; ++i) {
        CAPTURE(i);
        CHECK(test::same_bits(once.state()[i], twice.state()[i]));
    }
    CHECK(once.covariance() == twice.covariance());
    // Standing and told nothing: nothing moves and the position does not get less sure by slip.
    FusedEstimator standing = known(30.0, 0.0, 0.0);
    standing.predict(1.0, {0.0, 0.0});
    CHECK(standing.state()[Index::px] == 1.0);
    CHECK(standing.state()[Index::speed] == 0.0);
    // (The model's acceleration noise, through v, adds 1e-9; slip would have added 4e-6.)
    CHECK(standing.covariance()(Index::px, Index::px) >= 1e-4);
    CHECK(standing.covariance()(Index::px, Index::px) < 1e-4 + 1e-8);
}

TEST_CASE("fused: a bearing update takes the Kalman gain's share of the innovation", "[fused]") {
    FusedEstimator filter = known(30.0, 0.05, 0.0);
    filter.update_bearing(35.0);
    // K = P_bb / (P_bb + R) = 3e-4 / (3e-4 + (2 deg)^2) = 0.19756732987158337; px is correlated with it.
    CHECK(filter.estimate().bearing_deg == Approx(30.987836649357913).epsilon(1e-13));
    CHECK(filter.state()[Index::px] == Approx(1.0005747000667722).epsilon(1e-14));
    CHECK(filter.state()[Index::py] == 2.0);
    CHECK(filter.state()[Index::speed] == 0.05);
    const FusedEstimator::Matrix& p = filter.covariance();
    CHECK(p(Index::bearing, Index::bearing) == Approx(0.00024072980103852497).epsilon(1e-12));  // P R / (P + R)
    CHECK(p(Index::px, Index::px) == Approx(9.9934144223376144e-05).epsilon(1e-12));  // P_xx - P_xb^2 / S
    CHECK(p(Index::py, Index::py) == 2e-4);
    CHECK(p(Index::bias, Index::bias) == 0.01);
}

TEST_CASE("fused: the first bearing sets the bearing outright", "[fused]") {
    FusedEstimator filter(StartPose{}, hand());  // the start bearing, 90, is a guess
    CHECK(filter.covariance()(Index::bearing, Index::bearing) == Approx(kPi * kPi));
    filter.update_bearing(200.0);
    CHECK(filter.estimate().bearing_deg == Approx(200.0).epsilon(1e-14));
    CHECK(filter.covariance()(Index::bearing, Index::bearing) == Approx(rad(2.0) * rad(2.0)).epsilon(1e-14));
    CHECK(filter.estimate().uncertainty->bearing_sd_deg == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("fused: a bearing update takes the short way across north", "[fused]") {
    SECTION("359 then 3: half way is 1") {
        FusedEstimator filter(StartPose{}, hand());
        filter.update_bearing(359.0);
        filter.update_bearing(3.0);  // P_bb = R: K = 1/2 of +4 degrees
        CHECK(filter.estimate().bearing_deg == Approx(1.0).epsilon(1e-12));
        CHECK(filter.state()[Index::bearing] == Approx(rad(1.0)).epsilon(1e-12));
        CHECK(filter.covariance()(Index::bearing, Index::bearing) == Approx(rad(2.0) * rad(2.0) / 2.0).epsilon(1e-12));
    }
    SECTION("1 then 357: half way is 359") {
        FusedEstimator filter(StartPose{}, hand());
        filter.update_bearing(1.0);
        filter.update_bearing(357.0);
        CHECK(filter.estimate().bearing_deg == Approx(359.0).epsilon(1e-12));
        CHECK(filter.state()[Index::bearing] < 2.0 * kPi);
    }
}

TEST_CASE("fused: an acceleration update moves accel and bias by their shares", "[fused]") {
    FusedEstimator filter(StartPose{}, hand());  // P_aa 1e-6, P_bias 0.3^2, R 0.0075^2
    filter.update_acceleration(0.2);
    // S = 1e-6 + 0.09 + 5.625e-5; K_a = 1e-6 / S, K_b = 0.09 / S.
    CHECK(filter.state()[Index::accel] == Approx(2.2208095405977866e-06).epsilon(1e-12));
    CHECK(filter.state()[Index::bias] == Approx(0.19987285865380078).epsilon(1e-13));
    CHECK(filter.state()[Index::speed] == 0.0);
    const FusedEstimator::Matrix& p = filter.covariance();
    CHECK(p(Index::bias, Index::bias) == Approx(5.7213605789641075e-05).epsilon(1e-10));
    CHECK(p(Index::accel, Index::bias) == Approx(-9.9936429326900398e-07).epsilon(1e-10));
    CHECK(p(Index::accel, Index::accel) == Approx(9.9998889595229692e-07).epsilon(1e-10));
    CHECK(p(Index::speed, Index::speed) == 1e-6);
}

TEST_CASE("fused: a zero-velocity update pulls speed and acceleration to 0", "[fused]") {
    FusedEstimator filter = known(30.0, 0.01, 0.002);
    filter.update_zero_velocity();
    // K_v = 4e-6 / (4e-6 + 0.0005^2), K_a = 5e-6 / (5e-6 + 0.0005^2)
    CHECK(filter.state()[Index::speed] == Approx(0.01 * 0.25 / 4.25).epsilon(1e-12));
    CHECK(filter.state()[Index::accel] == Approx(0.002 * 0.25 / 5.25).epsilon(1e-12));
    CHECK(filter.covariance()(Index::speed, Index::speed) == Approx(4e-6 * 2.5e-7 / 4.25e-6).epsilon(1e-12));
}

TEST_CASE("fused: within the lag the acceleration is not compared; speeding up it is", "[fused]") {
    const Sample group{10'000, std::nullopt, 0.5};
    SECTION("cruising") {
        FusedEstimator applied = known(0.0, 0.0795, 0.0);
        FusedEstimator predicted = known(0.0, 0.0795, 0.0);
        applied.apply(group, {100.0, 100.0});
        predicted.predict(0.01, {100.0, 100.0});
        CHECK(applied.state() == predicted.state());
    }
    SECTION("speeding up") {
        FusedEstimator applied = known(0.0, 0.02, 0.01);
        FusedEstimator predicted = known(0.0, 0.02, 0.01);
        applied.apply(group, {100.0, 100.0});
        predicted.predict(0.01, {100.0, 100.0});
        CHECK(applied.state()[Index::bias] > predicted.state()[Index::bias] + 0.1);
    }
}

TEST_CASE("fused: driving, the compass is expected turned by the motors' field", "[fused]") {
    // u = D_left * left% + D_right * right% over H (body x, y); the compass reads
    // b + u_y cos b - u_x sin b, whose derivatives are 1 - u_y sin b - u_x cos b by b and
    // -sin b * side%, cos b * side% by each side's field.
    FusedEstimator filter = known(30.0, 0.05, 0.0);
    FusedEstimator::Saved saved = filter.save();
    saved.state[Index::left_field_x] = 0.02;
    saved.state[Index::left_field_y] = 0.01;
    saved.state[Index::right_field_x] = 0.03;
    saved.state[Index::right_field_y] = -0.01;
    filter.restore(saved, 0);
    const double b = rad(30.0);
    const double to_deg = 180.0 / kPi;

    SECTION("the reading the field explains changes nothing") {
        filter.set_power({100.0, 100.0});  // u = (0.05, 0)
        filter.update_bearing(30.0 - 0.05 * std::sin(b) * to_deg);
        CHECK(filter.state()[Index::bearing] == Approx(b).epsilon(1e-12));
        CHECK(filter.state()[Index::left_field_x] == Approx(0.02).epsilon(1e-12));
        filter.set_power({50.0, 0.0});  // u = (0.01, 0.005)
        filter.update_bearing(30.0 + (0.005 * std::cos(b) - 0.01 * std::sin(b)) * to_deg);
        CHECK(filter.state()[Index::bearing] == Approx(b).epsilon(1e-12));
        filter.set_power({0.0, 0.0});  // standing, no current: the compass is the bearing
        filter.update_bearing(30.0);
        CHECK(filter.state()[Index::bearing] == Approx(b).epsilon(1e-12));
        CHECK(filter.state()[Index::right_field_y] == Approx(-0.01).epsilon(1e-12));
    }
    SECTION("one degree more: the gain's shares go to the bearing and the fields") {
        filter.set_power({100.0, 100.0});
        const FusedEstimator::Matrix p = filter.covariance();
        const double h_b = 1.0 - 0.0 * std::sin(b) - 0.05 * std::cos(b);
        const double h_x = -std::sin(b);
        const double h_y = std::cos(b);
        const double r = rad(2.0) * rad(2.0);
        const double s = h_b * h_b * p(Index::bearing, Index::bearing) + 2.0 * (h_x * h_x + h_y * h_y) * 1e-3 + r;
        const double innovation = rad(1.0);
        filter.update_bearing(30.0 - 0.05 * std::sin(b) * to_deg + 1.0);
        CHECK(filter.state()[Index::bearing] == Approx(b + p(Index::bearing, Index::bearing) * h_b / s * innovation).epsilon(1e-10));
        CHECK(filter.state()[Index::px] == Approx(1.0 + p(Index::px, Index::bearing) * h_b / s * innovation).epsilon(1e-12));
        CHECK(filter.state()[Index::left_field_x] == Approx(0.02 + 1e-3 * h_x / s * innovation).epsilon(1e-10));
        CHECK(filter.state()[Index::right_field_y] == Approx(-0.01 + 1e-3 * h_y / s * innovation).epsilon(1e-10));
        CHECK(filter.covariance()(Index::bearing, Index::bearing) ==
              Approx(p(Index::bearing, Index::bearing) * (1.0 - p(Index::bearing, Index::bearing) * h_b * h_b / s)).epsilon(1e-10));
    }
}

namespace {

// 100 Hz groups of a compass at 90 and an accelerometer reading offset + noise(spread) + wobble.
struct StillRun {
    FusedEstimator filter{StartPose{}, hand()};
    int64_t utime = 0;
    std::mt19937_64 random{7};

    void run(double seconds, const CommandedPower& power, double offset, double spread, double wobble = 0.0) {
        std::uniform_real_distribution<double> noise(-spread / 2.0, spread / 2.0);
        const int steps = static_cast<int>(std::lround(seconds * 100.0));
        for (int i = 0; i < steps; ++i) {
            const double x = offset + noise(random) + (i % 2 == 0 ? wobble / 2.0 : -wobble / 2.0);
            filter.apply({utime, 90.0, x}, power);
            utime += 10'000;
        }
    }
};

}  // namespace

TEST_CASE("fused: standing still, engines off, the filter learns the accelerometer's offset", "[fused]") {
    StillRun still;
    FusedEstimator::Saved moving_slowly = still.filter.save();  // the start's covariance
    moving_slowly.state[Index::speed] = 0.0015;                  // below still_speed_mps: stopping
    moving_slowly.bearing_known = true;
    still.filter.restore(moving_slowly, std::nullopt);
    // The first group starts the wait: 300 ms later, at the 31st group, the first update.
    still.run(0.30, {0.0, 0.0}, 0.17, 0.02);
    CHECK(still.filter.zero_velocity_updates() == 0);
    still.run(0.01, {0.0, 0.0}, 0.17, 0.02);
    CHECK(still.filter.zero_velocity_updates() == 1);
    still.run(3.0, {0.0, 0.0}, 0.17, 0.02);
    CHECK(still.filter.zero_velocity_updates() == 301);
    CHECK(std::abs(still.filter.state()[Index::speed]) < 1e-5);
    CHECK(std::abs(still.filter.state()[Index::accel]) < 1e-4);
    CHECK(still.filter.state()[Index::bias] == Approx(0.17).margin(0.002));
    CHECK(std::sqrt(still.filter.covariance()(Index::speed, Index::speed)) < 0.0005);
    CHECK(std::sqrt(still.filter.covariance()(Index::bias, Index::bias)) < 0.001);
    CHECK(still.filter.estimate().velocity_mps == still.filter.state()[Index::speed]);

    SECTION("turning in place counts as standing (both sides opposite)") {
        const uint64_t before = still.filter.zero_velocity_updates();
        still.run(1.0, {-100.0, 100.0}, 0.17, 0.02);
        CHECK(still.filter.zero_velocity_updates() == before + 100);
    }
    SECTION("a push restarts the wait") {
        const uint64_t before = still.filter.zero_velocity_updates();
        still.run(0.01, {0.0, 0.0}, 0.17 + 0.2, 0.0);
        still.run(0.30, {0.0, 0.0}, 0.17, 0.02);
        CHECK(still.filter.zero_velocity_updates() == before);  // not within still_after_us of it
        // The push is noticed at once, and a still window starts with the sample after it:
        // 310 ms after the push, the first update again.
        still.run(0.01, {0.0, 0.0}, 0.17, 0.02);
        CHECK(still.filter.zero_velocity_updates() == before + 1);
    }
}

TEST_CASE("fused: no zero-velocity update while the power is on", "[fused]") {
    StillRun run;
    run.run(3.0, {100.0, 100.0}, 0.17, 0.02);
    CHECK(run.filter.zero_velocity_updates() == 0);
    CHECK(run.filter.state()[Index::speed] > 0.02);  // the model drives it
}

TEST_CASE("fused: no zero-velocity update while the acceleration varies more than still_spread_mps2", "[fused]") {
    SECTION("0.06 apart: not still") {
        StillRun run;
        run.run(3.0, {0.0, 0.0}, 0.17, 0.0, 0.06);
        CHECK(run.filter.zero_velocity_updates() == 0);
    }
    SECTION("0.04 apart: still") {
        StillRun run;
        run.run(3.0, {0.0, 0.0}, 0.17, 0.0, 0.04);
        CHECK(run.filter.zero_velocity_updates() == 300 - 30);
    }
}
