// A test component that crashes on command, the ways a real one can: every command_t on
// TEST_CRASH whose x names a way makes it go that way. Isolated, only its child host dies.
//   x = 1  segfault (writes through a null pointer)
//   x = 2  abort()
//   x = 3  hang: its handler never returns (it first publishes a command_t on TEST_CRASH_HANGING,
//          x = the count: from then on its thread is stuck)
//   x = 4  an exception escapes a thread of its own (std::terminate)
//   x = 5  allocate until memory runs out (std::bad_alloc in the handler)
//   x = 6  its handler throws (the executor catches it: FAILED, the process lives)
// It also counts the commands it has heard in its life, restarts included: it saves the
// count (save_state) and publishes it on TEST_CRASH_ALIVE with every tick (`tick_ms`,
// default 20): engine_power_t, utime = the count, left = its pid's low 15 bits. Each save
// publishes a command_t on TEST_CRASH_SAVED from save_state(), x = the count saved
// (isolation-probe counted --channel TEST_CRASH_SAVED prints it as "heard N"). A child host
// hands the saved state to the host before its thread runs anything else, so a crash asked
// for after that message is heard comes after the save: tests wait for it, not for a period.

#include <diddy/command_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/register_component.hpp>

#include <csignal>
#include <cstdlib>
#include <list>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

[[gnu::noinline]] void write_through(volatile int* pointer) { *pointer = 42; }

class Crasher final : public diddy::Component {
public:
    explicit Crasher(diddy::Context& context)
        : Component(context), tick_ms_(config().get<int64_t>("tick_ms", 20, diddy::at_least(1))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>("TEST_CRASH", [this](const diddy::command_t& command) {
            ++heard_;
            crash(static_cast<int>(command.x));
        });
        context().every(std::chrono::milliseconds(tick_ms_), [this] {
            diddy::engine_power_t alive{};
            alive.utime = heard_;
            alive.left = static_cast<int16_t>(getpid() & 0x7fff);
            context().publish("TEST_CRASH_ALIVE", alive);
        });
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override {
        diddy::command_t saved{};
        saved.x = static_cast<double>(heard_);
        context().publish("TEST_CRASH_SAVED", saved);
        return std::to_string(heard_);
    }
    diddy::Result restore_state(const std::string& saved) override {
        heard_ = std::stoll(saved);
        return diddy::Result::success();
    }

private:
    void crash(int way) {
        switch (way) {
        case 1: write_through(nullptr); break;
        case 2: std::abort();
        case 3: {
            diddy::command_t hanging{};
            hanging.x = static_cast<double>(heard_);
            context().publish("TEST_CRASH_HANGING", hanging);
            for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        }
        case 4: {
            std::thread([] { throw std::runtime_error("thrown in the crasher's own thread"); }).detach();
            std::this_thread::sleep_for(std::chrono::seconds(1));
            break;
        }
        case 5: {
            std::list<std::vector<char>> hoard;
            for (;;) hoard.emplace_back(16 * 1024 * 1024, 'x');
        }
        case 6: throw std::runtime_error("asked to throw");
        default: break;
        }
    }

    int64_t tick_ms_;
    int64_t heard_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Crasher, "crasher", "0.1")
