#include "kernels/ref/input_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace gap8::ref {

InputFile::InputFile(const std::string& path, const std::string& what) : path_(path) {
    // O_NONBLOCK: opening a FIFO that no one writes must not wait forever (as sim/config's YAML reader
    // does); reads block again below, so a pipe with a writer is read to its end.
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    const auto fail = [&](const char* what_failed) {
        const int err = errno;
        ::close(fd_);
        return std::runtime_error(fmt::format("{}: {}: {}", path, what_failed, std::strerror(err)));
    };
    struct stat st {};
    if (::fstat(fd_, &st) != 0) throw fail("cannot stat");
    if (S_ISDIR(st.st_mode)) {
        ::close(fd_);
        throw std::runtime_error(fmt::format("{}: is a directory, not {}", path, what));
    }
    if (S_ISREG(st.st_mode)) size_bytes_ = int64_t(st.st_size);
    if (S_ISFIFO(st.st_mode) && !wait_for_writer()) throw fail("read error");
    if (const int flags = ::fcntl(fd_, F_GETFL); flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) < 0)
        throw fail("cannot open");
}

bool InputFile::wait_for_writer() {
    // A read without blocking tells a pipe with a writer (data, or EAGAIN) from one without (0). A writer
    // that is about to open the FIFO gets kFifoWriterWaitMs; after that the FIFO reads as empty.
    constexpr int kPollMs = 10;
    char buffer[65536];
    for (int waited_ms = 0;; waited_ms += kPollMs) {
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n > 0) {
            pending_.assign(buffer, size_t(n));
            return true;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK; // EAGAIN: a writer, no data yet
        if (waited_ms >= kFifoWriterWaitMs) return true;           // no writer: the FIFO is empty
        ::usleep(kPollMs * 1000);
    }
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

size_t InputFile::read_into(std::string& out, size_t max_bytes) {
    // Grown a chunk at a time, so that memory follows the bytes the file has, not the count asked for.
    constexpr size_t kChunkBytes = 65536;
    const size_t start = out.size();
    size_t got = std::min(pending_.size(), max_bytes); // what wait_for_writer read first
    out.append(pending_, 0, got);
    pending_.erase(0, got);
    while (got < max_bytes) {
        const size_t chunk = std::min(kChunkBytes, max_bytes - got);
        out.resize(start + got + chunk);
        const ssize_t n = ::read(fd_, out.data() + start + got, chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            out.resize(start + got);
            throw std::runtime_error(fmt::format("{}: read error: {}", path_, std::strerror(err)));
        }
        if (n == 0) break;
        got += size_t(n);
    }
    out.resize(start + got);
    return got;
}

} // namespace gap8::ref
