#pragma once
// A component instance whose code runs in a child host: the host drives it exactly as an
// in-process one (ComponentHost cannot tell, but for isolated() and child_pid()), while a
// segfault, an abort or a hang of the component kills only the child. The child's end is
// reported as a failure of the load it ran, like a handler that threw; the host decides.
//
// Every construct() runs in a fresh child host, so a reload or restart always runs new code
// in a new process: nothing of the old library can stay mapped.

#include "child_connection.hpp"
#include "instance.hpp"
#include "isolation_settings.hpp"

#include <atomic>
#include <memory>

namespace diddy::host::isolation {

class IsolatedInstance final : public Instance {
public:
    // loads_before: the loads the instance had before (an in-process one moved into a child
    // host), so that a late report of those is never taken for one of this code's.
    IsolatedInstance(std::string name, std::filesystem::path path, ChildLaunch launch, FailureReporter on_failure,
                     ProblemReporter on_problem, uint64_t loads_before = 0);
    ~IsolatedInstance() override;

    // Before every load: its isolation settings, read anew like the component's own config,
    // and the library as the component directories admitted it (symlinks resolved), which
    // the child host opens.
    void prepare(IsolationSettings settings, std::filesystem::path admitted_library) {
        settings_ = settings;
        admitted_library_ = std::move(admitted_library);
    }

    const std::string& name() const override { return name_; }
    const std::string& robot() const override { return robot_; }
    const std::filesystem::path& path() const override { return path_; }
    const std::string& version() const override { return version_; }
    bool loaded() const override { return constructed_ && child_ && child_->alive(); }
    uint64_t load() const override { return load_.load(std::memory_order_acquire); }
    bool wedged() const override { return false; }  // a child that hangs is killed, never left running

    Result construct(std::unique_ptr<ComponentLibrary> library, Config config, std::string robot) override;
    Result start() override;
    Result stop() override;
    std::optional<std::string> save_state(std::string& error) override;
    Result restore_state(const std::string& saved) override;
    ComponentLibrary::Unload unload() override;
    std::vector<ChannelRefusals> refusals() const override;

    bool isolated() const override { return true; }
    int child_pid() const override { return child_ && child_->alive() ? child_->pid() : 0; }
    bool gone() const override { return child_ && !child_->alive(); }
    std::optional<std::string> last_saved_state() const override;

private:
    std::chrono::milliseconds hook_wait() const;
    std::string with_memory_note(const std::string& why) const;

    const std::string name_;
    std::string robot_;  // given at each construct
    const std::filesystem::path path_;
    const ChildLaunch launch_;
    IsolationSettings settings_;
    std::filesystem::path admitted_library_;
    FailureReporter on_failure_;
    ProblemReporter on_problem_;
    std::unique_ptr<ChildConnection> child_;
    bool constructed_ = false;
    std::string version_;
    std::atomic<uint64_t> load_{0};
    SavedState saved_;                          // the newest state of the children before this one
    std::vector<ChannelRefusals> refusals_;     // of the children before this one
};

}  // namespace diddy::host::isolation
