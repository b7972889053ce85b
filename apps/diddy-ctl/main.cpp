// diddy-ctl: the command line for a running robot.
//
//   diddy-ctl list                 every host and every component, with its state (and child host, when isolated)
//   --robot NAME (or $DIDDY_ROBOT) before a command: goto, cancel and adaptation work on that
//                                  robot's channels (docs/bus-contract.md, "Robots")
//   diddy-ctl status [NAME]        every field of every component, or of one
//   diddy-ctl install PATH [--name NAME] [--isolated]
//                                  --isolated: in a child host the host supervises
//   diddy-ctl start|stop|reload|uninstall NAME
//   diddy-ctl isolate NAME         reload an in-process component into a child host
//   diddy-ctl goto X Y [--append] [--wait [--within SECONDS]] [--no-wait]
//   diddy-ctl cancel [--no-wait]
//   diddy-ctl --robot NAME move PLACE|X Y [--wait [--within SECONDS]] | --cancel
//                                  a move through the traffic component (docs/traffic.md)
//   diddy-ctl traffic              the traffic component's robots: state, node, goal, what each waits for
//   diddy-ctl task add PICKUP DROPOFF [--deadline SECONDS]
//                                  a transport task for the dispatcher (docs/tasks.md)
//   diddy-ctl task cancel ID       cancel a task
//   diddy-ctl task list            the dispatcher's tasks: state, robot, deadline (--robot NAME: that robot's)
//   diddy-ctl adaptation           the adaptation components: mode, rules, last decisions
//   diddy-ctl calibrate magnetometer|rotation|speed [OPTIONS]
//                                  turns or drives the robot, fits the magnetometer's offsets, or the
//                                  pathfinder's rotation rate or speed, writes them into the calibration file
//                                  and reloads what reads it: the same commands as diddy-calibrate's, from
//                                  the same library (apps/diddy-calibrate, docs/calibration.md)
//
// Exit codes (kExitCodes below, in --help): 0 done, 1 refused by a host or a pathfinder (its
// message is printed), 2 bad usage, 3 nobody answered within the timeout (or the robot did
// not arrive in time); goto --wait: 4, 5, 6, 7 as kExitCodes says.
// calibrate: 1 also for a poor fit, a file it cannot write, an interruption, a turn that did
// not turn, a distance no speed explains; 3 for no samples, no bearings or no full turn in time.

#include "adaptation_command.hpp"
#include "obstacle_command.hpp"
#include "task_command.hpp"
#include "traffic_command.hpp"
#include "calibrate_cli.hpp"
#include "exit_codes.hpp"
#include "global_options.hpp"
#include "instance_lookup.hpp"
#include "output.hpp"
#include "route_commands.hpp"

#include "bus.hpp"
#include "command_line.hpp"
#include "host_client.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>

using namespace diddy;
namespace fs = std::filesystem;

