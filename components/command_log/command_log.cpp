// command_log: logs every route command on DIDDY_COMMAND and counts them.
// The smallest useful component, and the one to copy when writing a new one: it reads
// its config, subscribes in on_start(), and hands its count across a reload.
//
// Config: [command_log] in docs/configuration.md (or the section of its instance name).

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/register_component.hpp>

#include <string>

namespace {

const char* action_name(int8_t action) {
    switch (action) {
        case diddy::command_t::GOTO: return "GOTO";
        case diddy::command_t::APPEND: return "APPEND";
        case diddy::command_t::CANCEL: return "CANCEL";
        default: return "UNKNOWN";
    }
}

class CommandLog final : public diddy::Component {
public:
    explicit CommandLog(diddy::Context& context)
        : Component(context),
          channel_(config().get<std::string>("channel", context.channel(diddy::channel::command))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>(channel_, [this](const diddy::command_t& command) {
            ++commands_seen_;
            log().info("command #{}: {} ({:.2f}, {:.2f})", commands_seen_, action_name(command.action), command.x,
                       command.y);
        });
        return diddy::Result::success("listening on " + channel_);
    }

    std::optional<std::string> save_state() override { return std::to_string(commands_seen_); }

    diddy::Result restore_state(const std::string& saved) override {
        commands_seen_ = std::stoll(saved);
        return diddy::Result::success();
    }

private:
    const std::string channel_;
    long long commands_seen_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(CommandLog, "command_log", "1.0.0")
