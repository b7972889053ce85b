#!/usr/bin/env bash
# The installed SDK, used the way docs/writing-a-component.md tells a user: install this
# build tree into a prefix, build a component of our own outside the tree against it, and
# run it in the installed diddy-host, installed there with the installed diddy-ctl.
source "$(dirname "$0")/lib.sh"
: "${DIDDY_BUILD_DIR:?set by CMake}"
source_dir=$(cd "$(dirname "$0")/../.." && pwd)

prefix=$WORK/prefix
cmake --install "$DIDDY_BUILD_DIR" --prefix "$prefix" >"$WORK/install.log" 2>&1 || fail "cmake --install failed"
for file in bin/diddy-host bin/diddy-ctl bin/diddy-dbwriter bin/diddy-trace lib/diddy/components/command_log.so \
  include/diddy/component.hpp include/diddy/command_t.hpp include/diddy/wire_check.hpp \
  lib/cmake/diddy/diddyConfig.cmake lib/cmake/diddy/diddyConfigVersion.cmake share/diddy/config/simulation.toml \
  share/diddy/python/diddy/command_t.py; do
  [ -e "$prefix/$file" ] || fail "cmake --install put no $file under the prefix"
done
echo "ok - cmake --install puts the programs, components, headers and the CMake package under the prefix"
# Relocatable: no installed text file (CMake package, scripts, headers) points back into the
# tree. Binaries (-I) are left out: their debug information names the sources.
tree_paths=(-e "$DIDDY_BUILD_DIR" -e "$source_dir")
! grep -rlIF "${tree_paths[@]}" "$prefix" >/dev/null ||
  fail "installed files name the build or source tree: $(grep -rlIF "${tree_paths[@]}" "$prefix")"
echo "ok - no installed text file names a path of the build or source tree"

# A component of our own, in a directory of its own: it answers every route command with
# the destination scaled by its config's `scale`.
component=$WORK/waypoint_echo
mkdir "$component"
cat >"$component/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(waypoint_echo LANGUAGES CXX)
find_package(diddy 0.1 REQUIRED)
diddy_add_component(waypoint_echo SOURCES waypoint_echo.cpp)
CMAKE
cat >"$component/waypoint_echo.cpp" <<'CPP'
#include <diddy/channels.hpp>
#include <diddy/command_reply_t.hpp>
#include <diddy/command_t.hpp>
#include <diddy/register_component.hpp>

#include <string>

class WaypointEcho final : public diddy::Component {
public:
    explicit WaypointEcho(diddy::Context& context)
        : Component(context), scale_(config().get<double>("scale", 1.0, diddy::above(0.0))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>(diddy::channel::command, [this](const diddy::command_t& command) {
            diddy::command_reply_t reply{};
            reply.utime = context().clock().now_utime();
            reply.request_id = command.request_id;
            reply.pathfinder = context().name();
            reply.accepted = true;
            reply.message = "echo " + std::to_string(command.x * scale_) + " " + std::to_string(command.y * scale_);
            context().publish(diddy::channel::command_reply, reply);
            log().info("echoed request {}", command.request_id);
        });
        return diddy::Result::success("scale " + std::to_string(scale_));
    }

private:
    const double scale_;
};

DIDDY_REGISTER_COMPONENT(WaypointEcho, "waypoint_echo", "0.1.0")
CPP
cmake -S "$component" -B "$component/build" -DCMAKE_PREFIX_PATH="$prefix" >"$WORK/component-build.log" 2>&1 ||
  fail "configuring the component against the installed SDK failed"
cmake --build "$component/build" >>"$WORK/component-build.log" 2>&1 || fail "building the component failed"
library=$component/build/components/waypoint_echo.so
[ -f "$library" ] || fail "diddy_add_component wrote no $library"
echo "ok - a component outside the tree builds with find_package(diddy) and diddy_add_component"

# From here on every program is the installed one (lib.sh runs $DIDDY_BIN's).
DIDDY_BIN=$prefix/bin

cat >"$WORK/echo.toml" <<'TOML'
[waypoint_echo]
scale = 2.0
[echo_out_of_range]
scale = -1.0
TOML
start_plain_host oot --component-dir "$component/build/components" --config "$WORK/echo.toml"
# Without --component-dir the installed host loads from its own prefix's lib/diddy/components.
start_plain_host installed --load "$prefix/lib/diddy/components/command_log.so"
expect_state installed command_log ACTIVE

expect_output "the installed diddy-ctl installs the out-of-tree component" 'installed and started waypoint_echo' \
  ctl --host oot install "$library"
expect_state oot waypoint_echo ACTIVE
expect_output "it answers a route command, scaled by its config" '^waypoint_echo: echo 3\.000000 5\.000000$' \
  ctl goto 1.5 2.5
grep -q "echoed request" "$WORK/oot.log" || fail "the component's log line is not in the host's log"
echo "ok - its log line is in the host's log"
# The installed diddy_add_component's flags (-fno-gnu-unique) are what let the host unload it.
expect_output "a reload really unloads it" 'reloaded waypoint_echo .* old library unmapped' ctl reload waypoint_echo
grep -q "command #1: GOTO (1.50, 2.50)" "$WORK/installed.log" || fail "the installed command_log did not log the command"
echo "ok - the installed command_log, found in the default directory, logged the command"

expect_refusal "an instance whose config is out of range is refused, saying why" 1 'scale = -1: must be above 0' \
  ctl --host oot install "$library" --name echo_out_of_range
expect_state oot echo_out_of_range FAILED
expect_refusal "the host without --component-dir loads only from its defaults" 1 'not in a component directory' \
  ctl --host installed install "$library" --name echo_elsewhere

for host in oot installed; do
  pid_var=PID_$host
  kill -TERM "${!pid_var}"
  status=0
  wait "${!pid_var}" || status=$?
  [ "$status" -eq 0 ] || fail "the installed host $host exited $status after SIGTERM"
done
echo "ok - both installed hosts stop on SIGTERM"
