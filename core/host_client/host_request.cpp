#include "host_request.hpp"

#include <diddy/random_id.hpp>

namespace diddy::host_client {

host_request_t host_request_message(const HostRequest& request, int64_t request_id, int64_t utime) {
    host_request_t message{};
    message.utime = utime;
    message.request_id = request_id;
    message.host = request.host;
    message.verb = request.verb;
    message.component = request.component;
    message.path = request.path;
    message.isolated = request.isolated;
    return message;
}

HostRequester::HostRequester(Publish publish, Clock now_utime)
    : publish_(std::move(publish)), now_utime_(std::move(now_utime)) {}

int64_t HostRequester::send(const HostRequest& request) { return publish(random_id(), request, true); }

int64_t HostRequester::send_unawaited(const HostRequest& request) { return publish(random_id(), request, false); }

void HostRequester::resend(int64_t request_id, const HostRequest& request) { publish(request_id, request, true); }

int64_t HostRequester::publish(int64_t request_id, const HostRequest& request, bool awaited) {
    if (awaited) {
        std::lock_guard lock(mutex_);
        replies_[request_id];  // from now on its replies are kept: one may come before the publish returns
    }
    publish_(host_request_message(request, request_id, now_utime_()));
    return request_id;
}

bool HostRequester::on_reply(const host_reply_t& reply) {
    {
        std::lock_guard lock(mutex_);
        const auto awaited = replies_.find(reply.request_id);
        if (awaited == replies_.end()) return false;  // another client's, or one no longer awaited
        awaited->second.emplace(reply.host, reply);
    }
    changed_.notify_all();
    return true;
}

std::optional<host_reply_t> HostRequester::wait(int64_t request_id, const std::string& host, Deadline deadline) {
    std::unique_lock lock(mutex_);
    auto& replies = replies_[request_id];
    auto answer = [&]() -> const host_reply_t* {
        if (host.empty()) return replies.empty() ? nullptr : &replies.begin()->second;
        const auto found = replies.find(host);
        return found == replies.end() ? nullptr : &found->second;
    };
    changed_.wait_until(lock, deadline, [&] { return abandoned_ || answer() != nullptr; });
    std::optional<host_reply_t> reply;
    if (const host_reply_t* found = answer()) reply = *found;
    replies_.erase(request_id);
    return reply;
}

bool HostRequester::wait_for_answer(int64_t request_id, Deadline deadline, const std::function<bool()>& also) {
    std::unique_lock lock(mutex_);
    return changed_.wait_until(lock, deadline, [&] {
        return !replies_[request_id].empty() || (also && also()) || abandoned_;
    }) && !abandoned_;
}

void HostRequester::pause_until(Deadline deadline) {
    std::unique_lock lock(mutex_);
    changed_.wait_until(lock, deadline, [&] { return abandoned_; });
}

std::map<std::string, host_reply_t> HostRequester::take(int64_t request_id) {
    std::lock_guard lock(mutex_);
    const auto found = replies_.find(request_id);
    if (found == replies_.end()) return {};
    auto replies = std::move(found->second);
    replies_.erase(found);
    return replies;
}

void HostRequester::wake() {
    { std::lock_guard lock(mutex_); }  // a waiter is either before its check or waiting: it sees the change
    changed_.notify_all();
}

void HostRequester::abandon_all() {
    {
        std::lock_guard lock(mutex_);
        abandoned_ = true;
    }
    changed_.notify_all();
}

}  // namespace diddy::host_client
