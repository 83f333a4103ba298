// Tidy CSV reader: header to channels, the rate from the time step (checked against the rates the
// RocketLogger formats hold), every value checked for its column's type, decimals and range.
#include "sim/trace/tidy_csv_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "sim/trace/decimal.h"
#include "sim/trace/rld_format.h"
#include "sim/trace/tidy_csv.h"

namespace gap8::trace {

namespace {

bool ends_with(const std::string& s, std::string_view end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// The scale a channel gets back from its name: the logger's for the standard names.
int default_scale(const std::string& name, Unit unit) {
    if (unit == Unit::Volt) return -8;
    if (unit == Unit::Ampere) return ends_with(name, "L") ? -11 : -9;
    if (unit == Unit::Second) return -9;
    if (unit == Unit::DegC || unit == Unit::Pascal) return -3;
    return 0;
}

/// One real sample spacing at 1 Sps in ps (rocketlogger.md §1.7): the step of rate r is this / r.
constexpr int64_t kOneSpsStep_ps = 1003520000000;

/// ps as seconds for messages, exact (a difference of two times may need more than 64 bits).
std::string seconds(__int128 ps) {
    unsigned __int128 magnitude = ps < 0 ? -(unsigned __int128)ps : (unsigned __int128)ps;
    auto whole = (uint64_t)(magnitude / 1000000000000u), frac = (uint64_t)(magnitude % 1000000000000u);
    std::string text = fmt::format("{}{}", ps < 0 ? "-" : "", whole);
    if (frac) {
        std::string digits = fmt::format("{:012}", frac);
        text.append(".").append(digits, 0, digits.find_last_not_of('0') + 1);
    }
    return text;
}

/// Text of a field for a message: printable ASCII as is (shortened), other bytes as \xNN.
std::string shown(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size() && i < 40; ++i) {
        unsigned char c = (unsigned char)text[i];
        out += c >= 0x20 && c < 0x7F ? std::string(1, (char)c) : fmt::format("\\x{:02x}", c);
    }
    return text.size() > 40 ? out + "..." : out;
}

} // namespace

TidyCsvReader::TidyCsvReader(const std::string& path) : path_(path) {
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*f) throw TraceError(path + ": cannot open: " + std::strerror(errno));
    in_ = std::move(f);
    parse_header();
}

TidyCsvReader::TidyCsvReader(std::unique_ptr<std::istream> in, std::string name)
    : path_(std::move(name)), in_(std::move(in)) {
    parse_header();
}

void TidyCsvReader::parse_header() {
    std::vector<std::string> head;
    if (!read_line(head) || head.empty() || head[0] != "time_s")
        fail("not a tidy CSV: the first line must start with time_s");
    std::set<std::string> seen;
    for (size_t c = 1; c < head.size(); ++c) {
        const std::string& name = head[c];
        std::string where = fmt::format("column {} ('{}'): ", c + 1, shown(name));
        if (name.empty()) fail(fmt::format("column {}: empty column name", c + 1));
        if (!seen.insert(name).second) fail(where + "duplicate column name");
        int channel = -1;
        bool derived =
            name == "layer" || name == "total_power_mW" || name.starts_with("fc_") || name.starts_with("cl_");
        if (name == "layer") layer_column_ = (int)c;
        if (!derived) {
            Channel ch{name, Unit::Unitless, 0};
            for (const TidyUnit& n : tidy_units())
                if (ends_with(name, n.suffix) && name.size() > std::strlen(n.suffix)) {
                    ch = {name.substr(0, name.size() - std::strlen(n.suffix)), n.unit, 0};
                    break;
                }
            if (ch.unit == Unit::Unitless) {
                if (name.starts_with("DI")) ch.unit = Unit::Binary;
                if (ends_with(name, "_valid")) ch.unit = Unit::RangeValid;
            }
            if (info_.find(ch.name) >= 0) fail(where + "a second column for channel " + shown(ch.name));
            ch.scale = default_scale(ch.name, ch.unit);
            channel = (int)info_.channels.size();
            info_.channels.push_back(ch);
        }
        column_channel_.push_back(channel);
        column_names_.push_back(name);
    }
    if (info_.channels.empty()) fail("no channel columns");
    for (Channel& ch : info_.channels) {
        int valid = info_.find(ch.name + "_valid");
        if (ch.unit == Unit::Ampere && valid >= 0 && info_.channels[valid].unit == Unit::RangeValid)
            ch.link = (uint16_t)valid;
    }
    for (size_t k = 1; k < info_.channels.size(); ++k)
        if (info_.channels[k].binary() && !info_.channels[k - 1].binary())
            fail("binary column " + shown(info_.channels[k].name) + " after an analog column");
    derive_rate();
}

