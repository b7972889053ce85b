#pragma once
// One diddy-dbwriter that the benchmark starts as a child process on a fresh database in
// its run folder, its output in a log file. The destructor ends it, as HostProcess does.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace diddy::bench {

struct BenchPaths;

// The last line diddy-dbwriter logs at exit: "committed N measurements in T transactions;
// lost L (seq gaps), M malformed, D dropped, ...".
struct DbwriterTotals {
    int64_t committed = 0;
    int64_t transactions = 0;
    int64_t seq_gaps = 0;   // seqs the writer never saw: lost on the way or dropped by its queue
    int64_t dropped = 0;    // by its ingest queue (full): the writer was behind
};

class DbwriterProcess {
public:
    // Starts BUILD/bin/diddy-dbwriter --database `database` --lcm-url `lcm_url`, then waits
    // until it is subscribed (its "writing ..." line). Throws BenchError when it refuses or
    // does not get there within 10 s.
    DbwriterProcess(const BenchPaths& paths, const std::filesystem::path& database, const std::string& lcm_url,
                    const std::filesystem::path& log);
    ~DbwriterProcess();
    DbwriterProcess(const DbwriterProcess&) = delete;
    DbwriterProcess& operator=(const DbwriterProcess&) = delete;

    pid_t pid() const { return pid_; }

    // SIGTERM: it commits what is queued and exits. Returns its totals; throws BenchError
    // when it did not exit 0 or logged none.
    DbwriterTotals stop();

private:
    std::filesystem::path log_;
    pid_t pid_ = -1;
};

}  // namespace diddy::bench
