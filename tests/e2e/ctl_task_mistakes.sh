#!/usr/bin/env bash
# diddy-ctl task with no dispatcher on the bus says so, with what it needs, and exits 3; a
# command line it cannot take is bad usage (exit 2) that names what is wrong.
source "$(dirname "$0")/lib.sh"

# An add waits at least 5 s: the dispatcher answers one only once the whiteboard has stored it.
expect_refusal "task add with no dispatcher names the reply channel and what the dispatcher needs" 3 \
  "no dispatcher answered on DIDDY_TASK_REPLY within 5 s; is one running .* needs the traffic component and diddy-dbwriter running \(docs/tasks.md\)" \
  ctl --timeout 1 task add bay-1 shelf-3-high
expect_refusal "task cancel with no dispatcher likewise" 3 "no dispatcher answered on DIDDY_TASK_REPLY" \
  ctl --timeout 1 task cancel 7
# list waits for the once-a-second status, 1.5 s at least; the options after the verb are taken.
expect_refusal "task list with no dispatcher names the status channel" 3 \
  "no dispatcher reported on DIDDY_DISPATCHER_STATUS within 1.5 s; is one running" \
  ctl task list --timeout 0.5 --json --robot r1

expect_refusal "task with no verb is bad usage" 2 "A subcommand is required" ctl task
expect_refusal "task add without a DROPOFF is bad usage, naming it" 2 "dropoff is required" ctl task add bay-1
expect_refusal "a deadline that is not more than 0 is bad usage, naming the value and the fix" 2 \
  "--deadline: -5 is no number of seconds above 0: give the seconds .* or leave --deadline out" \
  ctl task add bay-1 shelf-3-high --deadline -5
expect_refusal "a task ID that is not a number is bad usage, naming the value" 2 "Could not convert: id = notanumber" \
  ctl task cancel notanumber
