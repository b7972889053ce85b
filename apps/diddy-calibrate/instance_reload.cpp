#include "instance_reload.hpp"

#include "exit_codes.hpp"
#include "output.hpp"
#include "program_name.hpp"

#include <iostream>

namespace diddy::ctl {

int reload_instance(host_client::HostClient& client, const FoundInstance& instance, std::chrono::milliseconds timeout,
                    const std::string& refused_note, std::ostream& out, nlohmann::json& json) {
    const std::string& name = instance.status.name;
    const auto reply = client.request(instance.host, "reload", name, "", timeout);
    if (!reply) {
        std::cerr << program_name() << ": host '" << instance.host << "' did not answer the reload of " << name << " within "
                  << seconds_text(timeout) << "; the file is written: `diddy-ctl reload " << name << "` applies it\n";
        return kNoAnswer;
    }
    if (!reply->ok) {
        std::cerr << program_name() << ": the reload of " << name << " on host " << instance.host << " failed: "
                  << reply->message << refused_note << "\n";
        return kRefused;
    }
    out << reply->message << "\n";
    json["reloaded"] = name;
    return 0;
}

}  // namespace diddy::ctl
