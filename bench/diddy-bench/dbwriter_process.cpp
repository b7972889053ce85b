#include "dbwriter_process.hpp"

#include "bench_setup.hpp"
#include "host_process.hpp"

#include <sys/wait.h>

#include <regex>
#include <sstream>
#include <thread>

namespace diddy::bench {

namespace {

std::string last_line_of(const std::string& text) {
    std::istringstream lines(text);
    std::string line, last;
    while (std::getline(lines, line)) {
        if (!line.empty()) last = line;
    }
    return last;
}

}  // namespace

DbwriterProcess::DbwriterProcess(const BenchPaths& paths, const std::filesystem::path& database,
                                 const std::string& lcm_url, const std::filesystem::path& log)
    : log_(log) {
    pid_ = spawn_logged({(paths.build / "bin" / "diddy-dbwriter").string(), "--database", database.string(),
                         "--lcm-url", lcm_url},
                        log_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (contents_of(log_).find("] writing ") == std::string::npos) {
        int status = 0;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            pid_ = -1;
            throw BenchError("diddy-dbwriter exited at start: " + last_line_of(contents_of(log_)));
        }
        if (std::chrono::steady_clock::now() > deadline) {
            throw BenchError("diddy-dbwriter did not start within 10 s; see " + log_.string());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

DbwriterProcess::~DbwriterProcess() {
    if (pid_ > 0) end_process(pid_, std::chrono::seconds(30));
}

DbwriterTotals DbwriterProcess::stop() {
    const int status = end_process(pid_, std::chrono::seconds(30));
    pid_ = -1;
    const std::string log = contents_of(log_);
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw BenchError("diddy-dbwriter did not exit 0 after SIGTERM: " + last_line_of(log));
    }
    static const std::regex totals(
        R"(committed (\d+) measurements in (\d+) transactions; lost (\d+) \(seq gaps\), \d+ refused, (\d+) dropped)");
    std::smatch found;
    if (!std::regex_search(log, found, totals)) {
        throw BenchError("diddy-dbwriter logged no totals at exit; see " + log_.string());
    }
    return DbwriterTotals{std::stoll(found[1]), std::stoll(found[2]), std::stoll(found[3]), std::stoll(found[4])};
}

}  // namespace diddy::bench
