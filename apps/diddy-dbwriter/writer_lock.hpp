#pragma once
// The whiteboard has one writer: an exclusive flock() on FILE + ".writer-lock", held for
// the life of the process. The kernel drops it when the process dies, however it dies, so
// a SIGKILLed writer never leaves a lock that holds (only its file, which the next writer
// takes over). A clean exit removes the file. The file holds the holder's pid.
//
// Removing the file is safe because a writer, having locked it, checks that the path still
// names the file it locked (and starts over when the previous holder removed it meanwhile).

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
    // Removes the file, then lets the lock go.
    ~WriterLock();
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;

    const std::filesystem::path& file() const { return file_; }

private:
    std::filesystem::path file_;
    int descriptor_ = -1;
};

}  // namespace diddy::dbwriter
