#pragma once
// component_status_t's states as values: LCM declares its constants without a definition, so
// a test that binds one to a reference (Catch's CHECK, a map's pair) would not link.

#include <diddy/component_status_t.hpp>

#include <cstdint>

namespace state {
inline constexpr int8_t active = diddy::component_status_t::ACTIVE;
inline constexpr int8_t failed = diddy::component_status_t::FAILED;
inline constexpr int8_t resolved = diddy::component_status_t::RESOLVED;
}  // namespace state
