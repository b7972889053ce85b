#include "route_picture.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace diddy::navigation {
namespace {

using Rgb = std::array<std::uint8_t, 3>;

constexpr Rgb kFree{255, 255, 255}, kWall{40, 40, 40}, kUnknown{170, 170, 170}, kBox{240, 150, 30};
constexpr Rgb kArrived{30, 90, 220}, kMissed{200, 0, 200}, kContact{230, 0, 0}, kGoal{0, 160, 60};

class Image {
public:
    Image(int width, int height) : width_(width), height_(height), pixels_(std::size_t(width) * height * 3, 255) {}

    // `alpha` 0..1 over what is there.
    void blend(int x, int y, Rgb colour, double alpha) {
        if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
        std::uint8_t* pixel = &pixels_[(std::size_t(y) * width_ + x) * 3];
        for (int c = 0; c < 3; ++c) pixel[c] = static_cast<std::uint8_t>(std::lround(pixel[c] * (1 - alpha) + colour[c] * alpha));
    }
    void line(double x0, double y0, double x1, double y1, Rgb colour, double alpha) {
        const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
        for (int i = 1; i <= steps; ++i) {  // from the first's successor: a polyline blends each pixel once
            const double t = static_cast<double>(i) / steps;
            blend(static_cast<int>(x0 + t * (x1 - x0)), static_cast<int>(y0 + t * (y1 - y0)), colour, alpha);
        }
    }
    void ring(double cx, double cy, double radius, Rgb colour) {
        for (int y = int(cy - radius - 2); y <= int(cy + radius + 2); ++y)
            for (int x = int(cx - radius - 2); x <= int(cx + radius + 2); ++x)
                if (std::abs(std::hypot(x - cx, y - cy) - radius) < 1.2) blend(x, y, colour, 1.0);
    }
    void disc(double cx, double cy, double radius, Rgb colour) {
        for (int y = int(cy - radius); y <= int(cy + radius); ++y)
            for (int x = int(cx - radius); x <= int(cx + radius); ++x)
                if (std::hypot(x - cx, y - cy) <= radius) blend(x, y, colour, 1.0);
    }
    void write(const std::filesystem::path& path) const {
        std::unique_ptr<FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
        if (!file) throw std::runtime_error("cannot write " + path.string());
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png ? png_create_info_struct(png) : nullptr;
        if (!info || setjmp(png_jmpbuf(png))) {
            png_destroy_write_struct(&png, &info);
            throw std::runtime_error("libpng could not write " + path.string());
        }
        png_init_io(png, file.get());
        png_set_IHDR(png, info, width_, height_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                     PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int y = 0; y < height_; ++y) png_write_row(png, &pixels_[std::size_t(y) * width_ * 3]);
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
    }

private:
    int width_, height_;
    std::vector<std::uint8_t> pixels_;
};

}  // namespace

void write_route_picture(const map::OccupancyGrid& grid, const std::vector<PictureRun>& runs,
                         const std::filesystem::path& png, int scale) {
    Image image(grid.width() * scale, grid.height() * scale);
    // Image pixels from world metres: row 0 at the top, as the map's image.
    const double per_m = scale / grid.resolution();
    const auto px = [&](double x) { return (x - grid.origin().x) * per_m; };
    const auto py = [&](double y) { return grid.height() * scale - (y - grid.origin().y) * per_m; };
    for (int row = 0; row < grid.height(); ++row) {
        for (int column = 0; column < grid.width(); ++column) {
            const map::Occupancy occupancy = grid.occupancy({column, row});
            const Rgb colour = occupancy == map::Occupancy::occupied  ? kWall
                               : occupancy == map::Occupancy::unknown ? kUnknown
                                                                      : kFree;
            for (int dy = 0; dy < scale; ++dy)
                for (int dx = 0; dx < scale; ++dx) image.blend(column * scale + dx, row * scale + dy, colour, 1.0);
        }
    }
    for (const PictureRun& run : runs) {
        if (!run.box) continue;
        for (int y = int(py(run.box->y_max)); y < int(py(run.box->y_min)); ++y)
            for (int x = int(px(run.box->x_min)); x < int(px(run.box->x_max)); ++x) image.blend(x, y, kBox, 0.6);
    }
    for (const PictureRun& run : runs) {
        const Rgb colour = run.colour ? *run.colour : run.arrived ? kArrived : kMissed;
        const double alpha = run.colour ? 0.8 : run.arrived ? 0.35 : 0.8;
        for (std::size_t i = 1; i < run.route.size(); ++i) {
            image.line(px(run.route[i - 1].x), py(run.route[i - 1].y), px(run.route[i].x), py(run.route[i].y), colour,
                       alpha);
        }
    }
    for (const PictureRun& run : runs) {
        if (!run.route.empty()) image.disc(px(run.route.front().x), py(run.route.front().y), 2.0, kGoal);
        image.ring(px(run.goal.x), py(run.goal.y), 3.0, kGoal);
        for (const TruthPoint& contact : run.contacts) image.ring(px(contact.x), py(contact.y), 8.0, kContact);
    }
    image.write(png);
}

}  // namespace diddy::navigation
