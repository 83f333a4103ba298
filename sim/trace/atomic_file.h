#pragma once
// An output file that no reader sees half-written. A regular file (or a new one) is written to a
// temporary of its own, PATH.XXXXXX.partial (a fresh name, created with O_CREAT|O_EXCL|O_NOFOLLOW: never
// an existing file, never through a symlink, never shared with another writer), and renamed to PATH by
// commit(). An existing PATH that is not a regular file (a device such as /dev/null or /dev/full, a FIFO,
// a terminal) is written in place and never replaced (one that cannot seek, a FIFO, gets the file whole at
// commit(), kept in memory until then, since the writers rewrite their headers). Every error names the file
// and the reason (strerror); a failed commit removes the temporary.
#include <cstdio>
#include <string>

#include "sim/trace/cleanup_registry.h"

namespace gap8::trace {

class AtomicFile {
  public:
    /// Opens the temporary (or the device) for writing, so that an unwritable PATH fails here, before any
    /// work is done.
    explicit AtomicFile(std::string path);
    ~AtomicFile(); ///< removes the temporary unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* get() const { return file_; }
    const std::string& path() const { return path_; }
    /// The temporary's name; PATH itself when written in place.
    const std::string& partial_path() const { return partial_; }
    /// True when PATH is written in place (it exists and is not a regular file).
    bool in_place() const { return in_place_; }
    void write(const std::string& text);
    /// write() for binary data.
    void write(const void* data, size_t bytes);
    /// Moves the write position to `offset` from the start (to rewrite a header).
    void seek(long offset);
    /// Pushes what is buffered to the file now; throws TraceError (temporary removed) on an error such as
    /// a full disk.
    void flush();
    /// Closes and renames (in place: closes); throws TraceError on a write, close or rename error, or when
    /// PATH has become something other than a regular file meanwhile (the temporary removed).
    void commit();
    /// Closes and removes the temporary now (after an error), instead of at destruction.
    void discard() noexcept;

    /// Fails now, with the reason (TraceError), if PATH cannot be written: a temporary is created and
    /// removed again; a device or FIFO is checked with access(2), since opening a FIFO would wait for a
    /// reader.
    static void check_writable(const std::string& path);

    /// Removes every temporary currently open in the process, and every staged file (StagedFiles).
    /// Async-signal-safe (cleanup::unlink_all): for a SIGINT/SIGTERM handler before _exit(). The objects
    /// stay as they are; the process is expected to end.
    static void unlink_open_partials() noexcept;
    /// Most temporaries (and staged files) registered at once; a further AtomicFile is refused (TraceError).
    static constexpr int kMaxOpen = cleanup::kMaxPaths;
    /// Longest temporary name (bytes, NUL included) that can be registered.
    static constexpr size_t kMaxPathBytes = cleanup::kMaxPathBytes;

  private:
    [[noreturn]] void fail(const std::string& what, int error);
    void open_in_place();
    void open_temporary();

    std::string path_, partial_;
    std::FILE* file_ = nullptr;
    bool in_place_ = false;
    int pipe_fd_ = -1;   ///< in place on a FIFO, pipe or terminal: written from memory_ at commit()
    std::string memory_; ///< the file's bytes, for pipe_fd_ (which cannot seek to rewrite a header)
    int slot_ = -1;      ///< index in the cleanup registry of the temporary
};

/// A fresh name beside `path`: PATH.XXXXXX`suffix` (six random letters and digits).
std::string unique_sibling_name(const std::string& path, const char* suffix);

} // namespace gap8::trace
