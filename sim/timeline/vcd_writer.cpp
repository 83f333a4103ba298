#include "sim/timeline/vcd_writer.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include <fmt/format.h>

namespace gap8::timeline {

std::string vcd_identifier(uint32_t n) {
    std::string id;
    do {
        id += char(33 + n % 94);
        n /= 94;
    } while (n > 0);
    return id;
}

VcdWriter::VcdWriter(std::FILE* out, std::string version) : out_(out) {
    fmt::print(out_, "$version {} $end\n$timescale 1ps $end\n", version);
}

void VcdWriter::begin_scope(const std::string& name) { fmt::print(out_, "$scope module {} $end\n", name); }
void VcdWriter::end_scope() { fmt::print(out_, "$upscope $end\n"); }

uint32_t VcdWriter::add_wire(const std::string& name, uint32_t width) {
    if (width == 0 || width > 64)
        throw std::invalid_argument(fmt::format("VCD wire {}: width {}", name, width));
    signals_.push_back({vcd_identifier(uint32_t(signals_.size())), width, 0});
    fmt::print(out_, "$var wire {} {} {} $end\n", width, signals_.back().id, name);
    return uint32_t(signals_.size() - 1);
}

uint32_t VcdWriter::add_real(const std::string& name) {
    signals_.push_back({vcd_identifier(uint32_t(signals_.size())), 0, std::bit_cast<uint64_t>(0.0)});
    fmt::print(out_, "$var real 64 {} {} $end\n", signals_.back().id, name);
    return uint32_t(signals_.size() - 1);
}

void VcdWriter::end_definitions() {
    fmt::print(out_, "$enddefinitions $end\n#0\n$dumpvars\n");
    for (const Signal& s : signals_)
        write_value(s, s.last);
    fmt::print(out_, "$end\n");
    time_written_ = true;
    defined_ = true;
}

void VcdWriter::write_value(const Signal& s, uint64_t v) {
    if (s.width == 0)
        fmt::print(out_, "r{} {}\n", std::bit_cast<double>(v), s.id);
    else if (s.width == 1)
        fmt::print(out_, "{}{}\n", v & 1, s.id);
    else
        fmt::print(out_, "b{:b} {}\n", v, s.id);
}

void VcdWriter::change(TimePs t, uint32_t signal, uint64_t value) {
    Signal& s = signals_[signal];
    if (s.width < 64) value &= (uint64_t(1) << s.width) - 1;
    if (value == s.last) return;
    s.last = value;
    pending_.push_back({t, signal, value});
}

void VcdWriter::change_real(TimePs t, uint32_t signal, double value) {
    Signal& s = signals_[signal];
    const uint64_t bits = std::bit_cast<uint64_t>(value);
    if (bits == s.last) return;
    s.last = bits;
    pending_.push_back({t, signal, bits});
}

void VcdWriter::flush(TimePs before) {
    std::stable_sort(pending_.begin(), pending_.end(),
                     [](const Change& a, const Change& b) { return a.time < b.time; });
    std::size_t n = 0;
    for (; n < pending_.size() && pending_[n].time < before; ++n) {
        TimePs t = pending_[n].time;
        if (t < written_time_) {
            ++late_;
            t = written_time_;
        }
        if (t != written_time_ || !time_written_) {
            fmt::print(out_, "#{}\n", t);
            written_time_ = t;
            time_written_ = true;
        }
        write_value(signals_[pending_[n].signal], pending_[n].value);
        ++written_;
    }
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(n));
}

void VcdWriter::finish(TimePs end) {
    flush(kTimeNever);
    if (end > written_time_) fmt::print(out_, "#{}\n", end);
}

} // namespace gap8::timeline
