// A test component that takes its time. Every command_t on TEST_SLOW runs a handler that
//   1. touches the file `entered_path` (config) if one is set: the test sees it is inside;
//   2. waits, checking every 1 ms, until the file `gate_path` (config) exists, if one is set:
//      the test decides when it may go on, so "still inside its handler" holds by construction;
//   3. sleeps `sleep_ms` (config);
//   4. touches the file `marker_path` (config) if one is set: the handler has finished.
// It shows that a slow component delays no other, that stop() waits for its handler, and
// that a full queue drops and counts.

#include <diddy/command_t.hpp>
#include <diddy/register_component.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace {

class Slow final : public diddy::Component {
public:
    explicit Slow(diddy::Context& context)
        : Component(context),
          sleep_(config().get<int64_t>("sleep_ms", 1000)),
          marker_path_(config().get<std::string>("marker_path", "")),
          entered_path_(config().get<std::string>("entered_path", "")),
          gate_path_(config().get<std::string>("gate_path", "")) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>("TEST_SLOW", [this](const diddy::command_t&) {
            if (!entered_path_.empty()) std::ofstream(entered_path_) << "handler entered\n";
            if (!gate_path_.empty()) {
                while (!std::filesystem::exists(gate_path_)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            std::this_thread::sleep_for(sleep_);
            if (!marker_path_.empty()) std::ofstream(marker_path_) << "handler finished\n";
        });
        return diddy::Result::success();
    }

private:
    std::chrono::milliseconds sleep_;
    std::string marker_path_;
    std::string entered_path_;
    std::string gate_path_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Slow, "slow", "0.1")
