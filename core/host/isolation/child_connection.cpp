#include "child_connection.hpp"

#include <diddy/channel_refusals_t.hpp>

#include <algorithm>
#include <unistd.h>

namespace diddy::host::isolation {
namespace {

using namespace std::chrono_literals;
constexpr auto kHelloTimeout = 15s;
constexpr auto kWatchTick = 5ms;

std::string ms(std::chrono::milliseconds value) { return std::to_string(value.count()) + " ms"; }

SpawnSettings spawn_settings(const ChildLaunch& launch, const std::filesystem::path& library,
                             std::size_t memory_limit_bytes) {
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(launch.program, ignored)) {
        throw LoadError("cannot run " + library.string() + " isolated: there is no child host program at " +
                        launch.program.string() + " (diddy-child-host belongs beside diddy-host: build it with "
                        "cmake --build build, or install both)");
    }
    SpawnSettings spawn;
    spawn.program = launch.program;
    spawn.memory_limit_bytes = memory_limit_bytes;
    spawn.arguments = {"--socket-fd", std::to_string(kChildSocketFd),
                       "--parent-pid", std::to_string(::getpid()),
                       "--library", library.string(),
                       "--private-dir", launch.private_directory.string(),
                       "--lcm-url", launch.lcm_url,
                       "--host-name", launch.host_name,
                       "--log-level", launch.log_level,
                       "--hook-timeout-ms", std::to_string(launch.instance.hook_timeout.count()),
                       "--queue-limit", std::to_string(launch.instance.queue_limit),
                       "--queue-bytes", std::to_string(launch.instance.queue_byte_limit)};
    if (launch.sim_time) spawn.arguments.emplace_back("--sim-time");
    if (!launch.in_host_delivery) spawn.arguments.emplace_back("--no-in-host-delivery");
    return spawn;
}

// A child that was killed could not delete the private copy of its library (named
// STEM.PID.N.so, component_library.cpp): the host does, so that crashes do not pile them up.
void remove_private_copies(const std::filesystem::path& directory, int pid) {
    const std::string mark = "." + std::to_string(pid) + ".";
    std::error_code ignored;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ignored)) {
        if (entry.path().filename().string().find(mark) != std::string::npos) std::filesystem::remove(entry.path(), ignored);
    }
}

std::vector<ChannelRefusals> decode_refusals(const Message& pong) {
    std::vector<ChannelRefusals> refusals;
    for (const std::string& bytes : pong.fields) {
        channel_refusals_t entry;
        if (entry.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) continue;
        refusals.push_back({entry.channel, static_cast<uint64_t>(entry.malformed),
                            static_cast<uint64_t>(entry.implausible), entry.last});
    }
    return refusals;
}

}  // namespace

ChildConnection::ChildConnection(const ChildLaunch& launch, const std::filesystem::path& library,
                                 std::size_t memory_limit_bytes)
    : process_(spawn_settings(launch, library, memory_limit_bytes)),
      reader_(process_.socket()),
      private_directory_(launch.private_directory) {
    Message hello;
    const auto outcome = reader_.next(hello, kHelloTimeout);
    if (outcome == MessageReader::Outcome::Message && hello.kind == Kind::Hello) {
        component_name_ = hello.field(0);
        version_ = hello.field(1);
        watcher_ = std::thread([this] { watch_loop(); });
        return;
    }
    alive_ = false;
    if (outcome == MessageReader::Outcome::Message && hello.kind == Kind::Done) {
        throw LoadError(hello.field(1));  // the child's own words: the library's problem
    }
    if (outcome == MessageReader::Outcome::Timeout) {
        process_.kill_now();
        process_.wait_for_exit(-1ms);
        remove_private_copies(private_directory_, process_.pid());
        throw LoadError("the child host for " + library.string() + " (pid " + std::to_string(process_.pid()) +
                        ") did not say hello within 15 s; the host killed it");
    }
    auto how = process_.wait_for_exit(2s);
    if (!how) {
        process_.kill_now();
        how = process_.wait_for_exit(-1ms);
    }
    remove_private_copies(private_directory_, process_.pid());
    throw LoadError("the child host for " + library.string() + " " + *how + " before it opened the library");
}

