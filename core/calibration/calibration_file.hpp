#pragma once
// The robot's calibration file: one TOML file that several calibrations share, a table per
// calibrated instance (`[magnetometer]`, later the estimator's), each with a `fit` table that
// says when and how it was made. `diddy-ctl calibrate` writes it; each component reads its own
// table at construction (its config's `calibration_file` names the file). docs/calibration.md
// describes it.
//
// The file is machine-written: a write parses it, replaces one table and writes it all again,
// so the other tables keep their values but comments are not kept.

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace diddy::calibration {

// What is wrong with a calibration file, or why it cannot be written: the path, the line
// where there is one, and what to do.
class CalibrationFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The file's tables; nullopt when there is no file at `path`. Throws CalibrationFileError when
// it cannot be read or is not TOML.
std::optional<toml::table> read_calibration_file(const std::filesystem::path& path);

// Puts `table` in the file under `name`, replacing that table and keeping every other, with
// the header comment above them. Writes a new file beside the old one and renames it over it,
// so a component that reads the file meanwhile sees the old one or the new one, never half.
// A missing file is made (not its directory). Throws CalibrationFileError with the fix.
void write_calibration_table(const std::filesystem::path& path, const std::string& name, toml::table table);

// "line 4" of a node read from a file, "" for one made in code.
std::string line_of(const toml::node& node);

}  // namespace diddy::calibration
