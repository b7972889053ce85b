#!/usr/bin/env bash
# The control panel's mistakes, without a browser: each one a user can make gets a message that
# says what to do. In the config: a port in use, an address not of this machine, a token file
# missing or too short, a typo. Over HTTP: a body that is not JSON or not sent as JSON, a
# request from another site's page, a point outside the arena, a component that is not there,
# a library not in the install list, the panel asked to stop itself, no pathfinder to answer,
# one browser too many, and a wrong token.
source "$(dirname "$0")/lib.sh"

panel_host() {  # panel_host NAME [CONTROL_PANEL_KEYS]: a host with a panel and command_log
  cat >"$WORK/$1.toml" <<TOML
[host]
load = ["$DIDDY_COMPONENTS/command_log.so", "$DIDDY_COMPONENTS/control_panel.so"]
[control_panel]
${2:-}
TOML
  start_host "$1" --config "$WORK/$1.toml"
}

# http METHOD PATH [BODY] [HEADER...]: prints "STATUS MESSAGE" of the panel on port 8090.
http() {
  python3 - "$@" <<'PY'
import json, sys, urllib.error, urllib.request
method, path = sys.argv[1], sys.argv[2]
body = sys.argv[3].encode() if len(sys.argv) > 3 and sys.argv[3] != "-" else None
request = urllib.request.Request("http://127.0.0.1:8090" + path, data=body, method=method)
if body is not None:
    request.add_header("Content-Type", "application/json")
for header in sys.argv[4:]:
    name, value = header.split(": ", 1)
    request.add_header(name, value)
try:
    with urllib.request.urlopen(request, timeout=10) as answer:
        status, text = answer.status, answer.read()
except urllib.error.HTTPError as error:
    status, text = error.code, error.read()
print(status, json.loads(text).get("message", ""))
PY
}

expect_http() {  # expect_http "WHAT" STATUS PATTERN METHOD PATH [BODY] [HEADER...]
  local what=$1 status=$2 pattern=$3 answer
  shift 3
  answer=$(http "$@") || fail "$what: the request failed: $answer"
  grep -Eq -- "^$status .*$pattern" <<<"$answer" || fail "$what: expected $status and /$pattern/, got: $answer"
  echo "ok - $what: $answer"
}

# --- In the config ---------------------------------------------------------------------------
# request_timeout_ms bounds the wait for a pathfinder that is not there, and also for the host's
# answer to a request that works: long enough for a busy machine's host to answer.
panel_host one "port = 8090
max_clients = 1
request_timeout_ms = 2000"
expect_state one control_panel ACTIVE
panel_host two "port = 8090"
expect_state two control_panel FAILED
expect_output "a port in use names the port and the key to change" \
  "cannot listen on 127\.0\.0\.1:8090: Address already in use .*set \[control_panel\] port to a free one, e\.g\. 8091" \
  ctl --host two list
panel_host three "bind = \"0.0.0.0\"
port = 8092
token_file = \"$WORK/no-such-token\""
expect_state three control_panel FAILED
expect_output "a token file that cannot be read says how to write one" \
  "token_file = \"$WORK/no-such-token\" cannot be read: write a token of at least 16 characters into it" \
  ctl --host three list
echo "short" >"$WORK/short-token"
panel_host four "bind = \"0.0.0.0\"
port = 8093
token_file = \"$WORK/short-token\""
expect_output "a token too short says how long it must be" \
  "holds a token of 5 characters: write one of at least 16" ctl --host four list
panel_host five "bind = \"192.0.2.1\"
port = 8094"
expect_output "an address not of this machine says what to bind to" \
  "cannot listen on 192\.0\.2\.1:8094: Cannot assign requested address: set \[control_panel\] bind to an address of this machine" \
  ctl --host five list
panel_host six "prot = 8095"
expect_output "a typo in a key names it and the known ones" "prot.*port" ctl --host six list

# --- Over HTTP -------------------------------------------------------------------------------
expect_http "a body that is not JSON" 400 "not a JSON object .*send one like" POST /api/route "goto 2 3"
expect_http "a body not sent as JSON" 415 "Content-Type: application/json" POST /api/route - "Content-Type: text/plain"
expect_http "a request from another site's page" 403 "another site \(Origin http://evil.example\)" \
  POST /api/route '{"action": "cancel"}' "Origin: http://evil.example"
