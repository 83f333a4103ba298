#pragma once
// A file opened for reading whose every error names it and says why (strerror): a missing or unreadable
// file, a directory, a read error. Reads are bounded by the caller, so a pipe or /dev/zero cannot make
// a reader use unbounded memory.
#include <cstdint>
#include <string>

namespace gap8::ref {

/// How long a FIFO's reader waits for a writer to open it (then the FIFO reads as empty).
constexpr int kFifoWriterWaitMs = 2000;

class InputFile {
  public:
    /// Opens `path` without waiting for a FIFO's writer (a FIFO that no writer opens within
    /// kFifoWriterWaitMs reads as empty); `what` says what the file should be ("a binary PGM image"), for the
    /// directory error. Throws std::runtime_error "<path>: cannot open: <reason>" or "<path>: is a directory,
    /// not <what>".
    InputFile(const std::string& path, const std::string& what);
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    /// Size of a regular file; -1 for a pipe or a device, whose size is known only by reading it.
    int64_t size_bytes() const { return size_bytes_; }
    /// Appends up to `max_bytes` to `out` (growing it as bytes arrive), fewer only at the end of the file;
    /// returns the count appended.
    /// A read error throws std::runtime_error "<path>: read error: <reason>".
    size_t read_into(std::string& out, size_t max_bytes);
    const std::string& path() const { return path_; }

  private:
    /// A FIFO: waits up to kFifoWriterWaitMs for a writer, keeping the first bytes read in pending_;
    /// false on a read error (errno set).
    bool wait_for_writer();

    std::string path_;
    std::string pending_;
    int fd_ = -1;
    int64_t size_bytes_ = -1;
};

} // namespace gap8::ref
