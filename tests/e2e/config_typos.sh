#!/usr/bin/env bash
# A typo in a config never passes silently: a key a component does not read makes it FAILED
# with the key, its file and line, the nearest known one and the list; a table that names no instance is the
# host's problem in diddy-ctl list.
source "$(dirname "$0")/lib.sh"

cat >"$WORK/typos.toml" <<TOML
[host]
load = ["$DIDDY_COMPONENTS/pathfinder.so", "$DIDDY_COMPONENTS/command_log.so", "$DIDDY_COMPONENTS/robot.so"]
[pathfinder]
source = "direct"
destinaton_margin_m = 0.2
[command_log]
chanel = "DIDDY_COMMAND"
[pathfnder]
start_x = 2.0
TOML
start_host typos --config "$WORK/typos.toml"
expect_state typos pathfinder FAILED
expect_output "a misspelt key of the pathfinder is named, with the one it meant" \
  "pathfinder: config \[pathfinder\]: unknown key 'destinaton_margin_m' at .*typos.toml:5 \(did you mean destination_margin_m\?\); the keys it reads: .*stale_after_ms" \
  ctl list
expect_state typos command_log FAILED
expect_output "a misspelt key of command_log too" "command_log: config \[command_log\]: unknown key 'chanel' at .*typos.toml:7 \(did you mean channel\?\)" \
  ctl list
expect_state typos robot ACTIVE
expect_output "a table that names no instance is the host's problem" \
  "host typos: config .*typos.toml: \[pathfnder\] names no instance on this host \(a typo\?\)" ctl list
json=$(ctl --json list)
python3 - "$json" <<'PY' || fail "--json list lacks the host's problem or the FAILED reason"
import json, sys
host = json.loads(sys.argv[1])[0]
assert "[pathfnder]" in host["problem"], host
failed = {c["name"]: c for c in host["components"]}
assert "destinaton_margin_m" in failed["pathfinder"]["error"], failed["pathfinder"]
PY
echo "ok - --json shows them too"

# Fixed and started again: the file is read anew.
sed -i 's/^destinaton_margin_m/destination_margin_m/; s/^chanel/channel/; s/^\[pathfnder\]/[unused_table]/' "$WORK/typos.toml"
expect_output "the fixed pathfinder starts" "started pathfinder" ctl start pathfinder
expect_output "the fixed command_log starts" "started command_log" ctl start command_log
expect_state typos pathfinder ACTIVE
