#pragma once
// Whose messages the calibrations print: "diddy-ctl: ..." under `diddy-ctl calibrate`,
// "diddy-calibrate: ..." under diddy-calibrate. A process runs one of the two programs, so one
// name for the process, set once by CalibrateCommands::run before the first message, rather
// than a name passed down to every function that may have to say something.

#include <string>

namespace diddy::ctl {

// "diddy-ctl" until set.
const std::string& program_name();
void set_program_name(std::string name);

}  // namespace diddy::ctl
