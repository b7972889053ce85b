#pragma once
// What a component hook returns: success, or failure with a message the host shows to the user.

#include <string>
#include <utility>

namespace diddy {

struct Result {
    bool ok = true;
    std::string message;

    static Result success(std::string message = {}) { return {true, std::move(message)}; }
    static Result failure(std::string message) { return {false, std::move(message)}; }
};

}  // namespace diddy
