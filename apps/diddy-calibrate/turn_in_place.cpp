#include "turn_in_place.hpp"

#include "circle_fit.hpp"

namespace diddy::ctl {

namespace {

using SteadyClock = std::chrono::steady_clock;

// How often the coverage is judged: the fit takes some milliseconds for thousands of samples.
constexpr auto kJudgeEvery = std::chrono::milliseconds(250);
// A running fit whose samples scatter more than this about it (relative to its radius) is no
// circle yet: the first samples of a noisy sensor are a cloud, and a circle fitted through a
// cloud has its centre inside it, where the noise alone winds round and round. Counted from
// such a centre, the robot would seem to have turned before it has.
constexpr double kMaxRunningScatter = 0.1;

std::vector<calibration::PlanePoint> horizontal(const std::vector<FieldSample>& samples) {
    std::vector<calibration::PlanePoint> points;
    points.reserve(samples.size());
    for (const auto& sample : samples) points.push_back({sample.field_ut[0], sample.field_ut[1]});
    return points;
}

}  // namespace

const char* direction_name(TurnDirection direction) {
    return direction == TurnDirection::counter_clockwise ? "counter-clockwise" : "clockwise";
}

int left_percent(TurnDirection direction, int power_percent) {
    return direction == TurnDirection::counter_clockwise ? -power_percent : power_percent;
}

int right_percent(TurnDirection direction, int power_percent) { return -left_percent(direction, power_percent); }

TurnResult turn_in_place(runtime::Bus& bus, const FieldRecorder& recorder, const TurnSettings& settings) {
    TurnResult result;
    const auto began = SteadyClock::now();
    auto next_judgement = began + kJudgeEvery;
    int quarters_told = 0;
    const int left = left_percent(settings.direction, settings.power_percent);
    const int right = right_percent(settings.direction, settings.power_percent);
    for (;;) {
        publish_power(bus, recorder.newest_utime(), left, right);
        if (const int signal = wait_for_signal(settings.signals, settings.period)) {
            result.outcome = TurnResult::Outcome::interrupted;
            result.signal = signal;
            break;
        }
        const auto now = SteadyClock::now();
        if (now - recorder.last_arrival() > settings.silent_after) {
            result.outcome = TurnResult::Outcome::sensor_silent;
            break;
        }
        if (now < next_judgement) continue;
        next_judgement = now + kJudgeEvery;
        result.points = horizontal(recorder.values());
        const auto circle = calibration::fit_circle(result.points);
        if (circle) result.scatter_percent = 100.0 * circle->rms / circle->radius;
        if (circle && circle->rms <= kMaxRunningScatter * circle->radius) {
            result.coverage = calibration::turn_coverage(result.points, {circle->centre_x, circle->centre_y});
        }
        for (; settings.progress && quarters_told < 4 && result.coverage.swept_deg >= 90.0 * (quarters_told + 1);
             ++quarters_told) {
            *settings.progress << " " << 90 * (quarters_told + 1) << " deg" << std::flush;
        }
        if (result.coverage.swept_deg >= kFullTurnDeg) {
            result.outcome = TurnResult::Outcome::full_turn;
            break;
        }
        if (now - began >= settings.within) {
            result.outcome = TurnResult::Outcome::timed_out;
            break;
        }
    }
    result.points = horizontal(recorder.values());
    result.seconds = std::chrono::duration<double>(SteadyClock::now() - began).count();
    return result;
}

void brake(runtime::Bus& bus, const FieldRecorder& recorder, const TurnSettings& settings,
           std::chrono::milliseconds duration) {
    brake(bus, [&recorder] { return recorder.newest_utime(); }, settings.period, duration);
}

}  // namespace diddy::ctl
