#pragma once
// A set of output files published together: each is written whole under a fresh staged name beside its
// final one (FINAL.XXXXXX.staged), and publish() renames them all at once, with SIGINT and SIGTERM held
// off for the renames, so that a folder shows the whole set or none of it (an older set stays as it was
// until publish()). A final path that is a device or FIFO is written in place (it is never replaced).
// The staged names are in the cleanup registry: a signal handler removes them
// (AtomicFile::unlink_open_partials).
#include <string>
#include <vector>

namespace gap8::trace {

class StagedFiles {
  public:
    StagedFiles() = default;
    ~StagedFiles(); ///< removes the staged files not published
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;
    StagedFiles(StagedFiles&& other) noexcept;
    StagedFiles& operator=(StagedFiles&&) = delete;

    /// The name to write `final_path` under (an empty file created there with O_EXCL|O_NOFOLLOW, so that
    /// the name is this set's alone), or `final_path` itself when it is a device or FIFO. Throws TraceError.
    std::string stage(const std::string& final_path);
    /// Renames every staged file to its final name, SIGINT/SIGTERM blocked meanwhile (restored after: a
    /// caller that wants a signal arriving now to be ignored keeps them blocked itself). On a rename error
    /// the set's final names are removed (no half set is left) and TraceError names the file and reason.
    void publish();
    /// The final paths, in the order staged.
    std::vector<std::string> final_paths() const;

  private:
    struct Entry {
        std::string final_path, staged_path; ///< equal when written in place
        int slot = -1;                       ///< cleanup registry slot of staged_path
    };
    void remove_staged() noexcept;
    std::vector<Entry> entries_;
};

} // namespace gap8::trace
