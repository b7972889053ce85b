#include "load_list.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <set>

namespace diddy::host {
namespace {

std::set<std::string> instance_names(const ComponentHost& host) {
    std::set<std::string> names;
    for (const auto& status : host.status()) names.insert(status.name);
    return names;
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

void check_not_started(const std::vector<std::string>& not_started, const std::vector<std::string>& loaded) {
    for (const auto& name : not_started) {
        if (listed(loaded, name)) continue;
        std::string names;
        for (const auto& known : loaded) names += (names.empty() ? "" : ", ") + known;
        throw ConfigError("[host] not_started names \"" + name + "\", which is not one of the loaded instances (" +
                          (names.empty() ? std::string("none") : names) +
                          "); name one of them, or load it under that name: load = [\"" + name + "=PATH\"]");
    }
}

std::vector<std::string> load_all(ComponentHost& host, const std::vector<LoadSpec>& loads,
                                  const std::vector<std::string>& not_started, bool hold_back_last) {
    std::vector<std::string> loaded;    // what the list names, in its order, FAILED ones too
    std::vector<std::string> resolved;  // of those, the ones ready to start
    for (const auto& spec : loads) {
        const std::set<std::string> before = instance_names(host);
        Result installed;
        try {
            installed = host.install(spec.name, host.directories().locate(spec.path, spec.base), false);
        } catch (const LoadError& error) {
            installed = Result::failure(error.what());
        }
        if (installed.ok) {
            spdlog::info("{}", installed.message);
        } else {
            spdlog::error("{}", installed.message);  // the host keeps running with the others
        }
        std::string name = spec.name;
        if (name.empty()) {  // the component's own name, known once its library is open
            for (const auto& now : instance_names(host)) {
                if (before.count(now) == 0) name = now;
            }
        }
        if (name.empty()) continue;
        loaded.push_back(name);
        if (installed.ok) resolved.push_back(name);
    }
    check_not_started(not_started, loaded);
    for (const auto& name : host.isolate_requested()) {
        if (listed(loaded, name)) continue;
        std::string names;
        for (const auto& known : loaded) names += (names.empty() ? "" : ", ") + known;
        throw ConfigError("--isolate names \"" + name + "\", which is not one of the loaded instances (" +
                          (names.empty() ? std::string("none") : names) + "); name one of them");
    }
    for (const auto& name : resolved) {
        if (listed(not_started, name)) {
            spdlog::info("{} stays RESOLVED ([host] not_started): diddy-ctl start {} starts it", name, name);
            continue;
        }
        if (hold_back_last && name == loaded.back()) {
            spdlog::info("{} stays RESOLVED until the batch run's goto is taken, so that every run of this config "
                         "is the same run", name);
            continue;
        }
        const Result started = host.start(name);
        if (started.ok) {
            spdlog::info("{}", started.message);
        } else {
            spdlog::error("{}", started.message);
        }
    }
    return loaded;
}

}  // namespace diddy::host
