#pragma once
// One component instance as the host drives it, wherever its code runs: in the host's own
// process (ComponentInstance) or in a child host the host supervises (IsolatedInstance).
// This is mechanism only: ComponentHost decides when each step runs and which state
// follows. Every step returns what went wrong as a Result; none throws.

#include "component_library.hpp"

#include "diddy/config.hpp"
#include "diddy/refusals.hpp"
#include "diddy/result.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace diddy::host {

class Instance {
public:
    // Both are called from a thread of the instance; the receiver hands them to the host's
    // control thread. `load` is the load they come from (see load()): a report of the code
    // before a reload must not touch the code after it.
    using FailureReporter = std::function<void(const std::string& name, uint64_t load, const std::string& why)>;
    using ProblemReporter = std::function<void(const std::string& name, uint64_t load, const std::string& problem)>;

    virtual ~Instance() = default;

    virtual const std::string& name() const = 0;
    // The robot it serves, "" for none: given at each construct().
    virtual const std::string& robot() const = 0;
    virtual const std::filesystem::path& path() const = 0;
    virtual const std::string& version() const = 0;
    virtual bool loaded() const = 0;
    // Counts the component objects constructed: 1 for the first, +1 at every reload or restart.
    virtual uint64_t load() const = 0;
    // A handler or hook that never returned: the code is still running, so it can never be unloaded.
    virtual bool wedged() const = 0;

    // Constructs the component with this config, serving `robot`, from `library` (opened by the
    // host), or from its path when null. Fails (and destroys it again) when the config holds a
    // key the component never asked for.
    virtual Result construct(std::unique_ptr<ComponentLibrary> library, Config config, std::string robot) = 0;
    // Starts the component's thread and runs on_start() there.
    virtual Result start() = 0;
    // Drops subscriptions and timers, waits for the running handler, then runs on_stop().
    virtual Result stop() = 0;
    virtual std::optional<std::string> save_state(std::string& error) = 0;
    virtual Result restore_state(const std::string& saved) = 0;
    // Destroys the component and closes its library; says whether the code left memory.
    virtual ComponentLibrary::Unload unload() = 0;

    // What it refused on its subscriptions, per channel.
    virtual std::vector<ChannelRefusals> refusals() const = 0;

    // Isolated instances only.
    virtual bool isolated() const { return false; }
    // The pid of its child host, 0 when none runs.
    virtual int child_pid() const { return 0; }
    // Messages dropped for it because its queue was full, in count or bytes (in this process).
    virtual uint64_t dropped() const { return 0; }
    // Its code is gone with its process: there is nothing to stop, only to restart.
    virtual bool gone() const { return false; }
    // The state it saved last while it ran, for a restart after a crash.
    virtual std::optional<std::string> last_saved_state() const { return std::nullopt; }
};

}  // namespace diddy::host
