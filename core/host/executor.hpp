#pragma once
// A thread of one's own: runs posted tasks and periodic timers one at a time, in order.
// Each component gets one, so a slow or blocked component delays nobody else; the host's
// control loop runs on one too.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace diddy::host {

class Executor {
public:
    using Task = std::function<void()>;
    // Called on the executor's thread when a task throws; the executor keeps running.
    using ErrorHandler = std::function<void(const std::string& what)>;
    // Called on the posting thread when a full queue drops its oldest task, with the count so far.
    using DropHandler = std::function<void(uint64_t dropped)>;

    // queue_limit bounds the tasks waiting; past it the oldest is dropped and counted.
    explicit Executor(std::size_t queue_limit = 10000);
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    void set_error_handler(ErrorHandler handler);
    void set_drop_handler(DropHandler handler);

    void start();
    // Queues a task. Ignored when the executor is not running.
    void post(Task task);
    // Runs tick every period, first one period from now. Dropped by stop().
    void every(std::chrono::microseconds period, Task tick);

    // Stops taking tasks, waits up to `timeout` for the running task to finish, then drops
    // every pending task and timer. Returns false when the running task did not finish in
    // time: the thread is then left to finish on its own and nothing it uses may be freed.
    bool stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

    bool running() const;
    bool on_executor_thread() const { return std::this_thread::get_id() == thread_id_; }
    uint64_t dropped() const;

private:
    struct Timer {
        std::chrono::steady_clock::time_point next;
        std::chrono::microseconds period;
        Task tick;
    };
    void run();

    const std::size_t queue_limit_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Task> tasks_;
    std::vector<Timer> timers_;
    ErrorHandler on_error_;
    DropHandler on_drop_;
    bool running_ = false;
    bool finished_ = true;  // the thread has left run()
    std::condition_variable finished_changed_;
    uint64_t dropped_ = 0;
    std::thread thread_;
    std::thread::id thread_id_;
};

}  // namespace diddy::host
