#pragma once
// What turns a true reading into what a sensor reports: a constant bias, Gaussian noise and
// dropped samples. Every draw comes from the generator the caller passes, so one seeded
// generator makes a whole run repeat.

#include <Eigen/Core>

#include <optional>
#include <random>
#include <utility>

namespace diddy::simulator {

struct NoiseParameters {
    double stddev = 0.0;                          // per axis, in the sensor's unit
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();
    double dropout = 0.0;                         // probability that a sample is not published
};

class SensorNoise {
public:
    explicit SensorNoise(NoiseParameters parameters) : parameters_(std::move(parameters)) {}

    // The reading as reported, or nothing when the sample drops out. Draws the same number
    // of values whether or not it drops, so dropout does not shift the noise of later samples.
    std::optional<Eigen::Vector3d> corrupt(const Eigen::Vector3d& truth, std::mt19937_64& random) const;

    const NoiseParameters& parameters() const { return parameters_; }

private:
    NoiseParameters parameters_;
};

}  // namespace diddy::simulator
