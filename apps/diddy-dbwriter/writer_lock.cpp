#include "writer_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace diddy::dbwriter {

namespace {

std::string read_pid(int descriptor) {
    char text[32] = {};
    const ssize_t size = pread(descriptor, text, sizeof text - 1, 0);
    std::string pid = size > 0 ? std::string(text, static_cast<std::size_t>(size)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid.empty() ? "unknown" : pid;
}

}  // namespace

WriterLock::WriterLock(const std::filesystem::path& database) : file_(database.string() + ".writer-lock") {
    descriptor_ = open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (descriptor_ < 0) {
        const int error = errno;
        throw WriterLockError("cannot create the writer lock " + file_.string() + ": " + std::strerror(error) +
                              ": the directory of --database must be writable");
    }
    if (flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        const std::string pid = read_pid(descriptor_);
        close(descriptor_);
        descriptor_ = -1;
        if (error == EWOULDBLOCK) {
            throw WriterLockError("another diddy-dbwriter (pid " + pid + ") writes " + database.string() +
                                  " already (lock " + file_.string() + "): stop it, or give another --database");
        }
        throw WriterLockError("cannot lock " + file_.string() + ": " + std::strerror(error));
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    if (ftruncate(descriptor_, 0) != 0 || pwrite(descriptor_, pid.data(), pid.size(), 0) < 0) {
        // The lock holds without the pid in it; only a refused second writer would miss it.
    }
}

WriterLock::~WriterLock() {
    if (descriptor_ >= 0) {
        close(descriptor_);  // releases the lock; the file stays (removing it would race a new writer)
    }
}

}  // namespace diddy::dbwriter
