#include "process_usage.hpp"

#include "bench_setup.hpp"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace diddy::bench {

namespace {

std::ifstream open_proc_file(pid_t pid, const char* name) {
    const std::string path = "/proc/" + std::to_string(pid) + "/" + name;
    std::ifstream file(path);
    if (!file) {
        throw BenchError("cannot read " + path + ": the process has exited");
    }
    return file;
}

double stat_cpu_seconds(pid_t pid) {
    std::ifstream stat_file = open_proc_file(pid, "stat");
    std::string line;
    std::getline(stat_file, line);
    // The command name, field 2, is in parentheses and may hold spaces: count from its end.
    std::istringstream fields(line.substr(line.rfind(')') + 2));
    std::string field;
    int64_t utime = 0, stime = 0;
    for (int number = 3; fields >> field && number <= 15; ++number) {
        if (number == 14) utime = std::stoll(field);
        if (number == 15) stime = std::stoll(field);
    }
    return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double clock_cpu_seconds(pid_t pid) {
    clockid_t clock{};
    timespec now{};
    if (clock_getcpuclockid(pid, &clock) != 0 || clock_gettime(clock, &now) != 0) {
        throw BenchError("cannot read the CPU clock of process " + std::to_string(pid) + ": it has exited");
    }
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

}  // namespace

MemoryUsage memory_usage(pid_t pid) {
    std::ifstream status = open_proc_file(pid, "status");
    MemoryUsage usage;
    std::string key;
    while (status >> key) {
        if (key == "VmRSS:") status >> usage.rss_kib;
        else if (key == "VmHWM:") status >> usage.peak_kib;
        else if (key == "Threads:") status >> usage.threads;
        status.ignore(1 << 20, '\n');
    }
    return usage;
}

SharedMemoryUsage shared_memory_usage(pid_t pid) {
    std::ifstream rollup = open_proc_file(pid, "smaps_rollup");
    SharedMemoryUsage usage;
    bool any = false;
    std::string key;
    while (rollup >> key) {
        int64_t kib = 0;
        if (key == "Rss:" && rollup >> kib) {
            usage.rss_kib = kib;
            any = true;
        } else if (key == "Pss:" && rollup >> kib) {
            usage.pss_kib = kib;
        } else if ((key == "Private_Clean:" || key == "Private_Dirty:") && rollup >> kib) {
            usage.private_kib += kib;
        }
        rollup.clear();
        rollup.ignore(1 << 20, '\n');
    }
    if (!any) {
        throw BenchError("/proc/" + std::to_string(pid) + "/smaps_rollup holds no Rss: line (gone, or not readable)");
    }
    return usage;
}

CpuTime cpu_time(pid_t pid) { return {stat_cpu_seconds(pid), clock_cpu_seconds(pid)}; }

}  // namespace diddy::bench
