#include "instance_lookup.hpp"

#include <filesystem>

namespace diddy::ctl {

std::vector<FoundInstance> find_instances(const host_client::BusDirectory& directory, const std::string& library,
                                          const std::string& name) {
    std::vector<FoundInstance> found;
    for (const auto& [host, status] : directory.hosts) {
        for (const auto& component : status.components) {
            const bool wanted = name.empty() ? std::filesystem::path(component.path).filename() == library
                                             : component.name == name;
            if (wanted) found.push_back({host, component});
        }
    }
    return found;
}

std::string instance_list(const std::vector<FoundInstance>& instances) {
    std::string text;
    for (const auto& instance : instances) {
        text += (text.empty() ? "" : ", ") + instance.status.name + " on host " + instance.host;
    }
    return text;
}

std::string host_list(const host_client::BusDirectory& directory) {
    std::string text;
    for (const auto& [name, host] : directory.hosts) text += (text.empty() ? "" : ", ") + name;
    return text;
}

}  // namespace diddy::ctl
