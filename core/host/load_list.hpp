#pragma once
// The host's load list at start-up (`[host] load` and `--load`): every library installed first,
// then the instances started in the list's order, but those of `[host] not_started`, which stay
// RESOLVED until a request starts them (diddy-ctl start NAME; a self-adaptation mode).

#include "component_host.hpp"
#include "load_spec.hpp"

#include <string>
#include <vector>

namespace diddy::host {

// Installs each load (RESOLVED, or FAILED with the reason: the others go on; a relative path is
// found as ComponentDirectories::locate says), then starts the
// resolved ones but those named in not_started, and logs every outcome. Throws ConfigError,
// before anything is started, when a name of not_started is none of the loaded instances.
// hold_back_last: the list's last instance stays RESOLVED too (a batch run starts it once its
// goto is taken: the simulator, which a load list names last). Returns the instances the list
// named, in its order, FAILED ones too.
std::vector<std::string> load_all(ComponentHost& host, const std::vector<LoadSpec>& loads,
                                  const std::vector<std::string>& not_started, bool hold_back_last = false);

// Throws ConfigError naming the first of not_started that is not in `loaded`, the loaded
// names and the fix.
void check_not_started(const std::vector<std::string>& not_started, const std::vector<std::string>& loaded);

}  // namespace diddy::host
