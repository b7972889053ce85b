#include "calibration_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <string_view>
#include <unistd.h>

namespace diddy::calibration {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader =
    "# The robot's calibration, written by `diddy-ctl calibrate` (docs/calibration.md).\n"
    "# One table per calibrated instance, named after it: the values it reads, and in its\n"
    "# `fit` table when and how they were found. Each calibration rewrites the whole file:\n"
    "# values edited by hand are kept, comments are not.\n\n";

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// Writes `text` to a new file in the directory of `target` (the same file system, so the
// rename is atomic), flushed to the disk before the rename so a power cut leaves the old file
// or the new one. Returns the new file's path.
fs::path write_beside(const fs::path& target, const std::string& text) {
    fs::path temporary = target;
    temporary += ".tmp." + std::to_string(getpid());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw CalibrationFileError(system_error("cannot create " + temporary.string()));
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = system_error("cannot write " + temporary.string());
            ::close(fd);
            ::unlink(temporary.c_str());
            throw CalibrationFileError(why);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string why = system_error("cannot flush " + temporary.string());
        ::unlink(temporary.c_str());
        throw CalibrationFileError(why);
    }
    return temporary;
}

}  // namespace

std::string line_of(const toml::node& node) {
    const auto& where = node.source().begin;
    return where.line == 0 ? std::string() : "line " + std::to_string(where.line);
}

std::optional<toml::table> read_calibration_file(const fs::path& path) {
    std::error_code error;
    if (!fs::exists(path, error)) {
        if (error) throw CalibrationFileError("cannot read calibration file " + path.string() + ": " + error.message());
        return std::nullopt;
    }
    try {
        return toml::parse_file(path.string());
    } catch (const toml::parse_error& parse) {
        const auto& where = parse.source().begin;
        std::string text = "calibration file " + path.string();
        if (where.line > 0) {
            text += " (line " + std::to_string(where.line) + ", column " + std::to_string(where.column) + ")";
        }
        throw CalibrationFileError(text + " is not valid TOML: " + std::string(parse.description()) +
                                   "; fix that line, or delete the file and run diddy-ctl calibrate again");
    }
}

void write_calibration_table(const fs::path& path, const std::string& name, toml::table table) {
    // A symlink stays one: the file it points at is the one replaced.
    std::error_code error;
    fs::path target = path;
    if (fs::is_symlink(fs::symlink_status(path, error))) {
        target = fs::canonical(path, error);
        if (error) throw CalibrationFileError("cannot follow the symlink " + path.string() + ": " + error.message());
    }
    toml::table root;
    try {
        root = read_calibration_file(target).value_or(toml::table{});
    } catch (const CalibrationFileError& unreadable) {
        throw CalibrationFileError(std::string(unreadable.what()) +
                                   " (not overwritten: it may hold other calibrations)");
    }
    root.insert_or_assign(name, std::move(table));
    std::ostringstream text;
    // toml++'s relaxed precision: 6 significant digits, not the 17 that round-trip every double.
    // A part in a hundred thousand is finer than any calibration here can tell, and 0.46 reads
    // better than 0.46000000000000002. Sub-tables unindented, as people write them.
    constexpr auto flags = (toml::toml_formatter::default_flags & ~toml::format_flags::indentation) |
                           toml::format_flags::relaxed_float_precision;
    text << kHeader << toml::toml_formatter{root, flags} << "\n";
    const fs::path temporary = write_beside(target, text.str());
    if (::rename(temporary.c_str(), target.c_str()) != 0) {
        const std::string why = system_error("cannot rename " + temporary.string() + " to " + target.string());
        ::unlink(temporary.c_str());
        throw CalibrationFileError(why);
    }
    // The rename itself is durable once the directory is flushed.
    const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

}  // namespace diddy::calibration
