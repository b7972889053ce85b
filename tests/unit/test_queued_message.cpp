// QueuedMessage: a copy of a message's bytes, with its subscription shared, that holds its share
// of the queue's byte limit for as long as it lives.

#include "queued_message.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

using diddy::host::QueuedMessage;

namespace {

std::shared_ptr<const QueuedMessage::Subscription> subscription_to(const std::string& channel,
                                                                    std::shared_ptr<std::atomic<std::size_t>> queued,
                                                                    diddy::Context::RawHandler handler = {}) {
    return std::make_shared<const QueuedMessage::Subscription>(
        QueuedMessage::Subscription{channel, std::move(handler), std::move(queued)});
}

}  // namespace

TEST_CASE("a queued message copies its bytes and holds their size in the queue's count until it goes",
          "[queued_message]") {
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    std::string bytes = "twelve bytes";
    auto first = QueuedMessage::copy(subscription_to("SENSOR_MAGNETOMETER", queued), bytes.data(), bytes.size());
    auto second = QueuedMessage::copy(subscription_to("SENSOR_ACCEL", queued), "abc", 3);
    bytes.assign(bytes.size(), 'x');  // a copy: the caller's buffer may change or go
    CHECK(first->channel() == "SENSOR_MAGNETOMETER");
    CHECK(std::string(first->data(), first->size()) == "twelve bytes");
    CHECK(std::string(second->data(), second->size()) == "abc");
    CHECK(queued->load() == 15);

    first.reset();
    CHECK(queued->load() == 3);
    second.reset();
    CHECK(queued->load() == 0);
}

TEST_CASE("a queued message hands its subscription's handler the channel and its copy of the bytes",
          "[queued_message]") {
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    std::vector<std::string> heard;
    auto subscription = subscription_to("DIDDY_MEASUREMENT", queued, [&](const diddy::RawMessage& message) {
        heard.push_back(message.channel + ": " + std::string(static_cast<const char*>(message.data), message.size));
    });
    const std::string payload = "a sample";
    auto message = QueuedMessage::copy(subscription, payload.data(), payload.size());
    auto empty = QueuedMessage::copy(subscription, nullptr, 0);  // an empty message is a message too
    message->deliver();
    empty->deliver();
    CHECK(heard == std::vector<std::string>{"DIDDY_MEASUREMENT: a sample", "DIDDY_MEASUREMENT: "});
    CHECK(&message->channel() == &subscription->channel);  // shared, not copied per message
}

TEST_CASE("a queued message keeps its subscription, so it may outlive the subscriber's own copy",
          "[queued_message]") {
    // A wedged component's queue is leaked with its executor while the host drops the
    // subscription: its messages still give their bytes back when they go.
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    auto subscription = subscription_to("DIDDY_CLOCK", queued);
    auto message = QueuedMessage::copy(subscription, "tick", 4);
    subscription.reset();
    queued.reset();
    CHECK(message->channel() == "DIDDY_CLOCK");
    message.reset();  // no use after free (the sanitizer builds would say)
}
