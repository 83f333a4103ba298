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
    // O_NONBLOCK: opening a FIFO that no one writes must not wait forever (as sim/config's YAML reader);
    // reads block again below, so a pipe with a writer is read to its end.
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    if (const int flags = ::fcntl(fd_, F_GETFL);
        flags < 0 || ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) < 0) {
        const int err = errno;
        ::close(fd_);
        throw std::runtime_error(fmt::format("{}: cannot open: {}", path, std::strerror(err)));
    }
    struct stat st {};
    if (::fstat(fd_, &st) != 0) {
        const int err = errno;
        ::close(fd_);
        throw std::runtime_error(fmt::format("{}: cannot stat: {}", path, std::strerror(err)));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd_);
        throw std::runtime_error(fmt::format("{}: is a directory, not {}", path, what));
    }
    if (S_ISREG(st.st_mode)) size_bytes_ = int64_t(st.st_size);
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

size_t InputFile::read_into(std::string& out, size_t max_bytes) {
    // Grown a chunk at a time, so that memory follows the bytes the file has, not the count asked for.
    constexpr size_t kChunkBytes = 65536;
    const size_t start = out.size();
    size_t got = 0;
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