ChildConnection::~ChildConnection() {
    exiting_ = true;
    if (alive_) kill("the host let it go");  // nobody hears of this end: exiting_
    if (watcher_.joinable()) watcher_.join();
}

std::string ChildConnection::end() const {
    std::lock_guard lock(mutex_);
    return end_;
}

void ChildConnection::listen(Listener listener) {
    std::function<void(const std::string&)> report;
    std::string end;
    {
        // Under the lock: the watching thread reports an end it sees after this, never both.
        std::lock_guard lock(mutex_);
        listener_ = std::move(listener);
        if (!alive_ && !exiting_) {
            report = listener_.on_exit;
            end = end_;
        }
    }
    if (report) report(end);
}

bool ChildConnection::send(const Message& message) {
    std::lock_guard lock(send_mutex_);
    return send_message(process_.socket(), message);
}

std::string ChildConnection::killed_text() const {
    return kill_reason_ + ", so the host killed its child host (pid " + std::to_string(process_.pid()) + ")";
}

Result ChildConnection::call(Message command, std::chrono::milliseconds timeout, std::vector<std::string>* more) {
    std::lock_guard one_at_a_time(call_mutex_);
    {
        std::lock_guard lock(mutex_);
        if (killed_) return Result::failure(killed_text());
        if (!alive_) return Result::failure(end_);  // "its child host (pid N) was killed by ..."
        reply_.reset();
        waiting_ = true;
    }
    send(command);  // a child that is gone shows below
    std::unique_lock lock(mutex_);
    answered_.wait_for(lock, timeout, [this] { return reply_.has_value() || !alive_ || killed_; });
    waiting_ = false;
    if (killed_) {
        reply_.reset();
        return Result::failure(killed_text());
    }
    if (reply_) {
        Message reply = std::move(*reply_);
        reply_.reset();
        if (more != nullptr) more->assign(reply.fields.begin() + std::min<std::size_t>(2, reply.fields.size()), reply.fields.end());
        return reply.field(0) == "1" ? Result::success(reply.field(1)) : Result::failure(reply.field(1));
    }
    if (!alive_) return Result::failure(end_);
    lock.unlock();
    kill("it did not answer the host within " + ms(timeout));
    return Result::failure("its child host (pid " + std::to_string(pid()) + ") did not answer within " + ms(timeout) +
                           "; the host killed it");
}

void ChildConnection::watch(std::chrono::milliseconds watchdog, std::chrono::milliseconds save_every) {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    watchdog_ = watchdog;
    save_every_ = save_every;
    last_pong_ = last_ping_ = last_save_ = now;
}

void ChildConnection::unwatch() {
    std::lock_guard lock(mutex_);
    watchdog_ = save_every_ = std::chrono::milliseconds(0);
}

SavedState ChildConnection::last_saved() const {
    std::lock_guard lock(mutex_);
    return saved_;
}

void ChildConnection::remember_saved(std::optional<std::string> state) {
    std::lock_guard lock(mutex_);
    saved_ = {true, std::move(state)};
}

std::vector<ChannelRefusals> ChildConnection::refusals() const {
    std::lock_guard lock(mutex_);
    return refusals_;
}

bool ChildConnection::exit(std::chrono::milliseconds timeout) {
    exiting_ = true;
    unwatch();
    std::vector<std::string> more;
    const Result asked = call(Message{Kind::Exit, {}}, timeout, &more);
    std::unique_lock lock(mutex_);
    if (!answered_.wait_for(lock, timeout, [this] { return !alive_.load(); })) {
        lock.unlock();
        kill("it did not exit within " + ms(timeout) + " of being asked to");
        lock.lock();
        answered_.wait(lock, [this] { return !alive_.load(); });
    }
    return asked.ok;
}

