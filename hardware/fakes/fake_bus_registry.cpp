#include "fakes/fake_bus_registry.hpp"

#include <map>
#include <mutex>

namespace diddy::hw::fakes {
namespace {

// One per process: this library is loaded once, whichever components link it.
struct Registry {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<FakeI2cBus>> buses;
};

Registry& registry() {
    static Registry instance;
    return instance;
}

}  // namespace

std::shared_ptr<FakeI2cBus> make_or_find_fake_bus(const std::string& name) {
    auto& [mutex, buses] = registry();
    std::lock_guard lock(mutex);
    auto& bus = buses[name];
    if (!bus) bus = std::make_shared<FakeI2cBus>(name);
    return bus;
}

std::shared_ptr<FakeI2cBus> find_fake_bus(const std::string& name) {
    auto& [mutex, buses] = registry();
    std::lock_guard lock(mutex);
    const auto found = buses.find(name);
    return found == buses.end() ? nullptr : found->second;
}

void forget_fake_bus(const std::string& name) {
    auto& [mutex, buses] = registry();
    std::lock_guard lock(mutex);
    buses.erase(name);
}

std::vector<std::string> fake_bus_names() {
    auto& [mutex, buses] = registry();
    std::lock_guard lock(mutex);
    std::vector<std::string> names;
    for (const auto& [name, bus] : buses) names.push_back(name);
    return names;
}

}  // namespace diddy::hw::fakes
