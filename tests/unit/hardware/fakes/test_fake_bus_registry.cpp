// The process's registry of fake buses: one bus per name, shared by whoever asks for it.
#include "fakes/fake_bus_registry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace diddy::hw::fakes;

namespace {
bool listed(const std::string& name) {
    const auto names = fake_bus_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}
}  // namespace

TEST_CASE("make_or_find makes a bus once and then finds the same one") {
    const auto made = make_or_find_fake_bus("fake:registry-same");
    REQUIRE(made != nullptr);
    CHECK(made->name() == "fake:registry-same");
    CHECK(make_or_find_fake_bus("fake:registry-same") == made);
    CHECK(find_fake_bus("fake:registry-same") == made);
    forget_fake_bus("fake:registry-same");
}

TEST_CASE("find answers nullptr for a bus nobody made") {
    CHECK(find_fake_bus("fake:registry-never-made") == nullptr);
    CHECK_FALSE(listed("fake:registry-never-made"));
}

TEST_CASE("forget drops the name, its holders keep their bus, and the next make_or_find makes a new one") {
    const auto first = make_or_find_fake_bus("fake:registry-forget");
    CHECK(listed("fake:registry-forget"));

    forget_fake_bus("fake:registry-forget");
    CHECK(find_fake_bus("fake:registry-forget") == nullptr);
    CHECK_FALSE(listed("fake:registry-forget"));
    CHECK(first->name() == "fake:registry-forget");  // still usable by whoever holds it

    const auto second = make_or_find_fake_bus("fake:registry-forget");
    CHECK(second != first);
    forget_fake_bus("fake:registry-forget");
}

TEST_CASE("the bus names come in alphabetical order") {
    make_or_find_fake_bus("fake:registry-b");
    make_or_find_fake_bus("fake:registry-a");
    const auto names = fake_bus_names();
    CHECK(std::is_sorted(names.begin(), names.end()));
    CHECK(listed("fake:registry-a"));
    CHECK(listed("fake:registry-b"));
    forget_fake_bus("fake:registry-a");
    forget_fake_bus("fake:registry-b");
}
