#include "schema.hpp"

#include <cstdio>
#include <ctime>

namespace diddy::whiteboard {

std::string timestamp_text(int64_t utime, bool sim_time) {
    char text[48];
    if (sim_time) {
        const int64_t milliseconds = utime / 1000;
        std::snprintf(text, sizeof text, "sim %04lld:%02lld:%02lld.%03lld",
                      static_cast<long long>(milliseconds / 3'600'000), static_cast<long long>(milliseconds / 60'000 % 60),
                      static_cast<long long>(milliseconds / 1000 % 60), static_cast<long long>(milliseconds % 1000));
        return text;
    }
    const std::time_t seconds = static_cast<std::time_t>(utime / 1000000);
    std::tm parts{};
    if (gmtime_r(&seconds, &parts) == nullptr) {
        return "utime " + std::to_string(utime);  // beyond what the calendar holds: say what it is
    }
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &parts);
    return text;
}

}  // namespace diddy::whiteboard
