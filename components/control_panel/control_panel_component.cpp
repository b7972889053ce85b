// control_panel: a web page to watch the robot and run its modules, from any browser
// (docs/control-panel.md). This file is the wiring: it keeps the newest of every message
// the page shows (PanelModel), serves it (PanelServer), and turns the page's checked
// requests (panel_requests.hpp) into route commands on DIDDY_COMMAND, obstacles on
// DIDDY_SIM_OBSTACLE, tasks on DIDDY_TASK_REQUEST and host requests on DIDDY_HOST_REQUEST
// through diddy-ctl's HostRequester, waiting for their replies. Once a fleet's traffic or
// dispatcher status is heard, it also listens to each robot's own channels (fleet_view.hpp).
//
// Config: [control_panel] in docs/configuration.md.

#include "access_token.hpp"
#include "library_list.hpp"
#include "panel_model.hpp"
#include "panel_requests.hpp"
#include "panel_server.hpp"
#include "panel_settings.hpp"
#include "pending_replies.hpp"

#include <diddy/channels.hpp>
#include <diddy/random_id.hpp>
#include <diddy/register_component.hpp>
#include <diddy/task_request_message.hpp>

#include <diddy/command_reply_t.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/sim_obstacle_t.hpp>
#include <diddy/task_reply_t.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>

