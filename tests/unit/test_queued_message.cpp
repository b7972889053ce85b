// QueuedMessage: a copy of a message's bytes that holds its share of the queue's byte limit
// for as long as it lives.

#include "queued_message.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <memory>
#include <string>

using diddy::host::QueuedMessage;

TEST_CASE("a queued message copies its bytes and holds their size in the queue's count until it goes",
          "[queued_message]") {
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    std::string bytes = "twelve bytes";
    auto first = std::make_shared<const QueuedMessage>("SENSOR_MAGNETOMETER", bytes.data(), bytes.size(), queued);
    auto second = std::make_shared<const QueuedMessage>("SENSOR_ACCEL", "abc", 3, queued);
    bytes.assign(bytes.size(), 'x');  // a copy: the caller's buffer may change or go
    CHECK(first->channel == "SENSOR_MAGNETOMETER");
    CHECK(first->bytes == "twelve bytes");
    CHECK(queued->load() == 15);

    auto shared_by_a_task_copy = first;  // a copied task shares the one message
    first.reset();
    CHECK(queued->load() == 15);
    shared_by_a_task_copy.reset();
    CHECK(queued->load() == 3);
    second.reset();
    CHECK(queued->load() == 0);
}
