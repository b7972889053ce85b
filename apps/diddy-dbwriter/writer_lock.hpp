#pragma once
// The whiteboard has one writer: an exclusive flock() on FILE + ".writer-lock", held for
// the life of the process. The kernel drops it when the process dies, however it dies, so
// a SIGKILLed writer never leaves a stale lock. The file holds the holder's pid.

#include <filesystem>
#include <stdexcept>

namespace diddy::dbwriter {

class WriterLockError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class WriterLock {
public:
    // Throws WriterLockError naming the file (and the holder's pid) when it cannot.
    explicit WriterLock(const std::filesystem::path& database);
    ~WriterLock();
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    int descriptor_ = -1;
};

}  // namespace diddy::dbwriter
