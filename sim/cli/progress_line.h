#pragma once
// The progress line of a long run on stderr: shown once a second has passed and only when stderr is a
// terminal (a person is watching), rewritten in place; exec, run and regress draw theirs with it.
#include <chrono>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

namespace gap8::cli {

class ProgressLine {
  public:
    ProgressLine() : started_(std::chrono::steady_clock::now()), tty_(isatty(STDERR_FILENO)) {}

    /// Rewrites the line with "[gap8sim] " and `text(seconds since the start)`, if it is shown at all now.
    template <typename Text>
    void update(Text text) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        if (!tty_ || s < 1.0) return;
        fmt::print(stderr, "\r[gap8sim] {}", text(s));
        shown_ = true;
    }
    /// After the run: the line, if it was shown, stays (a new line) ...
    void keep() const {
        if (shown_) fmt::print(stderr, "\n");
    }
    /// ... or is erased.
    void erase() const {
        if (shown_) fmt::print(stderr, "\r\033[K");
    }

  private:
    std::chrono::steady_clock::time_point started_;
    bool tty_;
    bool shown_ = false;
};

} // namespace gap8::cli
