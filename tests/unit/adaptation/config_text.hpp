#pragma once
// An adaptation table from TOML text, as the host hands it to the component.

#include "rules_from_config.hpp"

#include <toml++/toml.h>

#include <string>

namespace diddy::adaptation::test {

inline diddy::Config config_from(const std::string& text) {
    return diddy::Config("adaptation", toml::parse(text));
}

inline AdaptationSettings settings_from(const std::string& text) {
    return settings_from_config(config_from(text), "adaptation");
}

}  // namespace diddy::adaptation::test
