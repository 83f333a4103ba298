#include "sim/loader/file_bytes.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gap8::loader {

namespace {

/// Closes the descriptor on every way out.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string limit_text(uint64_t max_bytes) {
    if (max_bytes >= (1u << 20) && max_bytes % (1u << 20) == 0)
        return fmt::format("{} bytes ({} MiB)", max_bytes, max_bytes >> 20);
    return fmt::format("{} bytes", max_bytes);
}

[[noreturn]] void too_long(const std::string& path, uint64_t max_bytes) {
    throw ElfError(fmt::format("{}: the file is longer than {}, the most an ELF file may have here; "
                               "nothing was loaded",
                               path, limit_text(max_bytes)));
}

} // namespace

std::vector<uint8_t> read_file_bytes(const std::string& path, uint64_t max_bytes) {
    // O_NONBLOCK: opening a FIFO with no writer would wait for one; it is refused below instead.
    const Fd in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (in.fd < 0) throw ElfError(fmt::format("{}: cannot open file: {}", path, std::strerror(errno)));
    struct stat st {};
    if (::fstat(in.fd, &st) != 0)
        throw ElfError(fmt::format("{}: cannot read file: {}", path, std::strerror(errno)));
    if (!S_ISREG(st.st_mode))
        throw ElfError(
            fmt::format("{}: {}, not a regular file; nothing was read", path, kind_of(st.st_mode)));
    if (static_cast<uint64_t>(st.st_size) > max_bytes) too_long(path, max_bytes);

    // Read to the end, not st_size bytes, since the file may grow meanwhile, but never more than one byte
    // past the limit: room for st_size bytes and one more, to see the end.
    std::vector<uint8_t> bytes(static_cast<size_t>(st.st_size) + 1);
    size_t got = 0;
    for (;;) {
        if (got == bytes.size()) {
            if (got > max_bytes) too_long(path, max_bytes);
            bytes.resize(static_cast<size_t>(std::min<uint64_t>(max_bytes, uint64_t{got} * 2 - 1) + 1));
        }
        const ssize_t n = ::read(in.fd, bytes.data() + got, bytes.size() - got);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw ElfError(fmt::format("{}: cannot read file: {}", path, std::strerror(errno)));
        }
        if (n == 0) break;
        got += static_cast<size_t>(n);
    }
    if (got > max_bytes) too_long(path, max_bytes);
    bytes.resize(got);
    return bytes;
}

void FileBytes::fail(std::string_view what) const { throw ElfError(fmt::format("{}: {}", name_, what)); }

void FileBytes::require(uint64_t offset, uint64_t length, std::string_view what) const {
    if (offset <= size() && length <= size() - offset) return;
    fail(
        fmt::format("truncated file: {} (offset {:#x}, {} bytes) extends past the end of the file ({} bytes)",
                    what, offset, length, size()));
}

} // namespace gap8::loader
