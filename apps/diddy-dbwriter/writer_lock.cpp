#include "writer_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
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
    // A few rounds at most: each one lost means another writer removed the file just then.
    for (int attempt = 0; attempt < 10; ++attempt) {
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
        struct stat locked {};
        struct stat named {};
        if (fstat(descriptor_, &locked) == 0 && stat(file_.c_str(), &named) == 0 && locked.st_dev == named.st_dev &&
            locked.st_ino == named.st_ino) {
            const std::string pid = std::to_string(getpid()) + "\n";
            if (ftruncate(descriptor_, 0) != 0 || pwrite(descriptor_, pid.data(), pid.size(), 0) < 0) {
                // The lock holds without the pid in it; only a refused second writer would miss it.
            }
            return;
        }
        close(descriptor_);  // the file we locked was removed by a writer that just exited
        descriptor_ = -1;
    }
    throw WriterLockError("cannot lock " + file_.string() + ": it keeps being removed and made anew");
}

WriterLock::~WriterLock() {
    if (descriptor_ >= 0) {
        unlink(file_.c_str());  // while still holding the lock: see the header
        close(descriptor_);
    }
}

}  // namespace diddy::dbwriter
