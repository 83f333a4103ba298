#pragma once
// A file written to PATH.partial and renamed to PATH by commit(): no half-written file claims to be
// whole. Every error names the file and the reason (strerror); a failed commit removes PATH.partial.
#include <cstdio>
#include <string>

namespace gap8::trace {

class AtomicFile {
  public:
    /// Opens PATH.partial for writing (so an unwritable PATH fails here, before any work is done).
    explicit AtomicFile(std::string path);
    ~AtomicFile(); ///< removes PATH.partial unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* get() const { return file_; }
    const std::string& path() const { return path_; }
    const std::string& partial_path() const { return partial_; }
    void write(const std::string& text);
    /// write() for binary data.
    void write(const void* data, size_t bytes);
    /// Moves the write position to `offset` from the start (to rewrite a header).
    void seek(long offset);
    /// Closes and renames; throws TraceError on a write, close or rename error (PATH.partial removed).
    void commit();
    /// Closes and removes PATH.partial now (after an error), instead of at destruction.
    void discard() noexcept;

    /// Removes every PATH.partial currently open in the process. Async-signal-safe (unlink(2) on
    /// paths kept in a fixed static table, no allocation, no locks): for a SIGINT/SIGTERM handler
    /// before _exit(). The AtomicFile objects stay as they are; the process is expected to end.
    static void unlink_open_partials() noexcept;
    /// Most .partial files registered at once; a further AtomicFile is refused (TraceError).
    static constexpr int kMaxOpen = 32;
    /// Longest PATH.partial (bytes, NUL included) that can be registered.
    static constexpr size_t kMaxPathBytes = 4096;

  private:
    [[noreturn]] void fail(const std::string& what, int error);

    std::string path_, partial_;
    std::FILE* file_ = nullptr;
    int slot_ = -1; ///< index in the registry of open .partial files
};

} // namespace gap8::trace