void TidyCsvReader::derive_rate() {
    // The rate from the first time step, at the logger's real sample spacing.
    std::vector<std::string> first, second;
    if (read_line(first)) lookahead_.push_back({line_, first});
    if (read_line(second)) lookahead_.push_back({line_, second});
    info_.sample_rate_Hz = 1000;
    if (lookahead_.size() == 2) {
        row_line_ = lookahead_[0].first;
        first_time_ps_ = parse_time(first[0]);
        row_line_ = lookahead_[1].first;
        int64_t t1 = parse_time(second[0]);
        // Both fit int64, their difference may not: computed in 128 bits.
        __int128 step = (__int128)t1 - first_time_ps_;
        if (step <= 0)
            fail(fmt::format(
                "column 1 (time_s): {} s is not after the previous row's {} s: time_s must increase",
                seconds(t1), seconds(first_time_ps_)));
        __int128 rate = (kOneSpsStep_ps + step / 2) / step;
        std::string exact = fmt::format("{:.6g} Sps", (double)kOneSpsStep_ps / (double)step);
        if (rate < kMinRate_Sps)
            fail(
                fmt::format("time step {} s ({}) is slower than {} Sps, the slowest rate of the RocketLogger "
                            "formats (1 Sps is a step of 1.00352 s)",
                            seconds(step), exact, kMinRate_Sps));
        if (rate > kMaxRate_Sps)
            fail(
                fmt::format("time step {} s ({}) is faster than {} Sps, the fastest rate of the RocketLogger "
                            "formats (64000 Sps is a step of {} s)",
                            seconds(step), exact, kMaxRate_Sps, seconds(kOneSpsStep_ps / kMaxRate_Sps)));
        // The rate is a whole number of Sps: a step far from 1.00352 s / rate would be read at a
        // wrong rate (e.g. 2 s as 1 Sps), so more than 1 % off is refused.
        __int128 rate_step = kOneSpsStep_ps / rate,
                 off = rate_step > step ? rate_step - step : step - rate_step;
        if (off * 100 > step)
            fail(fmt::format(
                "time step {} s ({}) is not the step of a whole number of samples per second "
                "(the nearest, {} Sps, has a step of {} s); RocketLogger rates are whole numbers "
                "from {} to {} Sps",
                seconds(step), exact, (int64_t)rate, seconds(rate_step), kMinRate_Sps, kMaxRate_Sps));
        info_.sample_rate_Hz = (uint32_t)rate;
        step_ps_ = (int64_t)step;
        row_line_ = 0;
    }
    info_.block_size = info_.sample_rate_Hz;
}

void TidyCsvReader::fail(const std::string& what) const {
    throw TraceError(fmt::format("{}: line {}: {}", path_, row_line_ ? row_line_ : line_, what));
}

