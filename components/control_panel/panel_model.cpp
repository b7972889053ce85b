#include "panel_model.hpp"

#include "message_json.hpp"

#include <diddy/bearing.hpp>

#include <cmath>
#include <filesystem>

namespace diddy::panel {

using nlohmann::json;

namespace {

json optional_number(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json sample_json(const Sample& sample) {
    return {{"t_ms", sample.t_ms},
            {"x", sample.x},
            {"y", sample.y},
            {"truth_x", optional_number(sample.truth_x)},
            {"truth_y", optional_number(sample.truth_y)},
            {"velocity", sample.velocity},
            {"bearing_error_deg", optional_number(sample.bearing_error_deg)},
            {"distance_m", optional_number(sample.distance_m)}};
}

}  // namespace

PanelModel::PanelModel(const PanelSettings& settings, std::string instance, int own_pid, bool token_required)
    : settings_(settings), instance_(std::move(instance)), own_pid_(own_pid), token_required_(token_required) {}

void PanelModel::on_physical_state(const physical_state_t& state, int64_t now_ms) {
    estimate_ = state;
    estimate_heard_.at_ms = now_ms;
    route_.on_destination(state.has_destination ? std::optional<Point>(Point{state.dest_x, state.dest_y}) : std::nullopt,
                          now_ms);
    ++version_;
}

void PanelModel::on_ground_truth(const ground_truth_t& truth, int64_t now_ms) {
    truth_ = truth;
    truth_heard_.at_ms = now_ms;
    ++version_;
}

void PanelModel::on_engine_power(const engine_power_t& power, int64_t now_ms) {
    power_ = power;
    power_heard_.at_ms = now_ms;
    ++version_;
}

void PanelModel::on_battery(const battery_t& battery, int64_t now_ms) {
    battery_ = battery;
    battery_heard_.at_ms = now_ms;
    ++version_;
}

template <class Message>
void PanelModel::remember(std::map<std::string, Entry<Message>>& entries, const std::string& key,
                          const Message& message, int64_t now_ms) {
    entries[key] = {message, Heard{now_ms}};
    while (entries.size() > kMaxEntries) {
        auto oldest = entries.begin();
        for (auto it = entries.begin(); it != entries.end(); ++it) {
            if (it->second.heard.at_ms < oldest->second.heard.at_ms) oldest = it;
        }
        entries.erase(oldest);
    }
    ++version_;
}

void PanelModel::on_host_status(const host_status_t& status, int64_t now_ms) {
    if (status.pid == own_pid_) own_host_ = status.host;
    remember(hosts_, status.host, status, now_ms);
}

void PanelModel::on_dbwriter_status(const dbwriter_status_t& status, int64_t now_ms) {
    remember(dbwriters_, status.name, status, now_ms);
}

void PanelModel::on_adaptation_status(const adaptation_status_t& status, int64_t now_ms) {
    remember(adaptations_, status.instance + "@" + status.host, status, now_ms);
}

void PanelModel::on_hw_status(const hw_status_t& status, int64_t now_ms) {
    remember(hardware_, status.instance + "@" + status.bus, status, now_ms);
}

void PanelModel::on_command(const command_t& command) {
    route_.on_command(command.request_id, command.action, {command.x, command.y});
}

void PanelModel::on_command_reply(const command_reply_t& reply, int64_t now_ms) {
    route_.on_reply(reply.request_id, reply.accepted, now_ms);
    ++version_;
}

void PanelModel::on_sim_world(const sim_world_t& world, int64_t now_ms) {
    obstacles_ = world.obstacles;
    sim_world_heard_.at_ms = now_ms;
    world_map_.on_map_named(world.map);
    ++version_;
}

void PanelModel::on_costmap(const costmap_t& costmap, int64_t now_ms) {
    world_map_.on_costmap(costmap, now_ms);
    ++version_;
}

void PanelModel::on_planned_route(const route_t& route, int64_t now_ms) {
    planned_route_ = route;
    planned_route_heard_.at_ms = now_ms;
    ++version_;
}

void PanelModel::on_measurement(const measurement_t& measurement, int64_t now_ms) {
    if (!range_json(measurement)) return;  // a compass's, an accelerometer's: not drawn
    remember(ranges_, measurement.sensor, measurement, now_ms);
}

void PanelModel::on_traffic_status(const traffic_status_t& status, int64_t now_ms) {
    fleet_.on_traffic_status(status, now_ms);  // may read the lanes file it names: once per name
    ++version_;
}

void PanelModel::on_dispatcher_status(const dispatcher_status_t& status, int64_t now_ms) {
    fleet_.on_dispatcher_status(status, now_ms);
    ++version_;
}

void PanelModel::on_fleet_estimate(const std::string& robot, const physical_state_t& state, int64_t now_ms) {
    fleet_.on_estimate(robot, state, now_ms);
    ++version_;
}

void PanelModel::on_fleet_truth(const std::string& robot, const ground_truth_t& truth, int64_t now_ms) {
    fleet_.on_truth(robot, truth, now_ms);
    ++version_;
}

void PanelModel::on_fleet_route(const std::string& robot, const route_t& route, int64_t now_ms) {
    fleet_.on_route(robot, route, now_ms);
    ++version_;
}

ArenaBounds PanelModel::arena() const { return world_map_.extent().value_or(settings_.arena); }

void PanelModel::take_sample(int64_t now_ms) {
    if (!estimate_ || estimate_heard_.at_ms == sampled_estimate_ms_) return;  // nothing new: no flat lines
    sampled_estimate_ms_ = estimate_heard_.at_ms;
    Sample sample;
    sample.t_ms = now_ms;
    sample.x = estimate_->x;
    sample.y = estimate_->y;
    sample.velocity = estimate_->velocity;
    if (truth_ && now_ms - truth_heard_.at_ms <= settings_.quiet_after.count()) {
        sample.truth_x = truth_->x;
        sample.truth_y = truth_->y;
    }
    if (estimate_->has_destination) {
        const double dx = estimate_->dest_x - estimate_->x, dy = estimate_->dest_y - estimate_->y;
        sample.distance_m = std::hypot(dx, dy);
        const double to_destination = std::atan2(dx, dy) * 180.0 / M_PI;  // compass: 0 north, 90 east
        sample.bearing_error_deg = wrap_turn_deg(to_destination - estimate_->bearing_deg);
    }
    history_.add(sample);
    ++version_;
}

json PanelModel::source(const Heard& heard, int64_t now_ms, bool reports_once_a_second) const {
    const int64_t quiet_after = settings_.quiet_after.count();
    return heard.to_json(now_ms, reports_once_a_second ? std::max(quiet_after, kStatusQuietMs) : quiet_after);
}

template <class Message, class ToJson>
json PanelModel::entries_json(const std::map<std::string, Entry<Message>>& entries, ToJson to_json,
                              int64_t now_ms, bool reports_once_a_second) const {
    json list = json::array();
    for (const auto& [key, entry] : entries) {
        json item = to_json(entry.message);
        item.update(source(entry.heard, now_ms, reports_once_a_second));
        list.push_back(std::move(item));
    }
    return list;
}

json PanelModel::state(int64_t now_ms) const {
    json route = json::array();
    for (const Point& point : route_.waypoints()) route.push_back({{"x", point.x}, {"y", point.y}});
    const Sample* sample = history_.newest();
    const ArenaBounds bounds = arena();
    json obstacles = json::array();
    for (const sim_box_t& box : obstacles_) obstacles.push_back(obstacle_json(box));
    return {
        {"server_time_ms", now_ms},
        {"panel",
         {{"instance", instance_},
          {"host", own_host_},
          {"token_required", token_required_},
          {"update_rate_hz", settings_.update_rate_hz},
          {"quiet_after_ms", settings_.quiet_after.count()},
          {"request_timeout_ms", settings_.request_timeout.count()}}},
        {"arena",
         {{"min_x", bounds.min_x}, {"min_y", bounds.min_y}, {"max_x", bounds.max_x}, {"max_y", bounds.max_y}}},
        {"world_map", world_map_.summary()},
        {"obstacles", obstacles},
        {"planned_route", planned_route_ ? planned_route_json(*planned_route_) : json(nullptr)},
        {"ranges", entries_json(
                       ranges_, [](const measurement_t& measurement) { return *range_json(measurement); }, now_ms,
                       false)},
        {"estimate", estimate_ ? estimate_json(*estimate_) : json(nullptr)},
        {"truth", truth_ ? truth_json(*truth_) : json(nullptr)},
        {"power", power_ ? power_json(*power_) : json(nullptr)},
        {"battery", battery_ ? battery_json(*battery_) : json(nullptr)},
        {"route", route},
        {"fleet", fleet_.to_json(now_ms, settings_.quiet_after.count())},
        {"sample", sample ? sample_json(*sample) : json(nullptr)},
        {"sources",
         {{"estimate", source(estimate_heard_, now_ms)},
          {"truth", source(truth_heard_, now_ms)},
          {"power", source(power_heard_, now_ms)},
          {"battery", source(battery_heard_, now_ms, true)},
          {"sim_world", source(sim_world_heard_, now_ms, true)},
          {"planned_route", source(planned_route_heard_, now_ms, true)}}},
        {"hosts", entries_json(
                      hosts_,
                      [this](const host_status_t& status) {
                          return host_json(status, !own_host_.empty() && status.host == own_host_ ? instance_ : "");
                      },
                      now_ms)},
        {"dbwriters", entries_json(dbwriters_, dbwriter_json, now_ms)},
        {"adaptation", entries_json(adaptations_, adaptation_json, now_ms)},
        {"hardware", entries_json(hardware_, hardware_json, now_ms)},
    };
}

json PanelModel::history() const {
    json samples = json::array();
    for (const Sample& sample : history_.samples()) samples.push_back(sample_json(sample));
    return {{"period_ms", SampleHistory::kPeriodMs}, {"samples", samples}};
}

BusView PanelModel::bus_view(const std::set<std::string>& libraries) const {
    BusView view;
    for (const auto& [name, entry] : hosts_) {
        auto& components = view.components_by_host[name];
        for (const auto& component : entry.message.components) components.insert(component.name);
    }
    view.libraries = libraries;
    view.own_host = own_host_;
    view.own_instance = instance_;
    return view;
}

std::set<std::string> PanelModel::component_directories() const {
    std::set<std::string> directories;
    for (const auto& [name, entry] : hosts_) {
        for (const auto& component : entry.message.components) {
            const std::filesystem::path path(component.path);
            if (path.is_absolute()) directories.insert(path.parent_path().string());
        }
    }
    return directories;
}

std::string PanelModel::simulation() const {
    for (const auto& [name, entry] : hosts_) {
        if (entry.message.sim_time) return "host " + name + " runs on simulated time";
    }
    for (const auto& [name, entry] : hosts_) {
        for (const auto& component : entry.message.components) {
            if (std::filesystem::path(component.path).filename() == "simulator.so") {
                return "host " + name + " has the simulator loaded (" + component.name + ")";
            }
        }
    }
    return "";
}

}  // namespace diddy::panel
