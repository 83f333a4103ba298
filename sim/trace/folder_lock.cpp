#include "sim/trace/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

FolderLock::FolderLock(const std::string& dir) {
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) throw TraceError(dir + ": cannot open the folder: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
        throw TraceError(dir + ": another gap8sim run is writing to this folder; wait for it to end or "
                               "choose another folder");
    throw TraceError(dir + ": cannot lock the folder: " + std::strerror(error));
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_); // closing drops the lock
}

} // namespace gap8::trace
