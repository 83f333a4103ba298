// AtomicFile: a temporary of its own, renamed over a regular file; a device or FIFO written in place.
#include "sim/trace/atomic_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

namespace {

/// Tries with as many fresh names before giving up (EEXIST every time means something plants names).
constexpr int kNameAttempts = 100;

/// True when `path` exists and (through a symlink) is not a regular file: a device, FIFO, socket.
bool is_special(const std::string& path, int* error) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return false;
    if (S_ISDIR(st.st_mode)) {
        *error = EISDIR;
        return false;
    }
    return !S_ISREG(st.st_mode);
}

/// fopencookie(3) callbacks over a std::string: writes at the position (overwriting, growing), seeks.
struct MemoryFile {
    std::string* bytes;
    size_t pos = 0;
};

ssize_t memory_write(void* cookie, const char* data, size_t size) {
    auto* m = static_cast<MemoryFile*>(cookie);
    if (m->pos + size > m->bytes->size()) m->bytes->resize(m->pos + size);
    m->bytes->replace(m->pos, size, data, size);
    m->pos += size;
    return ssize_t(size);
}

int memory_seek(void* cookie, off64_t* offset, int whence) {
    auto* m = static_cast<MemoryFile*>(cookie);
    const off64_t base = whence == SEEK_SET   ? 0
                         : whence == SEEK_CUR ? off64_t(m->pos)
                                              : off64_t(m->bytes->size());
    if (base + *offset < 0) return -1;
    m->pos = size_t(base + *offset);
    *offset = off64_t(m->pos);
    return 0;
}

int memory_close(void* cookie) {
    delete static_cast<MemoryFile*>(cookie);
    return 0;
}

std::FILE* open_memory_file(std::string& bytes) {
    auto* m = new MemoryFile{&bytes};
    std::FILE* f = ::fopencookie(m, "wb", {nullptr, memory_write, memory_seek, memory_close});
    if (!f) delete m;
    return f;
}

/// Writes all of `bytes` to `fd` (EINTR retried); 0, or the errno of the failure.
int write_all(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        done += size_t(n);
    }
    return 0;
}

} // namespace

std::string unique_sibling_name(const std::string& path, const char* suffix) {
    static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    thread_local std::mt19937_64 rng{std::random_device{}() ^ (uint64_t(::getpid()) << 32)};
    std::string name = path + ".";
    for (int i = 0; i < 6; ++i)
        name += kChars[rng() % (sizeof kChars - 1)];
    return name + suffix;
}

void AtomicFile::unlink_open_partials() noexcept { cleanup::unlink_all(); }

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    int error = 0;
    if (is_special(path_, &error))
        open_in_place();
    else if (error)
        throw TraceError(path_ + ": cannot open for writing: " + std::strerror(error));
    else
        open_temporary();
}

void AtomicFile::open_in_place() {
    in_place_ = true;
    partial_ = path_;
    // No O_CREAT: the device or FIFO is there; O_NOCTTY: a terminal does not become ours.
    const int fd = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw TraceError(path_ + ": cannot open for writing: " + std::strerror(errno));
    if (::lseek(fd, 0, SEEK_CUR) < 0 && errno == ESPIPE) {
        // A FIFO, pipe or terminal cannot seek, and the writers rewrite their headers: the file is kept
        // in memory and written out whole by commit().
        pipe_fd_ = fd;
        file_ = open_memory_file(memory_);
        if (!file_) {
            const int error = errno;
            ::close(fd);
            pipe_fd_ = -1;
            throw TraceError(path_ + ": cannot open for writing: " + std::strerror(error));
        }
        return;
    }
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
        const int error = errno;
        ::close(fd);
        throw TraceError(path_ + ": cannot open for writing: " + std::strerror(error));
    }
}

