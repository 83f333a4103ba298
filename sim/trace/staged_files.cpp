// StagedFiles: write under staged names, rename them all together.
#include "sim/trace/staged_files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sim/trace/atomic_file.h"
#include "sim/trace/cleanup_registry.h"
#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

constexpr int kNameAttempts = 100;

/// True when `path` exists and is neither a regular file nor a directory (a device, FIFO, socket).
bool is_device_like(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

/// Blocks SIGINT and SIGTERM while it lives (the previous mask restored).
class SignalsHeld {
  public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

  private:
    sigset_t old_;
};

} // namespace

StagedFiles::StagedFiles(StagedFiles&& other) noexcept : entries_(std::move(other.entries_)) {
    other.entries_.clear();
}

StagedFiles::~StagedFiles() { remove_staged(); }

void StagedFiles::remove_staged() noexcept {
    for (Entry& e : entries_) {
        if (e.slot >= 0) {
            ::unlink(e.staged_path.c_str());
            cleanup::release(e.slot);
            e.slot = -1;
        }
    }
}

std::string StagedFiles::stage(const std::string& final_path) {
    struct stat st;
    if (::stat(final_path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw TraceError(final_path + ": cannot write it: " + std::strerror(EISDIR));
    if (is_device_like(final_path)) {
        entries_.push_back({final_path, final_path, -1});
        return final_path;
    }
    for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
        Entry e{final_path, unique_sibling_name(final_path, ".staged"), -1};
        e.slot = cleanup::add(e.staged_path); // before it exists: a signal now removes it too
        if (e.slot < 0) throw TraceError(e.staged_path + ": cannot create it: too many output files at once");
        const int fd =
            ::open(e.staged_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            const int error = errno;
            cleanup::release(e.slot);
            if (error == EEXIST) continue;
            throw TraceError(e.staged_path + ": cannot create it: " + std::strerror(error));
        }
        ::close(fd);
        entries_.push_back(e);
        return e.staged_path;
    }
    throw TraceError(final_path + ": cannot create it: no fresh staged name in " +
                     std::to_string(kNameAttempts) + " attempts");
}

void StagedFiles::publish() {
    SignalsHeld held;
    for (Entry& e : entries_) {
        if (e.slot < 0) continue; // written in place
        std::string why;
        if (is_device_like(e.final_path))
            why = "it is no longer a regular file; not replacing it";
        else if (std::rename(e.staged_path.c_str(), e.final_path.c_str()) != 0)
            why = "cannot rename " + e.staged_path + " to it: " + std::strerror(errno);
        if (!why.empty()) {
            // Part of the set may be published already, beside files of an older set: then remove every
            // name of the set, so that the folder holds none of it rather than a mix of two runs.
            const bool mixed = std::any_of(entries_.begin(), entries_.end(), [](const Entry& o) {
                return o.slot < 0 && o.staged_path != o.final_path;
            });
            remove_staged();
            if (mixed)
                for (const Entry& o : entries_)
                    if (o.staged_path != o.final_path) ::unlink(o.final_path.c_str());
            throw TraceError(e.final_path + ": " + why);
        }
        cleanup::release(e.slot);
        e.slot = -1;
    }
}

std::vector<std::string> StagedFiles::final_paths() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_)
        out.push_back(e.final_path);
    return out;
}

} // namespace gap8::trace
