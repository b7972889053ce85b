#include "pgm_image.hpp"

#include "map_error.hpp"

#include <cctype>
#include <cmath>
#include <limits>

namespace diddy::map {
namespace {

// A bound on what a header can make the reader allocate: a 16,384-pixel square, 800 m a side
// at 5 cm, far beyond a building.
constexpr std::size_t kMostPixels = std::size_t{1} << 28;

class PgmReader {
public:
    PgmReader(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw MapError("the map image " + name_ + " is not a valid PGM: " + what +
                       ": save it again from an image editor as PGM (or PNG)");
    }

    // The next header number (or ASCII sample), past white space and # comments.
    long number(const char* what) {
        while (position_ < bytes_.size()) {
            const char c = bytes_[position_];
            if (c == '#') {
                while (position_ < bytes_.size() && bytes_[position_] != '\n') ++position_;
            } else if (std::isspace(static_cast<unsigned char>(c))) {
                ++position_;
            } else {
                break;
            }
        }
        long value = 0;
        std::size_t digits = 0;
        while (position_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[position_]))) {
            if (value > std::numeric_limits<int>::max() / 10) fail(std::string(what) + " is too large");
            value = value * 10 + (bytes_[position_] - '0');
            ++position_;
            ++digits;
        }
        if (digits == 0) fail(std::string("no ") + what + " where one was expected");
        return value;
    }

    // The single white-space byte that ends a binary PGM's header.
    void end_of_header() {
        if (position_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[position_])))
            fail("no white space after the maximum value");
        ++position_;
    }

    unsigned byte() { return static_cast<unsigned char>(bytes_[position_++]); }
    std::size_t left() const { return bytes_.size() - position_; }
    void skip(std::size_t count) { position_ += count; }

private:
    const std::string& bytes_;
    const std::string& name_;
    std::size_t position_ = 0;
};

}  // namespace

MapImage decode_pgm(const std::string& bytes, const std::string& name) {
    PgmReader reader(bytes, name);
    const bool binary = bytes[1] == '5';
    reader.skip(2);
    const long width = reader.number("width");
    const long height = reader.number("height");
    const long maximum = reader.number("maximum value");
    if (width == 0 || height == 0) reader.fail("its size is " + std::to_string(width) + " x " + std::to_string(height));
    if (maximum == 0 || maximum > 65535) reader.fail("its maximum value " + std::to_string(maximum) + " is not 1..65535");

    MapImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (pixels > kMostPixels) reader.fail("its " + std::to_string(pixels) + " pixels are more than a map may have");
    image.lightness.reserve(pixels);
    image.alpha.assign(pixels, 255);
    const auto to_8_bit = [&](long sample) {
        if (sample > maximum) reader.fail("a pixel of " + std::to_string(sample) + " is above the maximum value");
        return static_cast<std::uint8_t>(std::lround(sample * 255.0 / static_cast<double>(maximum)));
    };

    if (binary) {
        reader.end_of_header();
        const std::size_t sample_bytes = maximum > 255 ? 2 : 1;
        if (reader.left() < pixels * sample_bytes) {
            reader.fail("it ends after " + std::to_string(reader.left() / sample_bytes) + " of its " +
                        std::to_string(pixels) + " pixels");
        }
        for (std::size_t i = 0; i < pixels; ++i) {
            long sample = reader.byte();
            if (sample_bytes == 2) sample = sample * 256 + reader.byte();  // big-endian, as Netpbm says
            image.lightness.push_back(to_8_bit(sample));
        }
    } else {
        for (std::size_t i = 0; i < pixels; ++i) image.lightness.push_back(to_8_bit(reader.number("pixel value")));
    }
    return image;
}

}  // namespace diddy::map
