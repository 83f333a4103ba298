#include "sim/sweep/progress.h"

#include <cmath>

#include <fmt/format.h>

namespace gap8::sweep {

std::string duration_text(double seconds) {
    const long s = std::lround(seconds);
    if (s < 60) return fmt::format("{} s", s);
    if (s < 3600) return fmt::format("{} m {:02} s", s / 60, s % 60);
    return fmt::format("{} h {:02} m", s / 3600, (s % 3600) / 60);
}

Progress::Progress(std::FILE* out, bool bar, size_t to_run)
    : out_(out), bar_(bar), to_run_(to_run), started_(std::chrono::steady_clock::now()), drawn_(started_) {}

void Progress::point_done(const Point& p, const Row& row, double seconds) {
    ++done_;
    const bool ok = row.value("status", "") == "ok";
    if (!ok) ++failed_;
    if (!out_) return;
    if (bar_) {
        draw();
        return;
    }
    fmt::print(out_, "sweep: [{}/{}] point {} {} in {:.1f} s: {}\n", done_, to_run_, p.index,
               ok ? "ok" : "FAILED", seconds, params_text(p));
    std::fflush(out_);
}

void Progress::tick() {
    if (!out_ || !bar_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - drawn_ < std::chrono::milliseconds(250)) return;
    draw();
}

void Progress::draw() {
    drawn_ = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(drawn_ - started_).count();
    constexpr int kWidth = 30;
    const int filled = to_run_ ? static_cast<int>(kWidth * done_ / to_run_) : kWidth;
    std::string eta = "ETA -";
    if (done_ > 0 && done_ < to_run_)
        eta = "ETA " +
              duration_text(elapsed / static_cast<double>(done_) * static_cast<double>(to_run_ - done_));
    else if (done_ == to_run_)
        eta = "done";
    fmt::print(out_, "\r[{}{}] {}/{} points{}  {}  {}   ", std::string(static_cast<size_t>(filled), '#'),
               std::string(static_cast<size_t>(kWidth - filled), '.'), done_, to_run_,
               failed_ ? fmt::format(", {} failed", failed_) : "", duration_text(elapsed), eta);
    std::fflush(out_);
    shown_ = true;
}

void Progress::finish() {
    if (out_ && bar_ && shown_) {
        draw();
        fmt::print(out_, "\n");
    }
}

} // namespace gap8::sweep