void ChildConnection::kill(const std::string& reason) {
    {
        std::lock_guard lock(mutex_);
        if (kill_reason_.empty()) kill_reason_ = reason;
        killed_ = true;
    }
    answered_.notify_all();  // a command waiting for its answer gets none now
    process_.kill_now();
}

void ChildConnection::on_message(const Message& message) {
    Listener listener;
    {
        std::lock_guard lock(mutex_);
        switch (message.kind) {
        case Kind::Done:
            if (waiting_ && !killed_) {
                reply_ = message;
                answered_.notify_all();
            }
            return;
        case Kind::Pong:
            last_pong_ = std::chrono::steady_clock::now();
            refusals_ = decode_refusals(message);
            return;
        case Kind::Saved:
            saved_ = {true, message.field(0) == "1" ? std::optional<std::string>(message.field(1)) : std::nullopt};
            return;
        case Kind::LastWords:
            last_words_ = message.field(0);
            return;
        default:
            listener = listener_;
        }
    }
    if (listener.on_event) listener.on_event(message);
}

bool ChildConnection::on_tick(std::chrono::steady_clock::time_point now) {
    bool ping = false, save = false, check_process = false;
    std::optional<std::chrono::milliseconds> hung;
    {
        std::lock_guard lock(mutex_);
        if (now - last_reap_check_ >= 100ms) {
            last_reap_check_ = now;
            check_process = true;
        }
        if (watchdog_.count() > 0) {
            if (now - last_pong_ > watchdog_) {
                hung = watchdog_;
                watchdog_ = std::chrono::milliseconds(0);
            } else if (now - last_ping_ >= std::max<std::chrono::milliseconds>(watchdog_ / 5, kWatchTick)) {
                last_ping_ = now;
                ping = true;
            }
        }
        if (save_every_.count() > 0 && now - last_save_ >= save_every_) {
            last_save_ = now;
            save = true;
        }
    }
    if (check_process && process_.wait_for_exit(0ms)) return false;
    if (hung) {
        kill("hung: its thread did not answer the watchdog within " + ms(*hung) + " (watchdog_ms)");
        return true;
    }
    if (ping) send(Message{Kind::Ping, {}});
    if (save) send(Message{Kind::SaveNow, {}});
    return true;
}

void ChildConnection::watch_loop() {
    Message message;
    for (;;) {
        const auto outcome = reader_.next(message, kWatchTick);
        if (outcome == MessageReader::Outcome::Closed) break;
        if (outcome == MessageReader::Outcome::Broken) {
            kill("it sent the host a message the host cannot read (malformed, or longer than 256 MiB: a saved "
                 "state that big?)");
            break;
        }
        if (outcome == MessageReader::Outcome::Message) on_message(message);
        if (!on_tick(std::chrono::steady_clock::now())) {
            // It ended, but its socket is open still (a process it forked holds it): read
            // what it said before its end (its last words), then no more.
            while (reader_.next(message, 0ms) == MessageReader::Outcome::Message) on_message(message);
            break;
        }
    }
    auto how = process_.wait_for_exit(1s);  // its socket closed: it is ending
    if (!how) {
        process_.kill_now();
        how = process_.wait_for_exit(-1ms);
    }
    remove_private_copies(private_directory_, process_.pid());
    Listener listener;
    std::string end;
    {
        std::lock_guard lock(mutex_);
        const std::string child = "its child host (pid " + std::to_string(process_.pid()) + ")";
        if (killed_) {
            end_ = killed_text();
        } else {
            end_ = child + " " + *how + (last_words_.empty() ? "" : " after " + last_words_);
        }
        end = end_;
        listener = listener_;
        alive_ = false;
    }
    answered_.notify_all();
    if (!exiting_ && listener.on_exit) listener.on_exit(end);
}

}  // namespace diddy::host::isolation
