#include "program_name.hpp"

#include <utility>

namespace diddy::ctl {
namespace {

std::string& name() {
    static std::string program = "diddy-ctl";
    return program;
}

}  // namespace

const std::string& program_name() { return name(); }

void set_program_name(std::string program) { name() = std::move(program); }

}  // namespace diddy::ctl
