#!/usr/bin/env python3
"""The control panel's cost: the simulated robot in real time, with and without control_panel.so.

One run, one diddy-host (the simulation loop: magnetometer, accelerometer, pathfinder with
source = "direct", robot, simulator at rate 1.0, 10 ms steps), the robot driving a route of
square laps the whole time, in phases:

  baseline         the loop alone, no control_panel.so in the host
  panel, 0         control_panel.so installed into the same host (diddy-ctl install), no client
  panel, N         N simulated browsers: threads reading GET /api/events (N from --clients, 1,5,20)
  baseline again   control_panel.so uninstalled (--no-final-baseline skips it): shows the drift of
                   the run and of the machine, against the first baseline

Per phase: the host's CPU time (/proc/PID/stat utime+stime, % of one core) and per thread
(/proc/PID/task/*/schedstat, grouped: the loop's threads, the panel's), its VmRSS, the machine's
busy CPU (/proc/stat), this script's own CPU (the clients), the events per second each client
received (each one parsed as JSON), and the loop's sensor-to-actuator latency: the simulator
is reloaded (diddy-ctl reload simulator, state handed over) at the start and at the end of
every phase's window, so its report on stop covers that window alone.

Run from anywhere; it waits for /tmp/diddy-build.lock (no build beside it) and runs itself in
a private network namespace (tests/e2e/in_private_network.sh):

  bench/panel/panel-bench.py                 # the full run: 25 s per phase, about 3 minutes
  bench/panel/panel-bench.py --quick         # a smoke run: 5 s per phase
  bench/panel/panel-bench.py --baseline-only # the loop alone, no panel needed

Results: a table on stdout, and bench-results/panel/<time>/results.json (every figure) with
the host's log, its config and the simulator's latency reports. bench/panel/README.md has more.
Only the Python standard library.
"""

import argparse
import ctypes
import datetime
import json
import math
import os
import platform
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
LOCK = "/tmp/diddy-build.lock"
INSIDE_FLAG = "--inside-private-network"
CLK_TCK = os.sysconf("SC_CLK_TCK")
PAGE = os.sysconf("SC_PAGE_SIZE")
HOST_NAME = "panelbench"
PANEL = "control_panel"

# The route: square laps of 3 m from the start (1, 1) facing east, so the robot rotates,
# accelerates, drives and brakes in every phase. A lap takes about 3 minutes; --laps or the
# planned duration decide how many are queued, and a phase that finds the route empty sends it again.
LAP = [(4.0, 1.0), (4.0, 4.0), (1.0, 4.0), (1.0, 1.0)]
LAP_SECONDS = 150.0
NOISY_PRESSURE_PCT = 10.0
# diddy-ctl's wait for an answer: long, as a busy shared machine can hold a host back for seconds.
CTL_TIMEOUT_S = 15.0
STOP_WAIT_S = 10.0  # SIGTERM, then SIGKILL after this  # a window with more CPU pressure than this is marked as disturbed  # a lower bound of a lap's time, to queue enough of them


class BenchError(Exception):
    """A failure with a message that says what to do."""


class Stopped(Exception):
    """SIGINT or SIGTERM: clean up and exit."""


def log(message):
    print(f"panel-bench: {message}", file=sys.stderr, flush=True)


def percentile(values, percent):
    """Nearest rank, as the simulator's latency report."""
    if not values:
        return None
    ordered = sorted(values)
    index = math.ceil(percent / 100.0 * len(ordered))
    return ordered[min(max(index, 1), len(ordered)) - 1]


def ratio(value, base):
    if value is None or base is None or base == 0:
        return None
    return value / base


# ---------------------------------------------------------------------------------------------
# Outside the namespace: check the build, take the lock, run this script again inside.

def build_paths(build_dir):
    return {
        "host": os.path.join(build_dir, "bin", "diddy-host"),
        "ctl": os.path.join(build_dir, "bin", "diddy-ctl"),
        "trace": os.path.join(build_dir, "bin", "diddy-trace"),
        "dbwriter": os.path.join(build_dir, "bin", "diddy-dbwriter"),
        "components": os.path.join(build_dir, "components"),
        "panel": os.path.join(build_dir, "components", "control_panel.so"),
    }


def check_build(args):
    paths = build_paths(args.build_dir)
    missing = [paths[k] for k in ("host", "ctl", "trace") if not os.access(paths[k], os.X_OK)]
    if args.whiteboard and not os.access(paths["dbwriter"], os.X_OK):
        missing.append(paths["dbwriter"])
    for component in ("magnetometer", "accelerometer", "pathfinder", "robot", "simulator"):
        so = os.path.join(paths["components"], component + ".so")
        if not os.path.exists(so):
            missing.append(so)
    if missing:
        raise BenchError("not built: " + ", ".join(missing) +
                         f"; build first: cd {ROOT} && flock {LOCK} cmake --build {os.path.relpath(args.build_dir, ROOT)} -j2")
    if not args.baseline_only and not os.path.exists(paths["panel"]):
        raise BenchError(f"{paths['panel']} is missing: build the control panel first "
                         f"(cd {ROOT} && flock {LOCK} cmake --build {os.path.relpath(args.build_dir, ROOT)} -j2 "
                         "--target control_panel), or run with --baseline-only to measure the loop alone")
    return paths


def in_private_network():
    """Only lo in this process's network namespace (/proc/self/net/dev is per namespace)."""
    with open("/proc/self/net/dev") as f:
        names = [line.split(":")[0].strip() for line in f.readlines()[2:] if ":" in line]
    return names == ["lo"]