namespace {

using namespace diddy::panel;
using nlohmann::json;

int64_t wall_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

std::string json_text(const json& value) {
    // Strings from the bus may hold any bytes: replaced, never a throw in an HTTP thread.
    return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

// At least this long for the dispatcher's answer (it comes once the whiteboard stored the
// task), the request sent again this often until then: diddy-ctl task's.
constexpr std::chrono::milliseconds kTaskReplyTimeout{5000};
constexpr std::chrono::milliseconds kTaskResendPeriod{500};

AccessToken access_token(const PanelSettings& settings) {
    if (is_loopback(settings.bind)) return AccessToken();
    if (!settings.token_file.empty()) return AccessToken::from_file(settings.token_file);
    return AccessToken::random();
}

class ControlPanel final : public diddy::Component {
public:
    explicit ControlPanel(diddy::Context& context)
        : Component(context), settings_(settings_from_config(config())), token_(access_token(settings_)) {}

    diddy::Result on_start() override {
        model_.emplace(settings_, context().name(), static_cast<int>(getpid()), token_.required());
        host_requests_.emplace(
            [this](const diddy::host_request_t& request) { context().publish(diddy::channel::host_request, request); },
            [this] { return context().clock().now_utime(); });
        command_replies_.emplace();
        world_replies_.emplace();
        task_replies_.emplace();
        followed_robots_.clear();  // the host dropped their subscriptions at the stop
        subscribe_to_what_the_page_shows();
        context().every_wall_clock(std::chrono::milliseconds(SampleHistory::kPeriodMs), [this] {
            std::lock_guard lock(mutex_);
            model_->take_sample(wall_ms());
        });
        host_requests_->send_unawaited(diddy::host_client::list_request());  // every host answers with its status: the page has them at once

        server_.emplace(settings_, token_, handlers());
        if (const auto error = server_->start()) {
            server_.reset();
            return diddy::Result::failure(*error);
        }
        const std::string address = "http://" + settings_.bind + ":" + std::to_string(settings_.port) + "/";
        char machine[256] = "THIS-MACHINE";
        gethostname(machine, sizeof machine - 1);
        if (token_.required()) {
            log().info("control panel on {}?token={} (bound beyond this machine: control needs the token; from "
                       "another machine open http://{}:{}/?token={}, or the same with this machine's address)",
                       address, token_.text(), machine, settings_.port, token_.text());
        } else {
            log().info("control panel on {} (loopback: no token needed; from another machine: "
                       "ssh -L {}:{}:{} USER@{}, then open http://127.0.0.1:{}/ there)",
                       address, settings_.port, settings_.bind, settings_.port, machine, settings_.port);
        }
        return diddy::Result::success("serving " + address);
    }

    diddy::Result on_stop() override {
        // Buttons waiting for a reply return now (no handler delivers one any more), then the
        // streams end and the server's threads are joined.
        host_requests_->abandon_all();
        command_replies_->abandon_all();
        world_replies_->abandon_all();
        task_replies_->abandon_all();
        server_.reset();
        return diddy::Result::success();
    }

    // A reload keeps the token, so that a page opened with it goes on working.
    std::optional<std::string> save_state() override {
        return token_.required() ? std::optional<std::string>(token_.text()) : std::nullopt;
    }
    diddy::Result restore_state(const std::string& saved) override {
        if (token_.required() && settings_.token_file.empty() && saved.size() >= 16) token_ = AccessToken::of(saved);
        return diddy::Result::success();
    }

private:
    template <class Message, class Update>
    void watch(const std::string& channel, Update update) {
        context().subscribe<Message>(channel, [this, update](const Message& message) {
            std::lock_guard lock(mutex_);
            (model_.operator->()->*update)(message, wall_ms());
        });
    }

    // The page shows this instance's robot (its `robot`, or [host] robot): its channels.
    void subscribe_to_what_the_page_shows() {
        using namespace diddy;
        watch<physical_state_t>(context().channel(channel::physical_state), &PanelModel::on_physical_state);
        watch<ground_truth_t>(context().channel(channel::ground_truth), &PanelModel::on_ground_truth);
        watch<engine_power_t>(context().channel(channel::engine_power), &PanelModel::on_engine_power);
        watch<battery_t>(context().channel(channel::battery), &PanelModel::on_battery);
        watch<host_status_t>(channel::host_status, &PanelModel::on_host_status);
        watch<dbwriter_status_t>(channel::dbwriter_status, &PanelModel::on_dbwriter_status);
        watch<adaptation_status_t>(context().channel(channel::adaptation_status), &PanelModel::on_adaptation_status);
        watch<hw_status_t>(context().channel(channel::hw_status), &PanelModel::on_hw_status);
        watch<costmap_t>(context().channel(channel::costmap), &PanelModel::on_costmap);
        watch<route_t>(context().channel(channel::route), &PanelModel::on_planned_route);
        watch<measurement_t>(context().channel(channel::measurement), &PanelModel::on_measurement);
        context().subscribe<sim_world_t>(channel::sim_world, [this](const sim_world_t& world) {
            if (world.request_id != 0) world_replies_->deliver(world.request_id, world);
            std::lock_guard lock(mutex_);
            model_->on_sim_world(world, wall_ms());  // may load the map file it names: once per name
        });
        context().subscribe<command_t>(context().channel(channel::command), [this](const command_t& command) {
            std::lock_guard lock(mutex_);
            model_->on_command(command);
        });
        context().subscribe<command_reply_t>(
            context().channel(channel::command_reply), [this](const command_reply_t& reply) {
            command_replies_->deliver(reply.request_id, reply);
            std::lock_guard lock(mutex_);
            model_->on_command_reply(reply, wall_ms());
        });
        context().subscribe<host_reply_t>(channel::host_reply, [this](const host_reply_t& reply) {
            host_requests_->on_reply(reply);
        });
        subscribe_to_the_fleet();
    }

    // A fleet: traffic's and the dispatcher's statuses, the dispatcher's answers to tasks, and
    // the channels of each robot they name, from the first status that names it.
    void subscribe_to_the_fleet() {
        using namespace diddy;
        context().subscribe<traffic_status_t>(channel::traffic_status, [this](const traffic_status_t& status) {
            update_fleet(&PanelModel::on_traffic_status, status);
        });
        context().subscribe<dispatcher_status_t>(channel::dispatcher_status,
                                                 [this](const dispatcher_status_t& status) {
            update_fleet(&PanelModel::on_dispatcher_status, status);
        });
        context().subscribe<task_reply_t>(channel::task_reply, [this](const task_reply_t& reply) {
            task_replies_->deliver(reply.request_id, reply);
        });
    }

    template <class Status>
    void update_fleet(void (PanelModel::*update)(const Status&, int64_t), const Status& status) {
        std::set<std::string> robots;
        {
            std::lock_guard lock(mutex_);
            (model_.operator->()->*update)(status, wall_ms());
            robots = model_->fleet().robots();
        }
        for (const std::string& robot : robots) {
            if (followed_robots_.insert(robot).second) follow_robot(robot);  // handlers run on one thread
        }
    }

    void follow_robot(const std::string& robot) {
        using namespace diddy;
        watch_robot<physical_state_t>(channel::physical_state, robot, &PanelModel::on_fleet_estimate);
        watch_robot<ground_truth_t>(channel::ground_truth, robot, &PanelModel::on_fleet_truth);
        watch_robot<route_t>(channel::route, robot, &PanelModel::on_fleet_route);
    }

    template <class Message>
    void watch_robot(const char* base, const std::string& robot,
                     void (PanelModel::*update)(const std::string&, const Message&, int64_t)) {
        context().subscribe<Message>(diddy::channel::for_robot(base, robot),
                                     [this, robot, update](const Message& message) {
            std::lock_guard lock(mutex_);
            (model_.operator->()->*update)(robot, message, wall_ms());
        });
    }

    PanelHandlers handlers() {
        PanelHandlers handlers;
        handlers.state = [this] { return state_text(); };
        handlers.version = [this] {
            std::lock_guard lock(mutex_);
            return model_->version();
        };
        handlers.history = [this] {
            std::lock_guard lock(mutex_);
            return json_text(model_->history());
        };
        handlers.libraries = [this] {
            const auto directories = library_directories();
            const InstallList list = install_list(directories);
            return json_text({{"directories", directories}, {"libraries", list.libraries}, {"left_out", list.left_out}});
        };
        handlers.map = [this] {
            std::lock_guard lock(mutex_);
            return json_text(model_->map_picture());
        };
        handlers.route = [this](const std::string& body) { return route(body); };
        handlers.host = [this](const std::string& body) { return host(body); };
        handlers.obstacle = [this](const std::string& body) { return obstacle(body); };
        handlers.task = [this](const std::string& body) { return task(body); };
        return handlers;
    }

    // Every stream of one moment shares one text: twenty browsers cost one serialisation.
    std::string state_text() {
        std::lock_guard lock(mutex_);
        const int64_t now = wall_ms();
        if (cached_version_ != model_->version() || now - cached_ms_ >= 20 || cached_state_.empty()) {
            cached_state_ = json_text(model_->state(now));
            cached_version_ = model_->version();
            cached_ms_ = now;
        }
        return cached_state_;
    }

    // What may be installed in the bus's setting: no drivers or fakes in a simulation.
    InstallList install_list(const std::set<std::string>& directories) {
        const auto libraries = component_libraries(directories);
        std::lock_guard lock(mutex_);
        return diddy::panel::install_list(libraries, model_->simulation());
    }

    std::set<std::string> library_directories() {
        std::set<std::string> directories(settings_.component_dirs.begin(), settings_.component_dirs.end());
        std::lock_guard lock(mutex_);
        directories.merge(model_->component_directories());
        return directories;
    }

    ActionAnswer route(const std::string& body) {
        ArenaBounds arena;
        {
            std::lock_guard lock(mutex_);
            arena = model_->arena();
        }
        const Checked<RouteRequest> checked = check_route_request(body, arena);
        if (!checked.request) return action_answer(400, false, checked.refusal);
        diddy::command_t command{};
        command.utime = context().clock().now_utime();
        command.action = checked.request->action;
        command.x = checked.request->x;
        command.y = checked.request->y;
        command.request_id = diddy::random_id();
        command_replies_->expect(command.request_id);
        context().publish(context().channel(diddy::channel::command), command);
        const auto reply = command_replies_->wait(command.request_id, settings_.request_timeout);
        if (!reply) {
            return action_answer(504, false,
                                 "no pathfinder answered within " + std::to_string(settings_.request_timeout.count()) +
                                     " ms: is one running? (diddy-ctl list)");
        }
        return action_answer(200, reply->accepted, reply->pathfinder + ": " + reply->message);
    }

    ActionAnswer obstacle(const std::string& body) {
        const Checked<ObstacleRequest> checked = check_obstacle_request(body);
        if (!checked.request) return action_answer(400, false, checked.refusal);
        diddy::sim_obstacle_t message{};
        message.utime = context().clock().now_utime();
        message.request_id = diddy::random_id();
        message.action = checked.request->action;
        message.name = checked.request->name;
        message.x_min = checked.request->x_min;
        message.y_min = checked.request->y_min;
        message.x_max = checked.request->x_max;
        message.y_max = checked.request->y_max;
        world_replies_->expect(message.request_id);
        context().publish(diddy::channel::sim_obstacle, message);
        const auto reply = world_replies_->wait(message.request_id, settings_.request_timeout);
        if (!reply) {
            return action_answer(504, false,
                                 "no simulator answered within " + std::to_string(settings_.request_timeout.count()) +
                                     " ms: is one running? (diddy-ctl obstacle list)");
        }
        return action_answer(200, reply->accepted, "simulator: " + reply->message);
    }

    // Sent again every half second with one request id until the dispatcher answers, as
    // diddy-ctl task does; it answers an add once the task is stored, seconds on a busy writer.
    ActionAnswer task(const std::string& body) {
        std::vector<std::string> stations;
        {
            std::lock_guard lock(mutex_);
            stations = model_->fleet().stations();
        }
        const Checked<TaskRequest> checked = check_task_request(body, stations);
        if (!checked.request) return action_answer(400, false, checked.refusal);
        const TaskRequest& request = *checked.request;
        const int64_t request_id = diddy::random_id();
        const int64_t utime = context().clock().now_utime();
        const diddy::task_request_t message =
            request.action == diddy::task_request_t::CANCEL
                ? diddy::task_request_to_cancel(request.task_id, request_id, utime)
                : diddy::task_request_to_add(request.pickup, request.dropoff, request.deadline_s, request_id, utime);
        const auto publish = [&] { context().publish(diddy::channel::task_request, message); };
        const auto timeout = std::max(settings_.request_timeout, kTaskReplyTimeout);
        task_replies_->expect(message.request_id);
        publish();
        const auto reply = task_replies_->wait(message.request_id, timeout, kTaskResendPeriod, publish);
        if (!reply) {
            return action_answer(504, false,
                                 "no dispatcher answered on " + std::string(diddy::channel::task_reply) + " within " +
                                     std::to_string(timeout.count()) +
                                     " ms: is one running (diddy-ctl list)? It needs the traffic component and "
                                     "diddy-dbwriter on the bus (docs/tasks.md)");
        }
        return {200, json_text({{"ok", static_cast<bool>(reply->accepted)},
                                {"message", reply->dispatcher + ": " + reply->message},
                                {"task_id", reply->task_id}})};
    }

    ActionAnswer host(const std::string& body) {
        BusView view;
        {
            const InstallList installable = install_list(library_directories());
            std::lock_guard lock(mutex_);
            view = model_->bus_view(installable.libraries);
            view.left_out = installable.left_out;
        }
        const Checked<HostRequest> checked = check_host_request(body, view);
        if (!checked.request) return action_answer(400, false, checked.refusal);
        const HostRequest& request = *checked.request;
        const int64_t id = host_requests_->send(request);
        const auto reply =
            host_requests_->wait(id, request.host, std::chrono::steady_clock::now() + settings_.request_timeout);
        if (!reply) {
            return action_answer(504, false,
                                 "host " + request.host + " did not answer within " +
                                     std::to_string(settings_.request_timeout.count()) +
                                     " ms: is it still running? (diddy-ctl list)");
        }
        return action_answer(200, reply->ok, reply->host + ": " + reply->message);
    }

    const PanelSettings settings_;
    AccessToken token_;
    std::mutex mutex_;  // the model and the cached state: bus handlers write, HTTP threads read
    std::optional<PanelModel> model_;
    std::string cached_state_;
    uint64_t cached_version_ = 0;
    int64_t cached_ms_ = 0;
    std::optional<diddy::host_client::HostRequester> host_requests_;
    std::optional<PendingReplies<diddy::command_reply_t>> command_replies_;
    std::optional<PendingReplies<diddy::sim_world_t>> world_replies_;  // the simulator's answers to obstacles
    std::optional<PendingReplies<diddy::task_reply_t>> task_replies_;  // the dispatcher's answers
    std::set<std::string> followed_robots_;  // the fleet's robots whose channels are subscribed to
    std::optional<PanelServer> server_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(ControlPanel, "control_panel", "1.0.0")
