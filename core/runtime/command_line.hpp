#pragma once
// How every diddy program reads its command line: CLI11 prints what is wrong, and the exit
// code is the one the programs document, 2 for bad usage (0 after --help).

#include <CLI/CLI.hpp>

#include <optional>

namespace diddy::runtime {

// nullopt to go on; otherwise the program returns this code.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : 2;
    }
    return std::nullopt;
}

}  // namespace diddy::runtime
