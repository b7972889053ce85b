#include "calibration_report.hpp"

#include "calibration_setup.hpp"

#include <fmt/format.h>

#include <cmath>

namespace diddy::ctl {

namespace {

constexpr const char* kZNote = "a turn on the flat cannot find it; the bearing does not use it";

std::string soft_iron_text(const FitReport& report) {
    const auto& fit = report.fit;
    if (!report.soft_iron_asked) return "not fitted (--hard-iron-only): 1, 1";
    if (!fit.soft_iron) return "no ellipse fits the samples: hard iron only, scale 1, 1";
    return fmt::format("x {:.4f}, y {:.4f} (semi-axes {:.2f} and {:.2f} uT)", fit.scale_x, fit.scale_y,
                       fit.ellipse->semi_axis_x, fit.ellipse->semi_axis_y);
}

std::string turns_text(const FitReport& report) {
    if (report.turns.size() == 2) return "a full turn each way, each swept at least";
    if (report.turns.size() == 1) return report.turns.front().direction + " only (--one-way), swept";
    return "swept";
}

nlohmann::json turn_json(const TurnFit& turn) {
    return {{"direction", turn.direction},
            {"left_percent", turn.left_percent},
            {"right_percent", turn.right_percent},
            {"samples", turn.samples},
            {"seconds", turn.seconds},
            {"swept_deg", turn.swept_deg},
            {"offset_ut", {turn.offset_x, turn.offset_y}},
            {"rms_ut", turn.rms_ut}};
}

}  // namespace

void add_motor_field(FitReport& report) {
    report.motor_field_ut.reset();
    report.turns_rms_ut.reset();
    if (report.turns.size() != 2) return;
    const auto& counter_clockwise = report.turns[0];
    const auto& clockwise = report.turns[1];
    report.motor_field_ut = std::array<double, 2>{(counter_clockwise.offset_x - clockwise.offset_x) / 2.0,
                                                  (counter_clockwise.offset_y - clockwise.offset_y) / 2.0};
    double squares = 0.0;
    std::size_t samples = 0;
    for (const auto& turn : report.turns) {
        squares += turn.rms_ut * turn.rms_ut * static_cast<double>(turn.samples);
        samples += turn.samples;
    }
    if (samples > 0) report.turns_rms_ut = std::sqrt(squares / static_cast<double>(samples));
}

void print_fit(std::ostream& out, const FitReport& report) {
    const auto& fit = report.fit;
    const auto& result = report.result;
    out << fmt::format("fit of {}: {} samples, {} {:.0f} deg around the centre, largest gap {:.1f} deg\n",
                       report.sensor, fit.samples, turns_text(report), fit.coverage.swept_deg,
                       fit.coverage.largest_gap_deg)
        << fmt::format("  hard-iron offset  x {:+.3f} uT, y {:+.3f} uT; z stays {:+.3f} uT ({})\n", result.offset_ut[0],
                       result.offset_ut[1], result.offset_ut[2], kZNote)
        << fmt::format("  soft-iron scale   {}\n", soft_iron_text(report))
        << fmt::format("  field radius      {:.2f} uT (the horizontal field)\n", fit.radius)
        << fmt::format("  RMS residual      {:.3f} uT, {:.1f} % of the radius", fit.rms, fit.rms_percent());
    if (report.turns_rms_ut && fit.radius > 0.0) {
        out << fmt::format("; about each turn's own centre {:.3f} uT, {:.1f} % (the rest is the motors' field)",
                           *report.turns_rms_ut, 100.0 * *report.turns_rms_ut / fit.radius);
    }
    out << "\n";
    if (report.motor_field_ut) {
        const auto& counter_clockwise = report.turns[0];
        const auto& clockwise = report.turns[1];
        const auto& field = *report.motor_field_ut;
        out << fmt::format("  turns' centres    {} x {:+.3f}, y {:+.3f} uT; {} x {:+.3f}, y {:+.3f} uT\n",
                           counter_clockwise.direction, counter_clockwise.offset_x, counter_clockwise.offset_y,
                           clockwise.direction, clockwise.offset_x, clockwise.offset_y)
            << fmt::format("  their difference  x {:+.3f}, y {:+.3f} uT: twice the motors' field, which the offset "
                           "above holds none of\n",
                           2.0 * field[0], 2.0 * field[1])
            << fmt::format("  the motors' field at {} %: ({:+.3f}, {:+.3f}) uT turning {}, the opposite {}\n",
                           report.power_percent, field[0], field[1], counter_clockwise.direction, clockwise.direction);
    } else if (report.turns.size() == 1) {
        out << fmt::format("  motors' field     not measured (--one-way): the offset holds the field the motors "
                           "make turning {} at {} %\n",
                           report.turns.front().direction, report.power_percent);
    }
    if (report.verdict.good) {
        out << "  verdict           good\n";
        return;
    }
    out << "  verdict           poor:\n";
    for (const auto& problem : report.verdict.problems) out << "    - " << problem << "\n";
}

nlohmann::json fit_json(const FitReport& report) {
    const auto& fit = report.fit;
    const auto& result = report.result;
    nlohmann::json out = {
        {"sensor", report.sensor},
        {"samples", fit.samples},
        {"swept_deg", fit.coverage.swept_deg},
        {"largest_gap_deg", fit.coverage.largest_gap_deg},
        {"offset_ut", {result.offset_ut[0], result.offset_ut[1], result.offset_ut[2]}},
        {"scale", {result.scale[0], result.scale[1], result.scale[2]}},
        {"soft_iron", fit.soft_iron},
        {"radius_ut", fit.radius},
        {"rms_ut", fit.rms},
        {"rms_percent", fit.rms_percent()},
        {"circle", {{"centre_ut", {fit.circle.centre_x, fit.circle.centre_y}},
                    {"radius_ut", fit.circle.radius},
                    {"rms_ut", fit.circle.rms}}},
        {"z", kZNote},
        {"verdict", report.verdict.good ? "good" : "poor"},
        {"problems", report.verdict.problems},
        {"power_percent", report.power_percent},
        {"one_way", report.turns.size() == 1},
        {"turns", nlohmann::json::array()},
        {"motor_field_ut", nullptr}};
    for (const auto& turn : report.turns) out["turns"].push_back(turn_json(turn));
    if (report.motor_field_ut) out["motor_field_ut"] = {(*report.motor_field_ut)[0], (*report.motor_field_ut)[1]};
    out["turns_rms_ut"] = report.turns_rms_ut ? nlohmann::json(*report.turns_rms_ut) : nlohmann::json(nullptr);
    return out;
}

toml::table fit_provenance(const FitReport& report, const std::string& command, bool forced) {
    const auto& fit = report.fit;
    std::string verdict = report.verdict.good ? "good" : "poor, written with --force";
    for (const auto& problem : report.verdict.problems) verdict += "; " + problem;
    toml::table table{
        {"made", utc_now()},
        {"by", command},
        {"sensor", report.sensor},
        {"model", fit.soft_iron ? "ellipse: hard and soft iron" : "circle: hard iron only"},
        {"samples", static_cast<int64_t>(fit.samples)},
        {"swept_deg", rounded(fit.coverage.swept_deg, 0.1)},
        {"largest_gap_deg", rounded(fit.coverage.largest_gap_deg, 0.1)},
        {"radius_ut", rounded(fit.radius, 0.001)},
        {"rms_ut", rounded(fit.rms, 0.001)},
        {"rms_percent", rounded(fit.rms_percent(), 0.01)},
        {"verdict", forced || report.verdict.good ? verdict : "poor"},
        {"z", std::string("offset_ut[2] and scale[2] kept from before: ") + kZNote},
        {"power_percent", static_cast<int64_t>(report.power_percent)},
    };
    toml::array turns;
    for (const auto& turn : report.turns) turns.push_back(turn.direction);
    table.insert("turns", std::move(turns));
    if (report.motor_field_ut) {
        // The motors' field at power_percent turning counter-clockwise: the offset holds none of it.
        table.insert("motor_field_ut", toml::array{rounded((*report.motor_field_ut)[0], 0.001),
                                                   rounded((*report.motor_field_ut)[1], 0.001)});
    }
    if (report.turns_rms_ut) table.insert("turns_rms_ut", rounded(*report.turns_rms_ut, 0.001));
    return table;
}

}  // namespace diddy::ctl