namespace {

using ctl::kNoAnswer;
using ctl::kRefused;
using ctl::timeout_of;

constexpr const char* kExitCodes =
    "Exit codes: 0 done; 1 refused by a host or a pathfinder (the reason is printed), or goto --wait's route\n"
    "ended without reaching the goal; 2 bad usage; 3 nobody answered within --timeout, or the robot did not\n"
    "arrive within --within. goto --wait also: 4 the pathfinder stopped there but cannot know it arrived (the\n"
    "reason is printed); 5 the pathfinder that took the goal stopped, was uninstalled, failed or lost its host;\n"
    "6 no robot component is ACTIVE (nothing drives the motors); 7 the pathfinder says it arrived, but the\n"
    "simulator's true robot is not there (its estimate is wrong). calibrate: 1 also for a poor fit, a file it\n"
    "cannot write, an interruption; 3 for no samples in time.";

struct Options : ctl::GlobalOptions {
    std::string component;
    std::string path;
    std::string name;
    bool isolated = false;  // install: in a child host
};

int no_host(const Options& options, const runtime::Bus& bus) {
    ctl::say_no_host(std::cerr, options.host, bus.url(), timeout_of(options));
    return kNoAnswer;
}

int show_hosts(host_client::HostClient& client, runtime::Bus& bus, const Options& options, bool detailed) {
    ctl::HardwareWatch drivers(bus);  // from before the hosts answer
    const auto found = client.discover(options.host, timeout_of(options), std::chrono::milliseconds(300));
    if (found.empty()) {
        return no_host(options, bus);
    }
    // The drivers publish their status once a second: wait a little longer for those found.
    const ctl::HardwareStatuses hardware = drivers.wait_for(found, std::chrono::milliseconds(1200));
    if (!options.component.empty()) {
        bool known = false;
        for (const auto& [name, host] : found.hosts)
            for (const auto& component : host.components) known = known || component.name == options.component;
        if (!known) {
            std::cerr << "diddy-ctl: no component named '" << options.component << "' on any host\n";
            return kRefused;
        }
    }
    if (options.json) {
        std::cout << ctl::json_text(ctl::to_json(found, options.component)) << "\n";
    } else if (detailed) {
        ctl::print_status(std::cout, found, options.component, hardware);
    } else {
        ctl::print_list(std::cout, found, hardware);
    }
    return 0;
}

// The host a request goes to: --host, or the one host that has the component (or the only host).
std::optional<std::string> target_host(host_client::HostClient& client, const runtime::Bus& bus,
                                       const Options& options, int& exit_code) {
    if (!options.host.empty()) {
        return options.host;
    }
    const auto directory = client.discover("", timeout_of(options), std::chrono::milliseconds(300));
    const auto& hosts = directory.hosts;
    if (hosts.empty()) {
        exit_code = no_host(options, bus);
        return std::nullopt;
    }
    std::vector<std::string> candidates;
    for (const auto& [name, host] : hosts) {
        if (options.component.empty()) {
            candidates.push_back(name);  // install: any host will do, if there is only one
            continue;
        }
        for (const auto& component : host.components) {
            if (component.name == options.component) candidates.push_back(name);
        }
    }
    const std::string listed = ctl::host_list(directory);
    if (candidates.size() == 1) {
        return candidates.front();
    }
    exit_code = kRefused;
    if (candidates.empty()) {
        std::cerr << "diddy-ctl: no host has a component named '" << options.component << "' (hosts: " << listed
                  << "); `diddy-ctl list` shows what runs where\n";
    } else {
        std::string several;
        for (const auto& name : candidates) several += (several.empty() ? "" : ", ") + name;
        std::cerr << "diddy-ctl: " << (options.component.empty() ? "several hosts answer" : "'" + options.component + "' runs on several hosts")
                  << " (" << several << "); say which with --host NAME\n";
    }
    return std::nullopt;
}

int send_verb(host_client::HostClient& client, const runtime::Bus& bus, const Options& options,
              const std::string& verb) {
    int exit_code = 0;
    auto host = target_host(client, bus, options, exit_code);
    if (!host) {
        return exit_code;
    }
    auto reply = client.request(*host, verb, verb == "install" ? options.name : options.component, options.path,
                                timeout_of(options), verb == "install" && options.isolated);
    if (!reply) {
        std::cerr << "diddy-ctl: host '" << *host << "' did not answer " << verb << " within " << options.timeout_s
                  << " s; raise --timeout, or check `diddy-ctl list`\n";
        return kNoAnswer;
    }
    if (options.json) {
        std::cout << ctl::json_text(ctl::to_json(*reply)) << "\n";
    } else {
        (reply->ok ? std::cout : std::cerr) << (reply->ok ? "" : "diddy-ctl: refused: ") << reply->message << "\n";
    }
    return reply->ok ? 0 : kRefused;
}

// "" for a --deadline of more than 0 seconds. CLI::PositiveNumber would do, but its message
// names a range up to 1.8e308 instead of the fix.
std::string deadline_problem(const std::string& text) {
    try {
        if (std::stod(text) > 0.0) return "";
    } catch (const std::exception&) {
    }
    return text + " is no number of seconds above 0: give the seconds the task may take to be delivered, or "
                  "leave --deadline out for no deadline";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-ctl: lists and changes the components of running diddy hosts"};
    app.require_subcommand(1);
    app.footer(kExitCodes);
    Options options;
    ctl::add_global_options(app, options);

    auto* list = app.add_subcommand("list", "every host and every component, with its state");
    auto* status = app.add_subcommand("status", "every field of every component, or of one");
    status->add_option("name", options.component, "a component");
    auto* install = app.add_subcommand("install", "install a component library and start it");
    install->add_option("path", options.path, "the component's .so")->required();
    install->add_option("--name", options.name, "instance name (default: the component's own name)");
    install->add_flag("--isolated", options.isolated,
                      "run it in a child host the host supervises: its crash then kills only the child, and the "
                      "host restarts it");
    std::map<std::string, CLI::App*> verbs;
    for (const auto& [verb, help] :
         {std::pair<std::string, std::string>{"start", "start a component"},
          {"stop", "stop a component"},
          {"reload", "reload a component"},
          {"isolate", "reload an in-process component into a child host the host supervises (its crash then "
                      "kills only the child)"},
          {"uninstall", "uninstall a component"}}) {
        auto* command = app.add_subcommand(verb, help);
        command->add_option("name", options.component, "the component's instance name")->required();
        verbs[verb] = command;
    }
    ctl::RouteRequest route;
    double within_s = 600.0;
    bool no_wait = false;
    auto* go = app.add_subcommand("goto", "send the robot to X Y (metres), replacing its route; prints the "
                                          "pathfinders' answers");
    go->add_option("x", route.x, "east, m")->required();
    go->add_option("y", route.y, "north, m")->required();
    go->add_flag("--append", route.append, "queue X Y after the route instead");
    go->add_flag("--wait", route.arrival, "return when the pathfinder says the robot arrived at this goal; print the time and "
                                           "the final positions; say at once when the pathfinder or the robot component stops");
    go->add_option("--within", within_s, "seconds --wait waits before it gives up")->capture_default_str();
    go->add_flag("--no-wait", no_wait, "send it and return at once, without waiting for an answer");
    auto* cancel = app.add_subcommand("cancel", "clear the route: the robot brakes and stops");
    cancel->add_flag("--no-wait", no_wait, "send it and return at once, without waiting for an answer");
    ctl::ObstacleRequest obstacle;
    auto* obstacles = app.add_subcommand("obstacle", "boxes in the simulated world that the robot's map does not have "
                                                     "(docs/maps.md)");
    obstacles->require_subcommand(1);
    auto* obstacle_add = obstacles->add_subcommand("add", "put a box from X_MIN Y_MIN to X_MAX Y_MAX (metres) in the "
                                                          "simulated world; prints the simulator's answer");
    obstacle_add->add_option("x_min", obstacle.x_min, "west side, m")->required();
    obstacle_add->add_option("y_min", obstacle.y_min, "south side, m")->required();
    obstacle_add->add_option("x_max", obstacle.x_max, "east side, m")->required();
    obstacle_add->add_option("y_max", obstacle.y_max, "north side, m")->required();
    obstacle_add->add_option("--name", obstacle.name, "its name (default: obstacle-N)");
    auto* obstacle_remove = obstacles->add_subcommand("remove", "take the obstacle NAME away");
    obstacle_remove->add_option("name", obstacle.name, "the obstacle's name (diddy-ctl obstacle list)")->required();
    auto* obstacle_clear = obstacles->add_subcommand("clear", "take every obstacle away (the map's walls stay)");
    obstacles->add_subcommand("list", "the simulated world's map and obstacles");
    ctl::MoveRequest move;
    std::vector<std::string> move_goal;
    double move_within_s = 600.0;
    auto* move_command = app.add_subcommand("move", "send --robot NAME to a place of the traffic component's lane graph, "
                                                    "or to the lane node nearest X Y (docs/traffic.md)");
    move_command->add_option("goal", move_goal, "PLACE, or X Y in metres");
    move_command->add_flag("--cancel", move.cancel, "stop the robot's move: it stops at the next node it may stop at");
    move_command->add_flag("--wait", move.wait, "return when the robot's pathfinder says it arrived");
    move_command->add_option("--within", move_within_s, "seconds --wait waits before it gives up")->capture_default_str();
    auto* traffic = app.add_subcommand("traffic", "every robot of the traffic component's fleet: its state, node, goal, "
                                                  "what it waits for");
    ctl::TaskRequest task;
    auto* tasks = app.add_subcommand("task", "the dispatcher's transport tasks (docs/tasks.md)");
    tasks->require_subcommand(1);
    tasks->fallthrough();  // --json, --robot and --timeout after the verb too (its verbs inherit it)
    auto* task_add = tasks->add_subcommand("add", "have a robot take a load from PICKUP to DROPOFF; prints the "
                                                  "dispatcher's answer once the task is stored");
    task_add->add_option("pickup", task.pickup, "where the load is: a station of the lane graph")->required();
    task_add->add_option("dropoff", task.dropoff, "where it goes: a station of the lane graph")->required();
    task_add->add_option("--deadline", task.deadline_s, "seconds it may take to be delivered (default: no deadline)")
        ->check(deadline_problem);
    auto* task_cancel = tasks->add_subcommand("cancel", "cancel the task ID; prints the dispatcher's answer");
    task_cancel->add_option("id", task.task_id, "the task's ID (diddy-ctl task list)")->required();
    auto* task_list = tasks->add_subcommand("list", "the dispatcher's tasks: state, robot, deadline (--robot NAME: "
                                                    "only that robot's)");
    auto* adaptation = app.add_subcommand("adaptation", "the adaptation components: mode, each rule's state, the "
                                                        "last decisions");
    auto* calibrate = app.add_subcommand("calibrate", "calibrate a sensor by moving the robot (docs/calibration.md)");
    calibrate->require_subcommand(1);
    ctl::CalibrateCommands calibrations(*calibrate);  // diddy-calibrate's too (apps/diddy-calibrate)

    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;
    if (calibrations.parsed()) calibrations.block_termination_signals();  // before the bus's threads start
    if (no_wait && route.arrival) {
        std::cerr << "diddy-ctl: goto --wait waits for the arrival, --no-wait for nothing: give one of them\n";
        return 2;
    }

    const auto bus = ctl::open_bus(options, "diddy-ctl");
    if (!bus) return kNoAnswer;
    host_client::HostClient client(*bus);
    bus->start();

    if (go->parsed() || cancel->parsed()) {
        route.cancel = cancel->parsed();
        route.answer = !no_wait;
        route.answer_timeout = timeout_of(options);
        route.within = std::chrono::milliseconds(static_cast<int64_t>(within_s * 1000));
        route.json = options.json;
        route.robot = options.robot;
        return ctl::run_route_command(*bus, client, route);
    }
    if (obstacles->parsed()) {
        obstacle.verb = obstacle_add->parsed()      ? ctl::ObstacleRequest::Verb::add
                        : obstacle_remove->parsed() ? ctl::ObstacleRequest::Verb::remove
                        : obstacle_clear->parsed()  ? ctl::ObstacleRequest::Verb::clear
                                                    : ctl::ObstacleRequest::Verb::list;
        obstacle.timeout = timeout_of(options);
        obstacle.json = options.json;
        return ctl::run_obstacle_command(*bus, obstacle);
    }
    if (move_command->parsed()) {
        if (move.cancel == !move_goal.empty() || move_goal.size() > 2) {
            std::cerr << "diddy-ctl: move takes a PLACE, or X Y, or --cancel alone, e.g. diddy-ctl --robot r1 move "
                         "shelf-3-high\n";
            return 2;
        }
        if (move_goal.size() == 2) {
            try {
                move.point = {std::stod(move_goal[0]), std::stod(move_goal[1])};
            } catch (const std::exception&) {
                std::cerr << "diddy-ctl: move " << move_goal[0] << " " << move_goal[1]
                          << ": X Y must be numbers in metres (or give one PLACE)\n";
                return 2;
            }
        } else if (move_goal.size() == 1) {
            move.place = move_goal[0];
        }
        move.robot = options.robot;
        move.timeout = timeout_of(options);
        move.within = std::chrono::milliseconds(static_cast<int64_t>(move_within_s * 1000));
        move.json = options.json;
        return ctl::run_move_command(*bus, move);
    }
    if (traffic->parsed()) return ctl::show_traffic(*bus, timeout_of(options), options.json);
    if (task_add->parsed() || task_cancel->parsed()) {
        task.cancel = task_cancel->parsed();
        task.timeout = timeout_of(options);
        task.json = options.json;
        return ctl::run_task_command(*bus, task);
    }
    if (task_list->parsed()) return ctl::show_tasks(*bus, options.robot, timeout_of(options), options.json);
    if (adaptation->parsed()) return ctl::show_adaptation(*bus, options.robot, timeout_of(options), options.json);
    if (calibrations.parsed()) {
        return calibrations.run(*bus, client, {"diddy-ctl", options.host, options.json, timeout_of(options),
                                               ctl::command_line_of("diddy-ctl", argc, argv), options.robot});
    }
    if (list->parsed()) return show_hosts(client, *bus, options, false);
    if (status->parsed()) return show_hosts(client, *bus, options, true);
    if (install->parsed()) {
        // A path that exists here is made absolute; otherwise it is the host's to resolve.
        std::error_code error;
        if (fs::exists(options.path, error)) options.path = fs::absolute(options.path).string();
        return send_verb(client, *bus, options, "install");
    }
    for (const auto& [verb, command] : verbs) {
        if (command->parsed()) return send_verb(client, *bus, options, verb);
    }
    return 2;
}
