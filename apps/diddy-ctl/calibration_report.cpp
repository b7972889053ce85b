#include "calibration_report.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>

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

double rounded(double value, double step) { return std::round(value / step) * step + 0.0; }

toml::date_time utc_now() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm parts{};
    gmtime_r(&now, &parts);
    return toml::date_time{toml::date{parts.tm_year + 1900, parts.tm_mon + 1, parts.tm_mday},
                           toml::time{parts.tm_hour, parts.tm_min, parts.tm_sec}, toml::time_offset{}};
}

}  // namespace

void print_fit(std::ostream& out, const FitReport& report) {
    const auto& fit = report.fit;
    const auto& result = report.result;
    out << fmt::format("fit of {}: {} samples, swept {:.0f} deg around the centre, largest gap {:.1f} deg\n",
                       report.sensor, fit.samples, fit.coverage.swept_deg, fit.coverage.largest_gap_deg)
        << fmt::format("  hard-iron offset  x {:+.3f} uT, y {:+.3f} uT; z stays {:+.3f} uT ({})\n", result.offset_ut[0],
                       result.offset_ut[1], result.offset_ut[2], kZNote)
        << fmt::format("  soft-iron scale   {}\n", soft_iron_text(report))
        << fmt::format("  field radius      {:.2f} uT (the horizontal field)\n", fit.radius)
        << fmt::format("  RMS residual      {:.3f} uT, {:.1f} % of the radius\n", fit.rms, fit.rms_percent());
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
        {"problems", report.verdict.problems}};
    return out;
}

toml::table fit_provenance(const FitReport& report, const std::string& command, bool forced) {
    const auto& fit = report.fit;
    std::string verdict = report.verdict.good ? "good" : "poor, written with --force";
    for (const auto& problem : report.verdict.problems) verdict += "; " + problem;
    return toml::table{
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
    };
}

}  // namespace diddy::ctl