expect_http "a point outside the arena" 400 "\(12, 3\) is outside the arena, x from 0 to 10 m" \
  POST /api/route '{"action": "goto", "x": 12, "y": 3}'
expect_http "an action the pathfinder does not know" 400 "\"fly\" is not one of goto, append, cancel" \
  POST /api/route '{"action": "fly", "x": 1, "y": 1}'
expect_http "no pathfinder to answer" 504 "no pathfinder answered within 2000 ms: is one running\?" \
  POST /api/route '{"action": "goto", "x": 2, "y": 3}'
expect_http "a component that is not there" 400 "host one has no component \"comand_log\": it has command_log, control_panel" \
  POST /api/host '{"host": "one", "verb": "stop", "component": "comand_log"}'
expect_http "a host that is not there" 400 "host \"lab\" is not on the bus: the hosts heard are" \
  POST /api/host '{"host": "lab", "verb": "stop", "component": "command_log"}'
expect_http "a verb the host does not know" 400 "verb \"restart\" is not one the host knows" \
  POST /api/host '{"host": "one", "verb": "restart", "component": "command_log"}'
expect_http "a library not in the install list" 400 "\"/tmp/evil.so\" is not in the install list" \
  POST /api/host '{"host": "one", "verb": "install", "path": "/tmp/evil.so"}'
expect_http "the panel asked to stop itself" 400 "the panel cannot stop itself .*use diddy-ctl stop control_panel" \
  POST /api/host '{"host": "one", "verb": "stop", "component": "control_panel"}'
expect_http "a good request still works" 200 "one: stopped command_log" \
  POST /api/host '{"host": "one", "verb": "stop", "component": "command_log"}'
expect_state one command_log RESOLVED

# One browser too many (max_clients = 1): the second stream is refused, saying which key.
python3 - <<'PY' || fail "the second stream was not refused with 503"
import json, urllib.error, urllib.request
first = urllib.request.urlopen("http://127.0.0.1:8090/api/events", timeout=10)
assert first.readline().startswith(b"event: state"), "the first stream sends no state"
try:
    urllib.request.urlopen("http://127.0.0.1:8090/api/events", timeout=10)
    raise SystemExit("the second stream was accepted")
except urllib.error.HTTPError as error:
    message = json.loads(error.read())["message"]
    assert error.code == 503 and "max_clients" in message, (error.code, message)
    print(f"ok - one browser too many: 503 {message}")
first.close()
PY

# A token of its own from a file, bound beyond loopback: without it or with another, 403.
echo "0123456789abcdef0123456789abcdef" >"$WORK/token"
panel_host seven "bind = \"0.0.0.0\"
port = 8096
token_file = \"$WORK/token\""
# The host answers once its bus is up; the panel logs its link when it has started, a moment later.
wait_for_output "control panel on http://0.0.0.0:8096/\?token=0123456789abcdef0123456789abcdef" cat "$WORK/seven.log"
grep -q "control panel on http://0.0.0.0:8096/?token=0123456789abcdef0123456789abcdef" "$WORK/seven.log" ||
  fail "the panel did not log its link with the token from the file: $(grep 'control panel' "$WORK/seven.log")"
for offered in "" "X-Diddy-Token: 0123456789abcdef0123456789abcdee"; do
  answer=$(python3 - "$offered" <<'PY'
import sys, urllib.error, urllib.request
request = urllib.request.Request("http://127.0.0.1:8096/api/host", method="POST",
                                 data=b'{"host": "seven", "verb": "stop", "component": "command_log"}')
request.add_header("Content-Type", "application/json")
if sys.argv[1]:
    name, value = sys.argv[1].split(": ", 1)
    request.add_header(name, value)
try:
    urllib.request.urlopen(request, timeout=10)
    print("accepted")
except urllib.error.HTTPError as error:
    print(error.code, error.read().decode())
PY
)
  grep -q "^403 .*open the link with ?token=" <<<"$answer" || fail "control without the right token was not refused with 403: $answer"
done
echo "ok - bound beyond loopback, control without the token or with another is refused with 403"
expect_state seven command_log ACTIVE
