// diddy-child-host: runs one isolated component for the diddy-host that started it. Not for
// running by hand: the host starts it, with its end of a socket pair as file descriptor 3,
// when an instance is isolated (`isolated = true`, --isolate NAME, diddy-ctl install --isolated).

#include "isolation/child_host.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <fcntl.h>
#include <iostream>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace diddy::host;

int main(int argc, char** argv) {
    CLI::App app{"diddy-child-host: runs one isolated component for the diddy-host that started it (diddy-host "
                 "starts it; it is not for running by hand)"};
    isolation::ChildHostOptions options;
    std::string host_name = "host", log_level = "info", library;
    int64_t hook_timeout_ms = kDefaultHookTimeout.count();
    pid_t parent_pid = 0;
    app.add_option("--socket-fd", options.socket_fd, "the host's socket")->required();
    app.add_option("--parent-pid", parent_pid, "the host's pid");
    app.add_option("--library", library, "the component's .so")->required();
    app.add_option("--private-dir", options.private_directory, "where the private copy of the library goes")->required();
    app.add_option("--lcm-url", options.lcm_url, "the host's LCM URL");
    app.add_option("--host-name", host_name, "the host's name, for the log lines");
    app.add_option("--log-level", log_level, "the host's log level");
    app.add_option("--hook-timeout-ms", hook_timeout_ms, "the host's hook timeout");
    app.add_option("--queue-limit", options.instance.queue_limit, "messages waiting for the component");
    app.add_option("--queue-bytes", options.instance.queue_byte_limit, "their bytes");
    app.add_flag("--sim-time", options.sim_time, "the component takes its time from DIDDY_CLOCK");
    app.add_flag("--no-in-host-delivery", [&options](std::int64_t) { options.in_host_delivery = false; },
                 "the host's [host] in_host_delivery = false");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }
    struct stat socket_state{};
    if (fstat(options.socket_fd, &socket_state) != 0 || !S_ISSOCK(socket_state.st_mode)) {
        std::cerr << "diddy-child-host: file descriptor " << options.socket_fd
                  << " is not a socket: diddy-host starts this program for an isolated component (isolated = true, "
                     "--isolate NAME); it is not for running by hand\n";
        return 2;
    }
    // The host set PR_SET_PDEATHSIG before exec; exec clears it when this program is setuid or
    // has file capabilities (which someone might give it for /dev/i2c-1): set it again, and
    // check the host did not die in between.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (parent_pid != 0 && ::getppid() != parent_pid) return 3;
    // Its host decides when it ends: a SIGTERM or SIGINT to the whole process group or cgroup
    // (systemd stopping the service) must not end it before the host has stopped it in order.
    std::signal(SIGTERM, SIG_IGN);
    std::signal(SIGINT, SIG_IGN);
    // Not inherited by a program the component runs (exec): it must not hold the host's socket
    // open after this process ended. (A fork without exec still does: the host also watches
    // the process itself.)
    ::fcntl(options.socket_fd, F_SETFD, FD_CLOEXEC);
    options.library = library;
    options.instance.hook_timeout = std::chrono::milliseconds(hook_timeout_ms);
    // Its lines look like the host's own, so a component reads the same isolated or not.
    spdlog::set_default_logger(spdlog::stderr_color_mt("child"));
    spdlog::set_level(spdlog::level::from_str(log_level));
    spdlog::set_pattern("%H:%M:%S.%e %^%-5l%$ [" + host_name + "/%n] %v");
    return isolation::run_child_host(options);
}
