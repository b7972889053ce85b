#pragma once
// A batch run's route (diddy-host --batch): what diddy-ctl goto, goto --append and goto --wait
// would send, from the config's [batch] table, on this host's own bus. The simulator (the
// load list's last instance, held RESOLVED) starts once the whole route is taken, so every run
// of a config is the same run; it stops as soon as the route is over, so the run's event log
// ends at its arrival and no robot time is simulated that nobody asked for.

#include "batch_run.hpp"
#include "bus.hpp"
#include "host_client.hpp"

#include <string>
#include <vector>

namespace diddy::host {

struct BatchRoute {
    const BatchConfig& batch;
    std::string host;                        // this host's name, for its requests
    std::vector<std::string> loaded;         // the load list's instances, in order: the last is held back
    bool json = false;                       // the report as diddy-ctl --json goto --wait prints it
};

// Sends the route, waits for its end and prints the report. Returns diddy-ctl goto --wait's
// exit code (route_commands.hpp).
int run_batch_route(runtime::Bus& bus, host_client::HostClient& client, const BatchRoute& route);

}  // namespace diddy::host
