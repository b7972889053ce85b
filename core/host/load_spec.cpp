#include "load_spec.hpp"

namespace diddy::host {

LoadSpec parse_load_spec(const std::string& text, const std::filesystem::path& base) {
    const auto equals = text.find('=');
    // An '=' after a '/' belongs to the path, not to a name.
    if (equals == std::string::npos || text.find('/') < equals) {
        return {"", text, base};
    }
    return {text.substr(0, equals), text.substr(equals + 1), base};
}

}  // namespace diddy::host
