#include "child_host.hpp"

#include "bus.hpp"
#include "child_protocol.hpp"
#include "refusals_message.hpp"
#include "sim_clock.hpp"
#include "wall_clock.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

namespace diddy::host::isolation {
namespace {

// The socket, for the terminate handler: its last words before abort().
int g_socket = -1;
std::timed_mutex g_send_mutex;

bool send(const Message& message) {
    std::lock_guard lock(g_send_mutex);
    return send_message(g_socket, message);
}

Message done(const Result& result, std::vector<std::string> more = {}) {
    Message reply{Kind::Done, {result.ok ? "1" : "0", result.message}};
    reply.fields.insert(reply.fields.end(), more.begin(), more.end());
    return reply;
}

std::string escaped_exception_text() {
    const std::exception_ptr escaped = std::current_exception();
    if (!escaped) return "std::terminate was called (no exception: e.g. a joinable std::thread destroyed)";
    try {
        std::rethrow_exception(escaped);
    } catch (const std::exception& error) {
        return std::string("an exception escaped a thread of the component: ") + error.what();
    } catch (...) {
        return "an exception that is not a std::exception escaped a thread of the component";
    }
}

[[noreturn]] void on_terminate() {
    const std::string why = escaped_exception_text();
    // Another thread may be in the middle of a message: wait a little, never for ever.
    if (g_send_mutex.try_lock_for(std::chrono::milliseconds(100))) {
        send_message(g_socket, Message{Kind::LastWords, {why}});
        g_send_mutex.unlock();
    }
    std::abort();
}

std::vector<std::string> encoded_refusals(const std::vector<ChannelRefusals>& refusals) {
    std::vector<std::string> fields;
    for (const auto& entry : runtime::refusals_message(refusals)) {
        std::string bytes(static_cast<std::size_t>(entry.getEncodedSize()), '\0');
        entry.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        fields.push_back(std::move(bytes));
    }
    return fields;
}

class ChildHost {
public:
    explicit ChildHost(const ChildHostOptions& options) : options_(options), reader_(options.socket_fd) {}

    int run() {
        std::unique_ptr<ComponentLibrary> library;
        try {
            bus_ = std::make_unique<runtime::Bus>(options_.lcm_url);
            bus_->set_in_host_delivery(options_.in_host_delivery);
            bus_->start();
            library = ComponentLibrary::open(options_.library, options_.private_directory);
        } catch (const std::exception& error) {
            send(done(Result::failure(error.what())));
            return 3;
        }
        if (options_.sim_time) {
            sim_clock_ = std::make_unique<SimClock>(*bus_);
        }
        const auto& descriptor = library->descriptor();
        library_ = std::move(library);
        send(Message{Kind::Hello, {descriptor.name, descriptor.version != nullptr ? descriptor.version : ""}});
        Message command;
        while (reader_.next(command, std::chrono::milliseconds(-1)) == MessageReader::Outcome::Message) {
            if (command.kind == Kind::Exit) {
                const auto unloaded = instance_ ? instance_->unload() : ComponentLibrary::Unload{true, {}};
                send(done(Result::success(unloaded.message), {unloaded.unmapped ? "1" : "0"}));
                return 0;
            }
            handle(command);
        }
        return 0;  // the host is gone: its end closed
    }

private:
    const Clock& clock() const {
        if (sim_clock_) return *sim_clock_;
        return wall_clock_;
    }

    void handle(const Message& command) {
        switch (command.kind) {
        case Kind::Construct: send(done(construct(command.field(0), command.field(1), command.field(2)))); break;
        case Kind::Start: send(done(loaded() ? instance_->start() : not_loaded())); break;
        case Kind::Stop: send(done(loaded() ? instance_->stop() : not_loaded())); break;
        case Kind::SaveState: {
            if (!loaded()) {
                send(done(not_loaded()));
                break;
            }
            std::string error;
            const auto saved = instance_->save_state(error);
            send(done(error.empty() ? Result::success() : Result::failure(error), {saved ? "1" : "0", saved.value_or("")}));
            break;
        }
        case Kind::RestoreState: send(done(loaded() ? instance_->restore_state(command.field(0)) : not_loaded())); break;
        case Kind::Ping: {
            // From the component's own thread while it runs: a thread stuck in a handler never answers.
            auto pong = [this] { send(Message{Kind::Pong, encoded_refusals(instance_->refusals())}); };
            if (!instance_ || !instance_->run_on_thread(pong)) {
                send(Message{Kind::Pong, instance_ ? encoded_refusals(instance_->refusals()) : std::vector<std::string>{}});
            }
            break;
        }
        case Kind::SaveNow: {
            auto save = [this] {
                std::string error;
                const auto saved = instance_->save_state(error);
                if (error.empty()) send(Message{Kind::Saved, {saved ? "1" : "0", saved.value_or("")}});
            };
            if (instance_) instance_->run_on_thread(save);
            break;
        }
        default:
            spdlog::warn("child host: ignored a message of unknown kind {}", static_cast<int>(command.kind));
        }
    }

    bool loaded() const { return instance_ && instance_->loaded(); }
    static Result not_loaded() { return Result::failure("the component is not constructed in its child host"); }

    Result construct(const std::string& name, const std::string& config_text, const std::string& robot) {
        toml::table table;
        try {
            table = toml::parse(config_text);
        } catch (const std::exception& error) {
            return Result::failure(std::string("its config did not reach the child host intact: ") + error.what());
        }
        if (instance_ && instance_->loaded()) {
            return Result::failure("the component is constructed already");
        }
        auto logger = spdlog::default_logger()->clone(name);
        instance_ = std::make_unique<ComponentInstance>(
            name, options_.library, *bus_, clock(), sim_clock_.get(), std::move(logger), options_.instance,
            [](const std::string&, uint64_t, const std::string& why) { send(Message{Kind::Failed, {why}}); },
            [](const std::string&, uint64_t, const std::string& problem) { send(Message{Kind::Problem, {problem}}); },
            options_.private_directory);
        return instance_->construct(std::move(library_), Config(name, std::move(table)), robot);
    }

    const ChildHostOptions& options_;
    MessageReader reader_;
    std::unique_ptr<runtime::Bus> bus_;
    std::unique_ptr<SimClock> sim_clock_;
    runtime::WallClock wall_clock_;
    std::unique_ptr<ComponentLibrary> library_;
    std::unique_ptr<ComponentInstance> instance_;
};

}  // namespace

int run_child_host(const ChildHostOptions& options) {
    g_socket = options.socket_fd;
    std::set_terminate(on_terminate);
    int code = 0;
    {
        ChildHost child(options);
        code = child.run();
    }
    return code;
}

}  // namespace diddy::host::isolation
