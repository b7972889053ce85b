#pragma once
// Instance names are config section names, command-line words and parts of file names.

#include <optional>
#include <string>

namespace diddy::host {

inline constexpr std::size_t kMaxInstanceNameLength = 64;

// Why `name` cannot name an instance, or nullopt when it can: 1 to 64 letters, digits,
// _ - and ., beginning with a letter or a digit; "host" is the host's own config section.
std::optional<std::string> invalid_instance_name(const std::string& name);

}  // namespace diddy::host
