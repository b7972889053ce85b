// A test component that takes its time: every command_t on TEST_SLOW makes its handler
// sleep `sleep_ms` (config), then touch the file `marker_path` (config) if one is set.
// It shows that a slow component delays no other, and that stop() waits for its handler.

#include <diddy/command_t.hpp>
#include <diddy/register_component.hpp>

#include <chrono>
#include <fstream>
#include <thread>

namespace {

class Slow final : public diddy::Component {
public:
    explicit Slow(diddy::Context& context)
        : Component(context),
          sleep_(config().get<int64_t>("sleep_ms", 1000)),
          marker_path_(config().get<std::string>("marker_path", "")) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>("TEST_SLOW", [this](const diddy::command_t&) {
            std::this_thread::sleep_for(sleep_);
            if (!marker_path_.empty()) std::ofstream(marker_path_) << "handler finished\n";
        });
        return diddy::Result::success();
    }

private:
    std::chrono::milliseconds sleep_;
    std::string marker_path_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Slow, "slow", "0.1")
