#pragma once
// An exclusive lock on an output folder for as long as the object lives: flock(2) on the folder itself
// (no lock file is left behind; the kernel drops the lock when the process ends, however it ends), so
// that two runs never write one folder at once.
#include <string>

namespace gap8::trace {

class FolderLock {
  public:
    /// Locks `dir` (an existing folder) or throws TraceError: "DIR: another gap8sim run is writing to
    /// this folder ..." when another process holds it, or the reason it cannot be opened.
    explicit FolderLock(const std::string& dir);
    ~FolderLock();
    FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;
    FolderLock& operator=(FolderLock&&) = delete;

  private:
    int fd_ = -1;
};

} // namespace gap8::trace
