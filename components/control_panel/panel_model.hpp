#pragma once
// Everything the page shows, from the newest message of each kind on the bus, and the state
// object the page is sent (docs/control-panel.md). Not thread-safe: the component locks it,
// since the bus handlers write it and the HTTP threads read it.

#include "fleet_view.hpp"
#include "freshness.hpp"
#include "panel_requests.hpp"
#include "panel_settings.hpp"
#include "route_mirror.hpp"
#include "sample_history.hpp"
#include "world_map.hpp"

#include <diddy/adaptation_status_t.hpp>
#include <diddy/battery_t.hpp>
#include <diddy/command_reply_t.hpp>
#include <diddy/command_t.hpp>
#include <diddy/costmap_t.hpp>
#include <diddy/dbwriter_status_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/host_status_t.hpp>
#include <diddy/hw_status_t.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/route_t.hpp>
#include <diddy/sim_world_t.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::panel {

class PanelModel {
public:
    // At most this many hosts, writers, adaptations and drivers each: the ones heard longest ago go.
    static constexpr std::size_t kMaxEntries = 64;

    PanelModel(const PanelSettings& settings, std::string instance, int own_pid, bool token_required);

    void on_physical_state(const physical_state_t& state, int64_t now_ms);
    void on_ground_truth(const ground_truth_t& truth, int64_t now_ms);
    void on_engine_power(const engine_power_t& power, int64_t now_ms);
    void on_battery(const battery_t& battery, int64_t now_ms);
    void on_host_status(const host_status_t& status, int64_t now_ms);
    void on_dbwriter_status(const dbwriter_status_t& status, int64_t now_ms);
    void on_adaptation_status(const adaptation_status_t& status, int64_t now_ms);
    void on_hw_status(const hw_status_t& status, int64_t now_ms);
    void on_command(const command_t& command);
    void on_command_reply(const command_reply_t& reply, int64_t now_ms);
    // The simulator's world: its map (loaded to be drawn when no costmap is) and obstacles.
    void on_sim_world(const sim_world_t& world, int64_t now_ms);
    void on_costmap(const costmap_t& costmap, int64_t now_ms);
    void on_planned_route(const route_t& route, int64_t now_ms);
    // Range measurements are kept, the newest per sensor; other measurements are not shown.
    void on_measurement(const measurement_t& measurement, int64_t now_ms);
    // A fleet's statuses and its robots' own channels (fleet_view.hpp).
    void on_traffic_status(const traffic_status_t& status, int64_t now_ms);
    void on_dispatcher_status(const dispatcher_status_t& status, int64_t now_ms);
    void on_fleet_estimate(const std::string& robot, const physical_state_t& state, int64_t now_ms);
    void on_fleet_truth(const std::string& robot, const ground_truth_t& truth, int64_t now_ms);
    void on_fleet_route(const std::string& robot, const route_t& route, int64_t now_ms);
    const FleetView& fleet() const { return fleet_; }
    // Ten times a second: a sample of the trails and plots, when an estimate came since the last.
    void take_sample(int64_t now_ms);

    nlohmann::json state(int64_t now_ms) const;
    nlohmann::json history() const;
    // The map's cells for GET /api/map (WorldMap::picture); the state has only its summary.
    nlohmann::json map_picture() const { return world_map_.picture(); }
    // What the page draws and where a destination may be set: the map's extent when a map is
    // drawn, else the arena_* keys.
    ArenaBounds arena() const;
    // Changes with every message: a stream sends a state only when it changed (or its ages did).
    uint64_t version() const { return version_; }

    // The hosts and their instances, the panel's own host, and the install list.
    BusView bus_view(const std::set<std::string>& libraries) const;
    // The directories the running components were loaded from.
    std::set<std::string> component_directories() const;
    // Why the bus is a simulation, for the install list (library_list.hpp): "host sim runs on
    // simulated time" or "host lab has the simulator loaded"; "" when no host heard does.
    std::string simulation() const;

private:
    template <class Message>
    struct Entry {
        Message message;
        Heard heard;
    };
    template <class Message>
    void remember(std::map<std::string, Entry<Message>>& entries, const std::string& key, const Message& message,
                  int64_t now_ms);
    template <class Message, class ToJson>
    nlohmann::json entries_json(const std::map<std::string, Entry<Message>>& entries, ToJson to_json,
                                int64_t now_ms, bool reports_once_a_second = true) const;
    nlohmann::json source(const Heard& heard, int64_t now_ms, bool reports_once_a_second = false) const;

    PanelSettings settings_;
    std::string instance_;
    int own_pid_;
    bool token_required_;
    std::string own_host_;

    std::optional<physical_state_t> estimate_;
    std::optional<ground_truth_t> truth_;
    std::optional<engine_power_t> power_;
    std::optional<battery_t> battery_;
    Heard estimate_heard_, truth_heard_, power_heard_, battery_heard_;
    int64_t sampled_estimate_ms_ = 0;  // the estimate's heard time at the last sample

    std::map<std::string, Entry<host_status_t>> hosts_;
    std::map<std::string, Entry<dbwriter_status_t>> dbwriters_;
    std::map<std::string, Entry<adaptation_status_t>> adaptations_;
    std::map<std::string, Entry<hw_status_t>> hardware_;

    std::vector<sim_box_t> obstacles_;
    Heard sim_world_heard_;
    WorldMap world_map_;
    std::optional<route_t> planned_route_;
    Heard planned_route_heard_;
    std::map<std::string, Entry<measurement_t>> ranges_;

    FleetView fleet_;

    RouteMirror route_;
    SampleHistory history_;
    uint64_t version_ = 0;
};

}  // namespace diddy::panel
