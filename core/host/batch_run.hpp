#pragma once
// A batch run (diddy-host --batch LOG): a headless experiment whose host keeps its messages in
// the host, writes them to an LCM event log, takes its command from the config's [batch]
// table and exits when the route is over. What the config must say for that, and what it must
// not ask for: everything that needs the wire (docs/simulation.md, "A batch run").

#include "load_spec.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace diddy::host {

struct BatchConfig {
    double goto_x = 0.0;  // [batch] goto = [X, Y]: the destination, sent as diddy-ctl goto --wait sends it
    double goto_y = 0.0;
    std::chrono::milliseconds within{std::chrono::seconds(120)};  // [batch] within_s: wall time for the route
};

// Reads the [batch] table; throws ConfigError naming the file, the key and the fix (no
// table, no goto, a bad one, an unknown key).
BatchConfig read_batch_config(const std::filesystem::path& file);

// Why this host cannot run as a batch run ("" when it can): a pathfinder that reads its
// measurements through the whiteboard (source = "whiteboard", its default) needs
// diddy-dbwriter on the wire; an isolated instance runs in a child host on the wire; a host
// with in_host_delivery = false asks for the wire itself.
std::string batch_refusal(const std::optional<std::filesystem::path>& file, const std::vector<LoadSpec>& loads,
                          const std::set<std::string>& isolate, bool in_host_delivery);

}  // namespace diddy::host
