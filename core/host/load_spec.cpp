#include "load_spec.hpp"

namespace diddy::host {

LoadSpec parse_load_spec(const std::string& text) {
    const auto equals = text.find('=');
    // An '=' after a '/' belongs to the path, not to a name.
    if (equals == std::string::npos || text.find('/') < equals) {
        return {"", text};
    }
    return {text.substr(0, equals), text.substr(equals + 1)};
}

}  // namespace diddy::host
