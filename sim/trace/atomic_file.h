#pragma once
// A text file written to PATH.partial and renamed to PATH by commit(): no half-written file claims to be
// whole.
#include <cstdio>
#include <string>

namespace gap8::trace {

class AtomicFile {
  public:
    explicit AtomicFile(std::string path);
    ~AtomicFile(); ///< removes PATH.partial unless committed
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* get() const { return file_; }
    const std::string& path() const { return path_; }
    void write(const std::string& text);
    /// Closes and renames; throws TraceError on a write error.
    void commit();
    /// Removes the .partial of every AtomicFile still open. Async-signal-safe (unlink(2) over a fixed
    /// table, no allocation or lock): a SIGINT handler calls it before _exit.
    static void unlink_open_partials() noexcept;

  private:
    std::string path_, partial_;
    std::FILE* file_ = nullptr;
    int slot_ = -1; ///< this file's entry in the table unlink_open_partials() walks
};

} // namespace gap8::trace
