#pragma once
// The base class of every component. A component author derives from it, overrides the
// hooks it needs, and adds one DIDDY_REGISTER_COMPONENT line (register_component.hpp).
//
// The host owns the life-cycle: it calls these hooks and performs every state change
// itself. A hook returns a Result; a hook that throws is treated as a failure with the
// exception's message. Either way the component goes FAILED and the host keeps running.

#include "diddy/context.hpp"
#include "diddy/result.hpp"

#include <optional>
#include <string>

namespace diddy {

class Component {
public:
    // Constructed when the host resolves the component: read config here, throw on bad values.
    explicit Component(Context& context) : context_(context) {}
    virtual ~Component() = default;

    Component(const Component&) = delete;
    Component& operator=(const Component&) = delete;

    // RESOLVED -> ACTIVE: subscribe, start timers.
    virtual Result on_start() { return Result::success(); }
    // ACTIVE -> RESOLVED: called after the host has dropped the subscriptions and timers
    // and no handler runs any more.
    virtual Result on_stop() { return Result::success(); }

    // Reload hands state across: save_state() on the old code before unload, restore_state()
    // on the new code before on_start(). A component that keeps nothing starts fresh.
    // Isolated (docs/isolation.md), save_state() is also called while it runs, every
    // save_state_ms, on its own thread between two handlers: a restart after a crash gets
    // the state saved last.
    virtual std::optional<std::string> save_state() { return std::nullopt; }
    virtual Result restore_state(const std::string& /*saved*/) { return Result::success(); }

protected:
    Context& context() { return context_; }
    const Config& config() const { return context_.config(); }
    spdlog::logger& log() { return context_.log(); }

private:
    Context& context_;
};

}  // namespace diddy