def run_outside(argv, args):
    check_build(args)
    command = [os.path.join(ROOT, "tests", "e2e", "in_private_network.sh"), sys.executable,
               os.path.abspath(__file__), INSIDE_FLAG] + argv
    if os.environ.get("DIDDY_BENCH_SHARE_CPU", "0") != "1":
        if shutil.which("flock") is None:
            raise BenchError("flock (util-linux) is not installed; DIDDY_BENCH_SHARE_CPU=1 runs without the lock")
        log(f"waiting for {LOCK}, then holding it while measuring (no build runs beside the benchmark; "
            "DIDDY_BENCH_SHARE_CPU=1 measures without it)")
        command = ["flock", LOCK] + command
    env = dict(os.environ, DIDDY_PANEL_BENCH_INVOKED_LOADAVG=read_loadavg_text())
    # The inner run is in a session of its own: this process forwards Ctrl-C and SIGTERM to it,
    # and it cleans up what it started.
    child = subprocess.Popen(command, env=env, start_new_session=True)

    def forward(signum, _frame):
        try:
            os.killpg(child.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass

    signal.signal(signal.SIGINT, forward)
    signal.signal(signal.SIGTERM, forward)
    status = child.wait()
    # flock may be gone while the run inside still cleans up: wait for its whole group.
    deadline = time.monotonic() + 20.0
    while time.monotonic() < deadline:
        try:
            os.killpg(child.pid, 0)
        except (ProcessLookupError, PermissionError):
            break
        time.sleep(0.1)
    return status


# ---------------------------------------------------------------------------------------------
# /proc readings.

def read_loadavg_text():
    with open("/proc/loadavg") as f:
        return f.read().strip()


def loadavg():
    parts = read_loadavg_text().split()
    return {"1m": float(parts[0]), "5m": float(parts[1]), "15m": float(parts[2]), "text": " ".join(parts[:3])}


def proc_stat_cpu_ticks(pid):
    """utime + stime of a process (its dead threads included), in clock ticks."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # fields 14 and 15 of proc(5)


def vm_rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return None


def machine_ticks():
    """(busy, total) jiffies of all CPUs from /proc/stat."""
    with open("/proc/stat") as f:
        fields = [int(x) for x in f.readline().split()[1:]]
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)
    total = sum(fields[:8])  # guest time is already in user
    return total - idle, total


def cpu_pressure_us():
    """PSI: the total µs some runnable task waited for a CPU (None without /proc/pressure)."""
    try:
        with open("/proc/pressure/cpu") as f:
            for line in f:
                if line.startswith("some "):
                    return int(line.split("total=")[1].split()[0])
    except (OSError, IndexError, ValueError):
        pass
    return None


def tasks(pid):
    """{tid: (comm, cpu_ns)} of the process's threads now."""
    result = {}
    base = f"/proc/{pid}/task"
    try:
        tids = os.listdir(base)
    except FileNotFoundError:
        return result
    for tid in tids:
        try:
            with open(f"{base}/{tid}/comm") as f:
                comm = f.read().strip()
            try:
                with open(f"{base}/{tid}/schedstat") as f:
                    ns = int(f.read().split()[0])
            except (FileNotFoundError, IndexError, ValueError):
                with open(f"{base}/{tid}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
                ns = (int(fields[11]) + int(fields[12])) * 1_000_000_000 // CLK_TCK
            result[int(tid)] = (comm, ns)
        except (FileNotFoundError, ProcessLookupError):
            continue  # the thread ended between the listing and the read
    return result


class ThreadBook:
    """Which of the host's threads is whose: a thread is labelled by what the benchmark did
    when it appeared (the loop's at start and at a simulator reload, the panel's at its
    install and while it runs). Keeps the last CPU time seen of every thread, so one that
    ends within a phase still counts up to its last sample."""

    def __init__(self, pid):
        self.pid = pid
        self.labels = {}   # tid -> label
        self.comms = {}    # tid -> comm
        self.last_ns = {}  # tid -> last cpu ns seen

    def sample(self, label_for_new):
        for tid, (comm, ns) in tasks(self.pid).items():
            if tid not in self.labels:
                self.labels[tid] = label_for_new
            self.comms[tid] = comm
            self.last_ns[tid] = ns

    def snapshot(self):
        return dict(self.last_ns)

    def live(self):
        return set(tasks(self.pid))

    def breakdown(self, before, after, seconds, live_tids):
        """CPU % of one core per label and per (label, comm) between two snapshots."""
        by_label, by_comm, counts = {}, {}, {}
        for tid, ns in after.items():
            delta = ns - before.get(tid, 0)
            label = self.labels.get(tid, "other")
            by_label[label] = by_label.get(label, 0) + delta
            key = f"{label}:{self.comms.get(tid, '?')}"
            by_comm[key] = by_comm.get(key, 0) + delta
        for tid in live_tids:
            label = self.labels.get(tid, "other")
            counts[label] = counts.get(label, 0) + 1
        to_pct = lambda ns: round(100.0 * ns / 1e9 / seconds, 3)
        return {"cpu_pct_by_group": {k: to_pct(v) for k, v in sorted(by_label.items())},
                "cpu_pct_by_group_and_name": {k: to_pct(v) for k, v in sorted(by_comm.items())},
                "threads_by_group": dict(sorted(counts.items()))}


# ---------------------------------------------------------------------------------------------
# The simulated browsers.

class SseClient(threading.Thread):
    """One browser: GET /api/events, the Server-Sent Events parsed, each `state` event's data
    parsed as JSON; keeps every event's arrival time."""

    def __init__(self, index, port, stop):
        super().__init__(name=f"sse-{index}", daemon=True)
        self.index = index
        self.port = port
        self.stop_event = stop
        self.sock = None
        self.status = None
        self.content_type = None
        self.error = None
        self.times = []         # time.monotonic() of each state event
        self.delays_ms = []     # (arrival, its wall clock minus the state's server_time_ms in ms)
        self.sizes = []         # (arrival, bytes of the state event's data)
        self.invalid = []       # (reason, first 200 chars) of events whose data is no JSON object
        self.other_events = {}  # event name -> count, for events that are not `state`
        self.fresh = 0          # state events whose estimate.utime differs from the one before
        self.last_estimate_utime = None
        self.first_event = threading.Event()
        self._lines = []
        self._event = None
        self._data = []
        self._buffer = b""

    # --- SSE (https://html.spec.whatwg.org/multipage/server-sent-events.html), line by line
    def _feed(self, data, now, wall):
        self._buffer += data
        while True:
            cut = self._buffer.find(b"\n")
            if cut < 0:
                return
            line = self._buffer[:cut]
            self._buffer = self._buffer[cut + 1:]
            if line.endswith(b"\r"):
                line = line[:-1]
            self._line(line.decode("utf-8", "replace"), now, wall)

    def _line(self, line, now, wall):
        if line == "":
            if self._data:
                self._dispatch(self._event or "message", "\n".join(self._data), now, wall)
            self._event, self._data = None, []
            return
        if line.startswith(":"):
            return
        field, _, value = line.partition(":")
        if value.startswith(" "):
            value = value[1:]
        if field == "event":
            self._event = value
        elif field == "data":
            self._data.append(value)

    def _dispatch(self, name, data, now, wall):
        if name != "state":
            self.other_events[name] = self.other_events.get(name, 0) + 1
            return
        self.times.append(now)
        self.sizes.append((now, len(data)))
        try:
            state = json.loads(data)
            if not isinstance(state, dict):
                raise ValueError(f"a JSON {type(state).__name__}, not an object")
        except ValueError as error:
            if len(self.invalid) < 5:
                self.invalid.append((str(error), data[:200]))
            else:
                self.invalid.append(("", ""))
            self.first_event.set()
            return
        server_ms = state.get("server_time_ms")
        if isinstance(server_ms, (int, float)):
            self.delays_ms.append((now, wall * 1000.0 - server_ms))
        estimate = state.get("estimate")
        utime = estimate.get("utime") if isinstance(estimate, dict) else None
        if utime is not None and utime != self.last_estimate_utime:
            self.fresh += 1
        self.last_estimate_utime = utime
        self.first_event.set()

    # --- HTTP
    def run(self):
        try:
            self.sock = socket.create_connection(("127.0.0.1", self.port), timeout=5.0)
            self.sock.sendall((f"GET /api/events HTTP/1.1\r\nHost: 127.0.0.1:{self.port}\r\n"
                               "Accept: text/event-stream\r\nCache-Control: no-cache\r\n\r\n").encode())
            head = b""
            while b"\r\n\r\n" not in head:
                chunk = self.sock.recv(65536)
                if not chunk:
                    raise BenchError("the panel closed the connection before its response's headers")
                head += chunk
            head, rest = head.split(b"\r\n\r\n", 1)
            lines = head.decode("latin-1").split("\r\n")
            parts = lines[0].split(" ", 2)
            self.status = int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else None
            headers = {}
            for line in lines[1:]:
                key, _, value = line.partition(":")
                headers[key.strip().lower()] = value.strip()
            self.content_type = headers.get("content-type")
            if self.status != 200:
                body = rest
                try:
                    self.sock.settimeout(1.0)
                    while len(body) < 2000:
                        chunk = self.sock.recv(4096)
                        if not chunk:
                            break
                        body += chunk
                except OSError:
                    pass
                raise BenchError(f"HTTP {lines[0]!r}: {body[:300].decode('utf-8', 'replace').strip()}")
            chunked = "chunked" in headers.get("transfer-encoding", "").lower()
            dechunk = Dechunker() if chunked else None
            data = rest
            while True:
                now, wall = time.monotonic(), time.time()
                if data:
                    self._feed(dechunk.feed(data) if dechunk else data, now, wall)
                    if dechunk and dechunk.finished:
                        raise BenchError("the panel ended the event stream (last chunk)")
                if self.stop_event.is_set():
                    return
                data = self.sock.recv(65536)
                if not data:
                    if self.stop_event.is_set():
                        return
                    raise BenchError("the panel closed the event stream")
        except socket.timeout:
            if not self.stop_event.is_set():
                self.error = "no data for 5 s on the event stream (it should send at least twice a second)"
        except (OSError, BenchError, ValueError) as error:
            if not self.stop_event.is_set():
                self.error = str(error) or type(error).__name__
        finally:
            self.first_event.set()
            if self.sock is not None:
                try:
                    self.sock.close()
                except OSError:
                    pass

    def close(self):
        if self.sock is not None:
            try:
                self.sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass


class Dechunker:
    """HTTP/1.1 chunked transfer coding, incrementally."""

    def __init__(self):
        self.buffer = b""
        self.remaining = 0   # bytes left in the current chunk, then its CRLF
        self.finished = False

    def feed(self, data):
        self.buffer += data
        out = []
        while self.buffer:
            if self.remaining > 0:
                piece = self.buffer[:self.remaining]
                out.append(piece)
                self.buffer = self.buffer[len(piece):]
                self.remaining -= len(piece)
                if self.remaining == 0:
                    self.remaining = -2  # its CRLF
                continue
            if self.remaining < 0:
                skip = min(-self.remaining, len(self.buffer))
                self.buffer = self.buffer[skip:]
                self.remaining += skip
                continue
            cut = self.buffer.find(b"\r\n")
            if cut < 0:
                break
            size = int(self.buffer[:cut].split(b";")[0].strip() or b"0", 16)
            self.buffer = self.buffer[cut + 2:]
            if size == 0:
                self.finished = True
                break
            self.remaining = size
        return b"".join(out)


# ---------------------------------------------------------------------------------------------
# Inside the namespace: the run.

def set_parent_death_signal():
    """In a child before exec: SIGTERM when the benchmark dies, however it dies."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


class Run:
    def __init__(self, args, paths):
        self.args = args
        self.paths = paths
        self.lcm_url = f"udpm://239.255.76.67:{args.lcm_port}?ttl=0"
        self.env = dict(os.environ, LCM_DEFAULT_URL=self.lcm_url)
        self.processes = []  # (name, Popen), stopped in reverse order
        self.clients = []
        self.client_stop = None
        self.host = None
        self.panel_loaded = False
        self.route_sends = []
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        self.out_dir = os.path.join(os.path.abspath(args.output), stamp)
        os.makedirs(self.out_dir, exist_ok=True)
        self.latency_file = os.path.join(self.out_dir, "latency-report.json")
        self.host_log = os.path.join(self.out_dir, "host.log")

    # --- processes
    def start(self, name, command, log_file):
        out = open(log_file, "ab")
        process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                   env=self.env, cwd=self.out_dir, start_new_session=True,
                                   preexec_fn=set_parent_death_signal)
        out.close()
        self.processes.append((name, process))
        return process

    def ctl(self, *arguments, timeout=CTL_TIMEOUT_S, check=True):
        command = [self.paths["ctl"], "--lcm-url", self.lcm_url, "--host", HOST_NAME, "--timeout", f"{timeout:g}", *arguments]
        try:
            done = subprocess.run(command, capture_output=True, text=True, env=self.env, timeout=timeout + 10)
        except subprocess.TimeoutExpired:
            raise BenchError(f"diddy-ctl {' '.join(arguments)} did not return within {timeout + 10:.0f} s")
        if check and done.returncode != 0:
            raise BenchError(f"diddy-ctl {' '.join(arguments)} exited {done.returncode}: "
                             f"{(done.stdout + done.stderr).strip()}; the host's log: {self.host_log}")
        return done

    def host_alive(self):
        if self.host is None or self.host.poll() is not None:
            raise BenchError(f"diddy-host exited ({self.host.returncode if self.host else '?'}); its log: "
                             f"{self.host_log}:\n{tail(self.host_log)}")

    def component_states(self):
        done = self.ctl("--json", "list", timeout=2.0, check=False)
        try:
            hosts = json.loads(done.stdout)
        except ValueError:
            return {}
        return {c["name"]: c for h in hosts if h.get("host") == HOST_NAME for c in h.get("components", [])}

    def cleanup(self):
        self.stop_clients()
        for name, process in reversed(self.processes):
            if process.poll() is None:
                try:
                    os.killpg(process.pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
        deadline = time.monotonic() + STOP_WAIT_S
        for name, process in reversed(self.processes):
            try:
                process.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log(f"{name} (pid {process.pid}) did not stop on SIGTERM within {STOP_WAIT_S:g} s: killed")
                try:
                    os.killpg(process.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                process.wait()
                # A killed host leaves its private copies of libraries behind.
                tmp = os.environ.get("TMPDIR", "/tmp")
                for entry in os.listdir(tmp):
                    if entry.startswith(f"diddy-host.{process.pid}."):
                        shutil.rmtree(os.path.join(tmp, entry), ignore_errors=True)
        self.processes = []

    # --- the host and the loop
    def write_config(self):
        components = self.paths["components"]
        loop = ["magnetometer", "accelerometer", "pathfinder", "robot", "simulator"]  # the simulator last
        load = ", ".join(f'"{os.path.join(components, c + ".so")}"' for c in loop)
        if self.args.whiteboard:
            source = f'source = "whiteboard"\ndatabase = "{os.path.join(self.out_dir, "whiteboard.db")}"'
        else:
            source = 'source = "direct"'
        config = f"""# Written by bench/panel/panel-bench.py: config/simulation.toml's loop, {'through the whiteboard' if self.args.whiteboard else 'source = "direct"'}.
[host]
name = "{HOST_NAME}"
sim_time = true
lcm_url = "{self.lcm_url}"
load = [{load}]

[simulator]
rate = 1.0
step_ms = 10
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90.0
latency_report_path = "{self.latency_file}"

[pathfinder]
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90.0
estimator = "fused"
{source}

# Read when the benchmark installs control_panel.so into the running host.
[{PANEL}]
bind = "127.0.0.1"
port = {self.args.port}
update_rate_hz = {self.args.update_rate_hz}
max_clients = {self.args.max_clients}
"""
        path = os.path.join(self.out_dir, "host.toml")
        with open(path, "w") as f:
            f.write(config)
        return path

    def start_loop(self, laps):
        if self.args.whiteboard:
            db = os.path.join(self.out_dir, "whiteboard.db")
            writer_log = os.path.join(self.out_dir, "dbwriter.log")
            self.start("diddy-dbwriter", [self.paths["dbwriter"], "--database", db, "--lcm-url", self.lcm_url,
                                          "--keep-seconds", "600"], writer_log)
            wait_for(lambda: "measurements from" in read_text(writer_log), 10.0,
                     lambda: f"diddy-dbwriter did not start listening within 10 s: {tail(writer_log)}")
        config = self.write_config()
        self.host = self.start("diddy-host", [self.paths["host"], "--config", config], self.host_log)
        self.book = ThreadBook(self.host.pid)

        def loop_active():
            self.host_alive()
            states = self.component_states()
            return all(states.get(c, {}).get("state") == "ACTIVE"
                       for c in ("magnetometer", "accelerometer", "pathfinder", "robot", "simulator"))
        wait_for(loop_active, 15.0, lambda: f"the loop's components did not all become ACTIVE within 15 s: "
                 f"{self.ctl('list', timeout=2.0, check=False).stdout.strip()}\nthe host's log {self.host_log}:\n{tail(self.host_log)}")
        self.send_route(laps)

    def send_route(self, laps):
        waypoints = LAP * laps
        self.ctl("goto", str(waypoints[0][0]), str(waypoints[0][1]))
        for x, y in waypoints[1:]:
            self.ctl("goto", "--append", str(x), str(y))
        self.route_sends.append({"at_s": round(time.monotonic() - self.t_start, 1), "waypoints": len(waypoints)})
        log(f"route sent: {len(waypoints)} waypoints ({laps} laps of {LAP})")

    def robot_driving(self):
        """A second of DIDDY_PHYSICAL_STATE from diddy-trace (between windows, never in one):
        whether the pathfinder still has a destination, and its movement states."""
        done = subprocess.run([self.paths["trace"], "--lcm-url", self.lcm_url, "--duration", "0.5"],
                              capture_output=True, text=True, env=self.env, timeout=15)
        states, has_destination, last = {}, None, None
        for line in done.stdout.splitlines():
            cells = line.split(",")
            if len(cells) >= 8 and cells[0] == "DIDDY_PHYSICAL_STATE":
                states[cells[6]] = states.get(cells[6], 0) + 1
                has_destination = cells[7].strip().lower() in ("1", "true", "yes")
                last = {"x": cells[2], "y": cells[3], "bearing_deg": cells[4], "velocity": cells[5]}
        return {"has_destination": has_destination, "movement_states": states, "estimate": last}

    def reload_simulator(self):
        self.book.sample(self.default_label())
        if os.path.exists(self.latency_file):
            os.remove(self.latency_file)
        answer = self.ctl("reload", "simulator").stdout.strip()
        self.book.sample("loop")  # the new simulator's thread
        self.host_alive()
        try:
            with open(self.latency_file) as f:
                report = json.load(f)
        except (OSError, ValueError) as error:
            raise BenchError(f"no latency report from the simulator after its reload ({error}); "
                             f"diddy-ctl said: {answer}; the host's log: {self.host_log}")
        return report

    def default_label(self):
        return "panel" if self.panel_loaded else "other"

    # --- the panel
    def install_panel(self):
        self.book.sample(self.default_label())
        answer = self.ctl("install", self.paths["panel"], check=False)
        self.panel_loaded = True
        self.book.sample("panel")
        state = self.component_states().get(PANEL, {})
        if answer.returncode != 0 or state.get("state") != "ACTIVE":
            raise BenchError(f"installing {self.paths['panel']} failed: {(answer.stdout + answer.stderr).strip()}; "
                             f"state {state.get('state', 'ABSENT')}, error: {state.get('error', '')}; "
                             f"the host's log {self.host_log}:\n{tail(self.host_log)}")
        wait_for(lambda: self.http_get("/api/state") is not None, 10.0,
                 lambda: f"the panel does not answer GET http://127.0.0.1:{self.args.port}/api/state within 10 s; "
                 f"the host's log {self.host_log}:\n{tail(self.host_log)}")
        self.book.sample("panel")
        names = sorted({self.book.comms[t] for t, label in self.book.labels.items() if label == "panel"})
        log(f"{PANEL} installed: {answer.stdout.strip()}; its threads are named {names}")
        return answer.stdout.strip()

    def uninstall_panel(self):
        self.book.sample(self.default_label())
        answer = self.ctl("uninstall", PANEL).stdout.strip()
        self.panel_loaded = False
        return answer

    def http_get(self, path):
        """The status line of GET path when it is 200, else None."""
        try:
            connection = socket.create_connection(("127.0.0.1", self.args.port), timeout=2.0)
        except OSError:
            return None
        try:
            connection.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".encode())
            data = b""
            while b"\r\n" not in data:
                chunk = connection.recv(65536)
                if not chunk:
                    break
                data += chunk
        except OSError:
            return None
        finally:
            connection.close()
        status = data.split(b"\r\n", 1)[0]
        return status if status.split(b" ")[1:2] == [b"200"] else None

    # --- clients
    def start_clients(self, count):
        self.client_stop = threading.Event()
        self.clients = [SseClient(i, self.args.port, self.client_stop) for i in range(count)]
        for client in self.clients:
            client.start()
            time.sleep(0.02)  # as browsers opening one after another, not one burst
        deadline = time.monotonic() + 10.0
        for client in self.clients:
            client.first_event.wait(max(0.0, deadline - time.monotonic()))
        self.book.sample("panel")
        failed = [c for c in self.clients if c.error or not c.times]
        if failed:
            details = "; ".join(f"client {c.index}: {c.error or 'no state event within 10 s'}" for c in failed[:5])
            raise BenchError(f"{len(failed)} of {count} clients got no event stream: {details}"
                             + (" (raise --max-clients?)" if any("503" in (c.error or "") for c in failed) else ""))

    def stop_clients(self):
        if self.client_stop is not None:
            self.client_stop.set()
        for client in self.clients:
            client.close()
        for client in self.clients:
            client.join(timeout=3.0)
        clients, self.clients, self.client_stop = self.clients, [], None
        return clients

    # --- a phase
    def measure(self, name, clients_count):
        args = self.args
        self.host_alive()
        driving = self.robot_driving()
        if driving["has_destination"] is False:
            log(f"{name}: the route is done; sending it again")
            self.send_route(max(1, args.laps))
            driving = self.robot_driving()
        time.sleep(args.settle_seconds)

        self.reload_simulator()  # ends the transition's latency window: thrown away
        self.book.sample(self.default_label())
        before = {
            "t": time.monotonic(),
            "host_ticks": proc_stat_cpu_ticks(self.host.pid),
            "threads": self.book.snapshot(),
            "machine": machine_ticks(),
            "pressure": cpu_pressure_us(),
            "self": os.times(),
            "loadavg": loadavg(),
        }
        rss = [vm_rss_kib(self.host.pid)]
        while time.monotonic() - before["t"] < args.phase_seconds:
            time.sleep(min(1.0, max(0.0, args.phase_seconds - (time.monotonic() - before["t"]))))
            self.host_alive()
            self.book.sample(self.default_label())
            rss.append(vm_rss_kib(self.host.pid))
        after = {
            "t": time.monotonic(),
            "host_ticks": proc_stat_cpu_ticks(self.host.pid),
            "machine": machine_ticks(),
            "pressure": cpu_pressure_us(),
            "self": os.times(),
        }
        self.book.sample(self.default_label())
        after["threads"] = self.book.snapshot()
        live = self.book.live()
        latency = self.reload_simulator()  # ends this window: its report is the phase's
        after["loadavg"] = loadavg()
        clients = self.stop_clients() if clients_count else []

        seconds = after["t"] - before["t"]
        t0, t1 = before["t"], after["t"]
        busy = (after["machine"][0] - before["machine"][0]) / CLK_TCK
        self_cpu = (after["self"].user + after["self"].system) - (before["self"].user + before["self"].system)
        host_cpu = 100.0 * (after["host_ticks"] - before["host_ticks"]) / CLK_TCK / seconds
        phase = {
            "name": name,
            "panel_loaded": self.panel_loaded,
            "clients": clients_count,
            "seconds": round(seconds, 3),
            "host_cpu_pct_of_one_core": round(host_cpu, 3),
            "host_threads": self.book.breakdown(before["threads"], after["threads"], seconds, live),
            "host_rss_mib": {"end": kib_to_mib(rss[-1]), "max": kib_to_mib(max((r for r in rss if r), default=None)),
                             "start": kib_to_mib(rss[0])},
            "machine_busy_cores": round(busy / seconds, 3),
            "others_busy_cores_approx": round(busy / seconds - host_cpu / 100.0 - self_cpu / seconds, 3),
            "machine_note": "machine busy is /proc/stat's tick-sampled count (it undercounts short 100 Hz wake-ups, "
                            "so others_busy_cores_approx can be below 0); cpu_pressure_pct is PSI's 'some': the share "
                            "of the window in which a runnable task waited for a CPU",
            "cpu_pressure_pct": None if before["pressure"] is None or after["pressure"] is None else
                                round(100.0 * (after["pressure"] - before["pressure"]) / 1e6 / seconds, 2),
            "bench_clients_cpu_pct_of_one_core": round(100.0 * self_cpu / seconds, 3),
            "loadavg_start": before["loadavg"]["text"],
            "loadavg_end": after["loadavg"]["text"],
            "latency": latency,
            "latency_samples_per_s": round(latency.get("count", 0) / seconds, 1),  # about 100 at 10 ms steps
            "robot_before": driving,
        }
        if clients_count:
            phase["delivery"] = delivery(clients, t0, t1, args.update_rate_hz)
        return phase


def delivery(clients, t0, t1, configured):
    seconds = t1 - t0
    rates, per_client, gaps, delays, sizes, fresh_share = [], [], [], [], [], []
    invalid = 0
    errors = []
    for c in clients:
        inside = [t for t in c.times if t0 <= t <= t1]
        rate = len(inside) / seconds
        rates.append(rate)
        client_gaps = [1000.0 * (b - a) for a, b in zip(inside, inside[1:])]
        gaps.extend(client_gaps)
        delays.extend(d for t, d in c.delays_ms if t0 <= t <= t1)
        sizes.extend(b for t, b in c.sizes if t0 <= t <= t1)
        invalid += len(c.invalid)
        if c.times:
            fresh_share.append(c.fresh / len(c.times))
        if c.error:
            errors.append(f"client {c.index}: {c.error}")
        per_client.append({"index": c.index, "events_per_s": round(rate, 3), "events_in_window": len(inside),
                           "events_total": len(c.times), "invalid_json": len(c.invalid),
                           "invalid_examples": [e for e in c.invalid[:3] if e[0]],
                           "other_events": c.other_events, "max_gap_ms": round(max(client_gaps), 1) if client_gaps else None,
                           "content_type": c.content_type, "error": c.error})
    return {
        "configured_rate_hz": configured,
        "events_per_s": {"median": round(statistics.median(rates), 3), "min": round(min(rates), 3),
                         "max": round(max(rates), 3)},
        "share_of_configured": round(statistics.median(rates) / configured, 4),
        "gap_ms": {"p50": rnd(percentile(gaps, 50)), "p99": rnd(percentile(gaps, 99)), "max": rnd(max(gaps) if gaps else None)},
        "delivery_delay_ms": {"p50": rnd(percentile(delays, 50)), "p99": rnd(percentile(delays, 99)),
                              "note": "arrival (wall clock) minus the state's server_time_ms"},
        "event_bytes_median": statistics.median(sizes) if sizes else None,
        "fresh_estimate_share": round(statistics.median(fresh_share), 4) if fresh_share else None,
        "invalid_json_events": invalid,
        "errors": errors,
        "per_client": per_client,
    }


def fmt_ratio(value):
    return "-" if value is None else f"{value:.2f}"


def rnd(value, digits=1):
    return None if value is None else round(value, digits)


def kib_to_mib(kib):
    return None if kib is None else round(kib / 1024.0, 2)


def read_text(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return ""


def tail(path, lines=15):
    return "\n".join(read_text(path).splitlines()[-lines:])


def wait_for(condition, seconds, message):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.2)
    raise BenchError(message())


def git_state():
    try:
        head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip() != ""
        return f"{head}{' (modified)' if dirty else ''}"
    except OSError:
        return None


# ---------------------------------------------------------------------------------------------
# The table.

def figures(p):
    """The numbers of one phase that the table shows."""
    d = p.get("delivery")
    return {
        "host_cpu_pct": p["host_cpu_pct_of_one_core"],
        "panel_threads_cpu_pct": p["host_threads"]["cpu_pct_by_group"].get("panel") if p["panel_loaded"] else None,
        "rss_mib": p["host_rss_mib"]["end"],
        "rate_median": d["events_per_s"]["median"] if d else None,
        "rate_min": d["events_per_s"]["min"] if d else None,
        "rate_max": d["events_per_s"]["max"] if d else None,
        "gap_p99_ms": d["gap_ms"]["p99"] if d else None,
        "delay_p99_ms": d["delivery_delay_ms"]["p99"] if d else None,
        "latency_p50_us": p["latency"]["p50_us"],
        "latency_p99_us": p["latency"]["p99_us"],
        "latency_max_us": p["latency"]["max_us"],
        "clients_cpu_pct": p["bench_clients_cpu_pct_of_one_core"],
        "machine_busy_cores": p["machine_busy_cores"],
        "cpu_pressure_pct": p["cpu_pressure_pct"],
    }


def kind(name):
    return "baseline" if name.startswith("baseline") else name


def summarize(phases):
    """Per kind of phase (every baseline together): the median of each figure over its phases
    (the rates' min and max: the lowest and the highest), and the ratios against the baseline's."""
    kinds = []
    for p in phases:
        if kind(p["name"]) not in kinds:
            kinds.append(kind(p["name"]))
    summary = []
    for k in kinds:
        members = [figures(p) for p in phases if kind(p["name"]) == k]
        row = {"phase": k, "phases": len(members), "clients": next(p["clients"] for p in phases if kind(p["name"]) == k)}
        for key in members[0]:
            values = [m[key] for m in members if m[key] is not None]
            if not values:
                row[key] = None
            elif key == "rate_min":
                row[key] = min(values)
            elif key == "rate_max":
                row[key] = max(values)
            else:
                row[key] = round(statistics.median(values), 3)
        summary.append(row)
    base = summary[0]
    # Memory against the first baseline: the host before the panel was ever installed (an
    # uninstall unmaps the library, but the heap it grew is not all given back).
    first_rss = figures(phases[0])["rss_mib"]
    for row in summary:
        row["host_cpu_delta_pct"] = None if row is base else round(row["host_cpu_pct"] - base["host_cpu_pct"], 3)
        row["rss_delta_mib"] = None if row is base else round(row["rss_mib"] - first_rss, 3)
        row["rss_delta_reference"] = "the first baseline (before the panel was ever installed)"
        row["latency_p50_ratio"] = rnd(ratio(row["latency_p50_us"], base["latency_p50_us"]), 3)
        row["latency_p99_ratio"] = rnd(ratio(row["latency_p99_us"], base["latency_p99_us"]), 3)
    return summary


def table(header, rows):
    widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
    line = lambda r: "  ".join(str(c).rjust(w) if i else str(c).ljust(w) for i, (c, w) in enumerate(zip(r, widths)))
    print(line(header))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r))


def opt(value, spec=".1f", suffix=""):
    return "-" if value is None else f"{value:{spec}}{suffix}"


def print_table(results):
    phases = results["phases"]
    rate = results["settings"]["update_rate_hz"]
    rounds = results["settings"]["rounds"]
    base = figures(phases[0])
    print()
    print(f"diddy control panel benchmark, {results['started']}, nproc {results['machine']['nproc']}, "
          f"load average at start {results['machine']['loadavg_at_start']}"
          + (f" (when invoked: {results['machine']['loadavg_when_invoked']})" if results['machine'].get('loadavg_when_invoked') else ""))
    print(f"loop: simulator rate 1.0, 10 ms steps, pathfinder source {results['settings']['source']}; "
          f"{results['settings']['phase_seconds']:g} s per phase; panel update_rate_hz {rate}; "
          + ("ratios against the first baseline of this run" if rounds == 1 else f"{rounds} rounds"))
    print()
    header = ["phase"] + (["round"] if rounds > 1 else []) + [
        "host CPU %", "Δ CPU", "panel thr %", "RSS MiB", "Δ RSS", "events/s per client med [min-max]",
        "lat p50 µs", "×", "lat p99 µs", "×", "clients CPU %", "machine busy", "CPU pressure"]
    rows = []
    for p in phases:
        f = figures(p)
        first = p is phases[0]
        rows.append([p["name"]] + ([p["round"]] if rounds > 1 else []) + [
            f"{f['host_cpu_pct']:.1f}",
            "" if first else f"{f['host_cpu_pct'] - base['host_cpu_pct']:+.1f}",
            opt(f["panel_threads_cpu_pct"]),
            f"{f['rss_mib']:.1f}",
            "" if first else f"{f['rss_mib'] - base['rss_mib']:+.1f}",
            "" if f["rate_median"] is None else f"{f['rate_median']:.1f} [{f['rate_min']:.1f}-{f['rate_max']:.1f}] of {rate}",
            f"{f['latency_p50_us']}", fmt_ratio(ratio(f["latency_p50_us"], base["latency_p50_us"])),
            f"{f['latency_p99_us']}", fmt_ratio(ratio(f["latency_p99_us"], base["latency_p99_us"])),
            f"{f['clients_cpu_pct']:.1f}",
            f"{f['machine_busy_cores']:.2f} cores",
            opt(f["cpu_pressure_pct"], suffix=" %") + (" !" if (f["cpu_pressure_pct"] or 0) > NOISY_PRESSURE_PCT else ""),
        ])
    table(header, rows)
    if rounds > 1 and results.get("summary"):
        print()
        print("median over the rounds (every baseline together; CPU and latency against the baselines' median, "
              "Δ RSS against the first baseline, before the panel was ever installed):")
        header = ["phase", "n", "host CPU %", "Δ CPU", "panel thr %", "RSS MiB", "Δ RSS",
                  "events/s per client med [min-max]", "lat p50 µs", "×", "lat p99 µs", "×", "CPU pressure"]
        rows = []
        for r in results["summary"]:
            rows.append([r["phase"], r["phases"], f"{r['host_cpu_pct']:.1f}", opt(r["host_cpu_delta_pct"], "+.1f"),
                         opt(r["panel_threads_cpu_pct"]), f"{r['rss_mib']:.1f}", opt(r["rss_delta_mib"], "+.1f"),
                         "" if r["rate_median"] is None else f"{r['rate_median']:.1f} [{r['rate_min']:.1f}-{r['rate_max']:.1f}] of {rate}",
                         f"{r['latency_p50_us']:.0f}", fmt_ratio(r["latency_p50_ratio"]),
                         f"{r['latency_p99_us']:.0f}", fmt_ratio(r["latency_p99_ratio"]), opt(r["cpu_pressure_pct"], suffix=" %")])
        table(header, rows)
    print()
    print("host CPU: the diddy-host's utime+stime over the window, % of one core; Δ: minus the baseline (the panel's cost);")
    print("panel thr: the host's threads that appeared with the panel (its own share; the bus thread's work for it is in Δ only);")
    print("lat: the simulator's sensor-to-actuator latency over the window (a step's samples published to the engine power answering them);")
    print("clients CPU: this script (the simulated browsers' threads); machine busy: /proc/stat, every process, tick-sampled;")
    print("CPU pressure: PSI 'some', the share of the window in which a runnable task waited for a CPU (the machine's contention);")
    print(f"  '!': above {NOISY_PRESSURE_PCT} %: something else competed for the cores in that window, its p99 says more about the machine.")
    for p in phases:
        d = p.get("delivery")
        if d:
            which = p["name"] + (f" (round {p['round']})" if rounds > 1 else "")
            print(f"  {which}: "
                  f"gap between events p50 {d['gap_ms']['p50']} ms, p99 {d['gap_ms']['p99']} ms; "
                  f"delivery delay p50 {d['delivery_delay_ms']['p50']} ms, p99 {d['delivery_delay_ms']['p99']} ms; "
                  f"event {opt(d['event_bytes_median'], '.0f')} B; fresh estimate in {100 * (d['fresh_estimate_share'] or 0):.0f} % of events; "
                  f"invalid JSON {d['invalid_json_events']}"
                  + (f"; ERRORS: {d['errors']}" if d["errors"] else ""))
    for p in phases:
        if p["latency_samples_per_s"] < 97:
            which = p["name"] + (f" (round {p['round']})" if rounds > 1 else "")
            print(f"  {which}: the loop answered {p['latency_samples_per_s']} "
                  "of its 100 samples a second (the rest got no engine power: steps lost)")
    for p in phases:
        lat = p["latency"]
        if lat.get("lockstep_timeouts") or lat.get("clamped_powers"):
            print(f"  {p['name']}: lockstep timeouts {lat['lockstep_timeouts']}, clamped powers {lat['clamped_powers']}")
    print()


# ---------------------------------------------------------------------------------------------

def parse_args(argv):
    parser = argparse.ArgumentParser(
        description="The control panel's CPU, memory, delivered update rate and its effect on the loop's "
                    "sensor-to-actuator latency, with 0, 1, 5 and 20 simulated browsers (bench/panel/README.md).")
    parser.add_argument("--quick", action="store_true", help="a smoke run: 5 s phases, 1 s settling")
    parser.add_argument("--phase-seconds", type=float, default=None, help="each phase's window (default 25, --quick 5)")
    parser.add_argument("--settle-seconds", type=float, default=None,
                        help="after each change, before the window (default 3, --quick 1)")
    parser.add_argument("--clients", default="1,5,20", help="the client counts, comma-separated (default 1,5,20)")
    parser.add_argument("--update-rate-hz", type=int, default=30, help="[control_panel] update_rate_hz (default 30)")
    parser.add_argument("--max-clients", type=int, default=None,
                        help="[control_panel] max_clients (default: the largest client count + 4; the panel's own default is 16)")
    parser.add_argument("--port", type=int, default=18080, help="the panel's port (default 18080)")
    parser.add_argument("--lcm-port", type=int, default=7721, help="the LCM URL's UDP port (default 7721; ttl=0)")
    parser.add_argument("--laps", type=int, default=0, help="laps of the route to queue (default: enough for the run)")
    parser.add_argument("--rounds", type=int, default=1,
                        help="repeat the sequence (baseline, panel with 0 and N clients, uninstall) this many times; "
                             "the summary takes the median per phase over the rounds (default 1)")
    parser.add_argument("--no-final-baseline", action="store_true", help="skip the closing phase with the panel uninstalled")
    parser.add_argument("--baseline-only", action="store_true", help="the loop alone (no control_panel.so needed)")
    parser.add_argument("--whiteboard", action="store_true",
                        help="the run command's setup: source = \"whiteboard\" and a diddy-dbwriter (default: source = \"direct\")")
    parser.add_argument("--build-dir", default=os.environ.get("DIDDY_BUILD_DIR", os.path.join(ROOT, "build")),
                        help="the build tree (default $DIDDY_BUILD_DIR, else build/)")
    parser.add_argument("--output", default=os.path.join(ROOT, "bench-results", "panel"),
                        help="where the run's folder goes (default bench-results/panel/)")
    args = parser.parse_args(argv)
    args.build_dir = os.path.abspath(args.build_dir)
    if args.phase_seconds is None:
        args.phase_seconds = 5.0 if args.quick else 25.0
    if args.settle_seconds is None:
        args.settle_seconds = 1.0 if args.quick else 3.0
    try:
        args.client_counts = [int(x) for x in args.clients.split(",") if x.strip()]
    except ValueError:
        parser.error(f"--clients {args.clients!r}: give counts like 1,5,20")
    if any(n < 1 for n in args.client_counts):
        parser.error("--clients: every count at least 1")
    if args.max_clients is None:
        args.max_clients = min(256, max(args.client_counts + [12]) + 4)
    if not 1 <= args.max_clients <= 256:
        parser.error("--max-clients: 1 to 256 (the panel's range)")
    if max(args.client_counts) > args.max_clients:
        parser.error(f"--clients {max(args.client_counts)} is more than --max-clients {args.max_clients}: the panel refuses those with 503")
    if not 1 <= args.update_rate_hz <= 100:
        parser.error("--update-rate-hz: 1 to 100 (the panel's range)")
    if args.rounds < 1:
        parser.error("--rounds: at least 1")
    if args.phase_seconds < 1:
        parser.error("--phase-seconds: at least 1")
    return args


def main():
    argv = sys.argv[1:]
    inside = INSIDE_FLAG in argv
    if inside:
        argv = [a for a in argv if a != INSIDE_FLAG]
    args = parse_args(argv)
    try:
        if not inside:
            return run_outside(argv, args)
        return run_inside(args)
    except BenchError as error:
        log(f"error: {error}")
        return 1


def run_inside(args):
    if not in_private_network():
        raise BenchError("not in a private network namespace (other interfaces than lo): run this script directly, "
                         "it puts itself under tests/e2e/in_private_network.sh")
    paths = check_build(args)
    set_parent_death_signal()  # when flock, our parent, is killed

    def on_signal(signum, _frame):
        raise Stopped(signal.Signals(signum).name)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    run = Run(args, paths)
    run.t_start = time.monotonic()
    phases_planned = args.rounds * (1 + (0 if args.baseline_only else 1 + len(args.client_counts))) + \
        (0 if args.baseline_only or args.no_final_baseline else 1)
    planned_s = 5 + phases_planned * (args.phase_seconds + args.settle_seconds + 2.5)
    laps = args.laps or max(1, math.ceil(planned_s / LAP_SECONDS) + 1)
    results = {
        "benchmark": "control panel (bench/panel/panel-bench.py)",
        "started": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "machine": {"nproc": os.cpu_count(), "affinity_cpus": len(os.sched_getaffinity(0)),
                    "loadavg_at_start": loadavg()["text"],
                    "loadavg_when_invoked": " ".join(os.environ.get("DIDDY_PANEL_BENCH_INVOKED_LOADAVG", "").split()[:3]),
                    "kernel": platform.release(), "python": platform.python_version(),
                    "build_lock_held": os.environ.get("DIDDY_BENCH_SHARE_CPU", "0") != "1"},
        "git": git_state(),
        "settings": {"phase_seconds": args.phase_seconds, "settle_seconds": args.settle_seconds, "rounds": args.rounds,
                     "clients": args.client_counts, "update_rate_hz": args.update_rate_hz,
                     "max_clients": args.max_clients, "port": args.port, "lcm_url": run.lcm_url,
                     "source": "whiteboard" if args.whiteboard else "direct", "laps_queued": laps,
                     "route_lap": LAP, "simulator_rate": 1.0, "step_ms": 10},
        "output_dir": run.out_dir,
        "phases": [],
    }
    log(f"writing to {run.out_dir}; about {planned_s / 60:.1f} minutes")
    status = 0
    try:
        run.start_loop(laps)
        time.sleep(max(2.0, args.settle_seconds))
        run.book.sample("loop")  # every thread up to now: the host and the loop
        results["host_pid"] = run.host.pid
        results["loop_threads"] = sorted({run.book.comms[t] for t in run.book.labels})

        def phase(name, round_index, clients=0):
            log(f"phase {name}" + (f" (round {round_index + 1} of {args.rounds})" if args.rounds > 1 else "")
                + f": {args.phase_seconds:g} s")
            if clients:
                run.start_clients(clients)
            measured = run.measure(name, clients)
            measured["round"] = round_index + 1
            results["phases"].append(measured)
            write_results(run, results)
            summary = f"host CPU {measured['host_cpu_pct_of_one_core']:.1f} %, RSS {measured['host_rss_mib']['end']:.1f} MiB, " \
                      f"latency p50 {measured['latency']['p50_us']} us p99 {measured['latency']['p99_us']} us"
            if clients:
                summary += f", {measured['delivery']['events_per_s']['median']:.1f} events/s per client"
            log(f"  {summary}")

        for round_index in range(args.rounds):
            phase("baseline", round_index)
            if args.baseline_only:
                continue
            results.setdefault("panel_install", []).append(run.install_panel())
            results["panel_threads_at_start"] = sorted(
                {run.book.comms[t] for t, l in run.book.labels.items() if l == "panel"})
            phase("panel, 0 clients", round_index)
            for count in args.client_counts:
                phase(f"panel, {count} client{'s' if count > 1 else ''}", round_index, count)
            results["panel_thread_names_seen"] = sorted(
                {run.book.comms[t] for t, l in run.book.labels.items() if l == "panel"})
            if round_index + 1 < args.rounds or not args.no_final_baseline:
                results.setdefault("panel_uninstall", []).append(run.uninstall_panel())
        if not args.baseline_only and not args.no_final_baseline:
            phase("baseline again", args.rounds - 1)
        results["summary"] = summarize(results["phases"])
        results["route_sends"] = run.route_sends
        results["robot_at_end"] = run.robot_driving()
        results["complete"] = True
    except Stopped as stop:
        log(f"stopped by {stop}: cleaning up")
        results["complete"] = False
        results["stopped_by"] = str(stop)
        status = 130
    except BenchError as error:
        log(f"error: {error}")
        results["complete"] = False
        results["error"] = str(error)
        status = 1
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        run.cleanup()
    write_results(run, results)
    if results["phases"]:
        print_table(results)
    log(f"every figure: {os.path.join(run.out_dir, 'results.json')}")
    return status


def write_results(run, results):
    path = os.path.join(run.out_dir, "results.json")
    with open(path + ".partial", "w") as f:
        json.dump(results, f, indent=2)
        f.write("\n")
    os.replace(path + ".partial", path)


if __name__ == "__main__":
    sys.exit(main())