bool TidyCsvReader::read_line(std::vector<std::string>& fields) {
    std::streambuf* buf = in_->rdbuf();
    std::string line;
    bool any = false;
    for (int c; (c = buf->sbumpc()) != std::char_traits<char>::eof();) {
        any = true;
        if (c == '\n') break;
        if (line.size() >= kMaxLineBytes) {
            row_line_ = 0, line_ += 1;
            fail(fmt::format("line longer than {} bytes (not a tidy CSV?)", kMaxLineBytes));
        }
        line.push_back((char)c);
    }
    if (!any) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    fields.clear();
    size_t start = 0;
    while (true) {
        size_t comma = line.find(',', start);
        fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return true;
}

int64_t TidyCsvReader::parse_time(const std::string& text) const {
    ScaledValue v = parse_scaled_value(text, -12);
    switch (v.status) {
    case ScaledStatus::Ok: return v.value;
    case ScaledStatus::NotANumber: fail(fmt::format("column 1 (time_s): '{}' is not a number", shown(text)));
    case ScaledStatus::TooManyDecimals:
        fail(fmt::format("column 1 (time_s): '{}' has more than 12 decimals (time_s is in ps steps)",
                         shown(text)));
    case ScaledStatus::OutOfRange: break;
    }
    fail(fmt::format("column 1 (time_s): '{}' is out of range: time_s is at most {} s in magnitude (64-bit "
                     "picoseconds, about 106 days)",
                     shown(text), format_scaled(INT64_MAX, -12)));
}

int64_t TidyCsvReader::parse_value(const std::string& text, size_t column, const Channel& ch) const {
    std::string where = fmt::format("column {} ({}): ", column + 1, shown(column_names_[column - 1]));
    if (ch.binary()) {
        if (text == "0" || text == "1") return text[0] - '0';
        fail(where + fmt::format("'{}' is not 0 or 1 (a binary channel)", shown(text)));
    }
    // The values are the logger's 32-bit integers in the channel's scale (rocketlogger.md §1.5).
    int exponent = tidy_exponent(ch);
    ScaledValue v = parse_scaled_value(text, exponent);
    if (v.status == ScaledStatus::NotANumber) fail(where + fmt::format("'{}' is not a number", shown(text)));
    if (v.status == ScaledStatus::TooManyDecimals)
        fail(where + fmt::format("'{}' has more than {} decimals (the column is in steps of 1e{})",
                                 shown(text), -exponent, exponent));
    if (v.status == ScaledStatus::OutOfRange || v.value < INT32_MIN || v.value > INT32_MAX)
        fail(where + fmt::format("'{}' is out of range: the column holds {} to {} (32-bit values in steps of "
                                 "1e{}, as the logger stores them)",
                                 shown(text), format_scaled(INT32_MIN, exponent),
                                 format_scaled(INT32_MAX, exponent), exponent));
    return v.value;
}

bool TidyCsvReader::next_row(std::vector<int64_t>& row) {
    std::vector<std::string> fields;
    if (!lookahead_.empty()) {
        row_line_ = lookahead_.front().first;
        fields = std::move(lookahead_.front().second);
        lookahead_.erase(lookahead_.begin());
    } else if (read_line(fields)) {
        row_line_ = line_;
    } else {
        if (!markers_.empty() && markers_.back().end_sample == 0) markers_.back().end_sample = sample_;
        return false;
    }
    if (fields.size() != column_channel_.size() + 1)
        fail(fmt::format("{} fields, the header has {}", fields.size(), column_channel_.size() + 1));
    int64_t time_ps = parse_time(fields[0]);
    if (step_ps_) {
        // Uniform sampling: row k is at first + k × step, to within half a step (rounded decimals).
        __int128 expected = (__int128)first_time_ps_ + (__int128)sample_ * step_ps_;
        __int128 off = time_ps > expected ? time_ps - expected : expected - time_ps;
        if (off * 2 >= step_ps_)
            fail(fmt::format(
                "column 1 (time_s): {} s is not the time of sample {} ({} s = first time + {} x the "
                "step of {} s): the samples must be evenly spaced",
                seconds(time_ps), sample_, seconds(expected), sample_, seconds(step_ps_)));
    }
    row.assign(info_.channels.size(), 0);
    for (size_t c = 1; c < fields.size(); ++c) {
        int k = column_channel_[c - 1];
        if ((int)c == layer_column_) {
            const std::string& name = fields[c];
            bool open = !markers_.empty() && markers_.back().end_sample == 0;
            if (open && markers_.back().name != name)
                markers_.back().end_sample = sample_, open = false, ++changes_;
            if (!open && !name.empty()) markers_.push_back({name, sample_, 0}), ++changes_;
        }
        if (k >= 0) row[k] = parse_value(fields[c], c, info_.channels[k]);
    }
    ++sample_;
    return true;
}

} // namespace gap8::trace