void AtomicFile::open_temporary() {
    for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
        partial_ = unique_sibling_name(path_, ".partial");
        // Registered before it exists: a signal between open and registration would leave it behind.
        slot_ = cleanup::add(partial_);
        if (slot_ < 0)
            throw TraceError(partial_ + ": cannot open for writing: " +
                             (partial_.size() + 1 > kMaxPathBytes ? "path too long"
                                                                  : "too many output files open at once"));
        // O_EXCL|O_NOFOLLOW: a name that exists (a planted file or symlink, another writer's) is never
        // opened; 0666 less the umask, as fopen creates.
        const int fd = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            const int error = errno;
            cleanup::release(slot_);
            slot_ = -1;
            if (error == EEXIST) continue;
            throw TraceError(path_ + ": cannot open for writing: " + std::strerror(error));
        }
        file_ = ::fdopen(fd, "wb");
        if (file_) return;
        const int error = errno;
        ::close(fd);
        ::unlink(partial_.c_str());
        cleanup::release(slot_);
        slot_ = -1;
        throw TraceError(path_ + ": cannot open for writing: " + std::strerror(error));
    }
    throw TraceError(path_ + ": cannot open for writing: no fresh temporary name in " +
                     std::to_string(kNameAttempts) + " attempts");
}

void AtomicFile::check_writable(const std::string& path) {
    int error = 0;
    if (!is_special(path, &error)) {
        AtomicFile probe(path);
        return;
    }
    if (::access(path.c_str(), W_OK) != 0)
        throw TraceError(path + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
        if (!in_place_) ::unlink(partial_.c_str());
    }
    if (pipe_fd_ >= 0) ::close(pipe_fd_); // nothing written: the reader sees an empty file
    pipe_fd_ = -1;
    cleanup::release(slot_);
    slot_ = -1;
}

void AtomicFile::fail(const std::string& what, int error) {
    discard();
    throw TraceError(path_ + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(const void* data, size_t bytes) {
    if (!file_) throw TraceError(path_ + ": write after commit or an error");
    errno = 0;
    if (std::fwrite(data, 1, bytes, file_) != bytes) fail("write error", errno ? errno : EIO);
}

void AtomicFile::write(const std::string& text) { write(text.data(), text.size()); }

void AtomicFile::seek(long offset) {
    if (!file_) throw TraceError(path_ + ": seek after commit or an error");
    if (std::fseek(file_, offset, SEEK_SET) != 0) fail("seek error", errno);
}

void AtomicFile::flush() {
    if (!file_) throw TraceError(path_ + ": flush after commit or an error");
    errno = 0;
    if (std::fflush(file_) != 0 || std::ferror(file_)) fail("write error", errno ? errno : EIO);
}

void AtomicFile::commit() {
    if (!file_) throw TraceError(path_ + ": committed twice or after an error");
    errno = 0;
    bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
    int error = errno ? errno : EIO;
    if (std::fclose(file_) != 0 && ok) ok = false, error = errno ? errno : EIO;
    file_ = nullptr;
    if (pipe_fd_ >= 0) { // a FIFO or pipe: the whole file now
        if (ok && (error = write_all(pipe_fd_, memory_)) != 0) ok = false;
        if (::close(pipe_fd_) != 0 && ok) ok = false, error = errno;
        pipe_fd_ = -1;
    }
    if (!ok) {
        if (!in_place_) ::unlink(partial_.c_str());
        discard();
        throw TraceError(path_ + ": write error at close: " + std::strerror(error));
    }
    if (!in_place_) {
        // Rename only over a regular file (or nothing): a device or FIFO put there since the open stays.
        int special_error = 0;
        std::string why;
        if (is_special(path_, &special_error))
            why = "it is no longer a regular file; not replacing it";
        else if (std::rename(partial_.c_str(), path_.c_str()) != 0)
            why = "cannot rename " + partial_ + " to it: " + std::strerror(errno);
        if (!why.empty()) {
            ::unlink(partial_.c_str());
            discard();
            throw TraceError(path_ + ": " + why);
        }
    }
    discard(); // only releases the registry slot: the file is closed and renamed
}

} // namespace gap8::trace
