// The logger's CSV: the header fields, the labels to channels (name, scale, unit), raw integer rows.
#include "sim/trace/logger_csv_reader.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "sim/trace/rld_format.h"

namespace gap8::trace {

namespace {

std::string trim(const std::string& s) {
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// A plain decimal integer (optional sign), or none.
std::optional<int64_t> parse_int(const std::string& text) {
    std::string t = trim(text);
    if (t.empty() || t.size() > 20) return std::nullopt;
    size_t i = t[0] == '-' || t[0] == '+' ? 1 : 0;
    if (i == t.size()) return std::nullopt;
    __int128 v = 0;
    for (; i < t.size(); ++i) {
        if (t[i] < '0' || t[i] > '9') return std::nullopt;
        v = v * 10 + (t[i] - '0');
        if (v > (__int128)INT64_MAX) return std::nullopt;
    }
    return t[0] == '-' ? -(int64_t)v : (int64_t)v;
}

/// Printable for a message: at most 40 characters, other bytes as \xNN.
std::string shown(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size() && i < 40; ++i) {
        unsigned char c = (unsigned char)text[i];
        out += c >= 0x20 && c < 0x7F ? std::string(1, (char)c) : fmt::format("\\x{:02x}", c);
    }
    return text.size() > 40 ? out + "..." : out;
}

/// The power of ten of a label's prefix: "", "m", "u", "n", "p", "k", optionally led by "10" ("10n": -8).
std::optional<int32_t> prefix_scale(std::string p) {
    int32_t scale = 0;
    if (p.starts_with("10")) scale = 1, p.erase(0, 2);
    if (p.empty()) return scale;
    if (p.size() != 1) return std::nullopt;
    switch (p[0]) {
    case 'm': return scale - 3;
    case 'u': return scale - 6;
    case 'n': return scale - 9;
    case 'p': return scale - 12;
    case 'k': return scale + 3;
    case 'M': return scale + 6;
    case 'G': return scale + 9;
    default: return std::nullopt;
    }
}

} // namespace

LoggerCsvReader::LoggerCsvReader(const std::string& path) : path_(path) {
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*f) throw TraceError(path + ": cannot open: " + std::strerror(errno));
    in_ = std::move(f);
    parse_header();
}

LoggerCsvReader::LoggerCsvReader(std::unique_ptr<std::istream> in, std::string name)
    : path_(std::move(name)), in_(std::move(in)) {
    parse_header();
}

void LoggerCsvReader::fail(const std::string& what) const {
    throw TraceError(fmt::format("{}: line {}: {}", path_, line_, what));
}

bool LoggerCsvReader::read_line(std::string& line) {
    line.clear();
    char c;
    bool any = false;
    while (in_->get(c)) {
        any = true;
        if (c == '\n') break;
        if (line.size() >= kMaxLineBytes) {
            ++line_;
            fail(fmt::format("line longer than {} bytes", kMaxLineBytes));
        }
        line += c;
    }
    if (!any) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back(); // written on Windows, or by a spreadsheet
    return true;
}

void LoggerCsvReader::parse_header() {
    std::string line;
    if (!read_line(line)) fail("empty file");
    if (line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    if (line != "RocketLogger CSV File") fail("the first line is not \"RocketLogger CSV File\"");
    bool have_rate = false, have_block = false, have_version = false;
    for (;;) {
        if (!read_line(line)) fail("the file ends in its header (no empty line, no column labels)");
        if (line.empty()) break;
        size_t comma = line.find(',');
        if (comma == std::string::npos)
            fail(fmt::format("header line \"{}\": no \"KEY,VALUE\"", shown(line)));
        std::string key = line.substr(0, comma), value = line.substr(comma + 1);
        auto number = [&](int64_t lo, int64_t hi) {
            std::optional<int64_t> v = parse_int(value);
            if (!v || *v < lo || *v > hi)
                fail(fmt::format("{}: \"{}\" is not an integer in {} ... {}", key, shown(trim(value)), lo,
                                 hi));
            return *v;
        };
        if (key == "File Version") {
            info_.file_version = (uint16_t)number(1, 4), have_version = true;
        } else if (key == "Block Size") {
            info_.block_size = (uint32_t)number(1, UINT32_MAX), have_block = true;
        } else if (key == "Block Count") {
            stated_blocks_ = (uint64_t)number(0, INT64_MAX);
        } else if (key == "Sample Count") {
            stated_samples_ = (uint64_t)number(0, INT64_MAX);
        } else if (key == "Sample Rate") {
            info_.sample_rate_Hz = (uint32_t)number(1, 64000), have_rate = true;
        } else if (key == "MAC Address") {
            unsigned m[6];
            char end;
            if (std::sscanf(trim(value).c_str(), "%2x:%2x:%2x:%2x:%2x:%2x%c", &m[0], &m[1], &m[2], &m[3],
                            &m[4], &m[5], &end) != 6)
                fail(fmt::format("MAC Address: \"{}\" is not aa:bb:cc:dd:ee:ff", shown(trim(value))));
            for (int i = 0; i < 6; ++i)
                info_.mac[(size_t)i] = (uint8_t)m[i];
        } else if (key == "Start Time") {
            // ctime()'s layout, "Wed May 10 09:05:17 2017", read as UTC (the logger's clock normally is).
            std::tm tm{};
            std::string v = trim(value);
            const char* rest = strptime(v.c_str(), "%a %b %d %H:%M:%S %Y", &tm);
            if (!rest || *rest) fail(fmt::format("Start Time: \"{}\" is not ctime()'s layout", shown(v)));
            info_.start_sec = (int64_t)timegm(&tm), info_.start_nsec = 0;
            have_start_ = true;
        } else if (key == "Comment") {
            info_.comment = value;
        } else {
            warnings_.push_back(fmt::format(
                "line {}: header field \"{}\" is not one the logger writes; ignored", line_, shown(key)));
        }
    }
    if (!have_rate) fail("the header has no Sample Rate");
    if (!have_version) info_.file_version = 4;
    if (!have_block) info_.block_size = info_.sample_rate_Hz;
    if (!read_line(line)) fail("no column labels after the header's empty line");
    parse_labels(line);
    if (read_line(line) && !(line.empty() && in_->peek() == EOF)) {
        first_row_.emplace();
        parse_row(line, *first_row_);
    }
}

void LoggerCsvReader::parse_labels(const std::string& line) {
    if (line.empty() || line[0] != ',')
        fail("the column labels do not start with ',' (the unnamed time column)");
    std::set<std::string> names;
    bool analog_seen = false;
    for (size_t start = 1; start <= line.size();) {
        size_t comma = std::min(line.find(',', start), line.size());
        std::string label = trim(line.substr(start, comma - start));
        start = comma + 1;
        size_t column = info_.channels.size() + 1;
        Channel ch;
        size_t bracket = label.find(" [");
        if (bracket != std::string::npos) {
            if (!label.ends_with("]") || label.size() < bracket + 4)
                fail(fmt::format("column {} (\"{}\"): a unit is \"[PREFIXUNIT]\"", column, shown(label)));
            ch.name = label.substr(0, bracket);
            std::string unit = label.substr(bracket + 2, label.size() - bracket - 3);
            char u = unit.back();
            ch.unit = u == 'V'   ? Unit::Volt
                      : u == 'A' ? Unit::Ampere
                      : u == 's' ? Unit::Second
                                 : Unit::Undefined;
            std::optional<int32_t> scale = prefix_scale(unit.substr(0, unit.size() - 1));
            if (ch.unit == Unit::Undefined || !scale || !is_known_scale(*scale))
                fail(fmt::format("column {} (\"{}\"): unit \"{}\" is not one the logger writes (V, A, s with "
                                 "10n, n, 10p, u, m, ...)",
                                 column, shown(label), shown(unit)));
            ch.scale = *scale;
        } else {
            ch.name = label;
            ch.unit = label.ends_with("_valid") ? Unit::RangeValid
                      : label.starts_with("DI") ? Unit::Binary
                                                : Unit::Unitless;
        }
        if (ch.name.empty()) fail(fmt::format("column {}: no channel name", column));
        if (!names.insert(ch.name).second)
            fail(fmt::format("column {} (\"{}\"): a second column of that name", column, shown(ch.name)));
        if (ch.binary() && analog_seen)
            fail(fmt::format(
                "column {} (\"{}\"): a binary channel after an analog one (binary ones come first)", column,
                shown(ch.name)));
        analog_seen = analog_seen || !ch.binary();
        info_.channels.push_back(ch);
    }
    // A current's valid flag is the range-valid channel of its name (I1L -> I1L_valid), as the logger links
    // them.
    for (Channel& ch : info_.channels)
        if (ch.unit == Unit::Ampere)
            if (int k = info_.find(ch.name + "_valid");
                k >= 0 && info_.channels[(size_t)k].unit == Unit::RangeValid)
                ch.link = (uint16_t)k;
    fields_.reserve(info_.channels.size() + 1);
}

bool LoggerCsvReader::next_row(std::vector<int64_t>& row) {
    if (done_) return false;
    if (first_row_) {
        row = std::move(*first_row_);
        first_row_.reset();
        ++samples_;
        return true;
    }
    std::string line;
    if (!read_line(line) || (line.empty() && in_->peek() == EOF)) {
        done_ = true;
        if (stated_samples_ != samples_)
            warnings_.push_back(
                fmt::format("the header's Sample Count is {}, the file holds {} rows (the "
                            "logger rewrites the count after each block: a recording cut short?)",
                            stated_samples_, samples_));
        uint64_t blocks = (samples_ + info_.block_size - 1) / info_.block_size;
        if (stated_blocks_ != blocks && stated_samples_ == samples_)
            warnings_.push_back(fmt::format("the header's Block Count is {}, {} rows of {} make {}",
                                            stated_blocks_, samples_, info_.block_size, blocks));
        return false;
    }
    parse_row(line, row);
    ++samples_;
    return true;
}

void LoggerCsvReader::parse_row(const std::string& line, std::vector<int64_t>& row) {
    fields_.clear();
    for (size_t start = 0; start <= line.size();) {
        size_t comma = std::min(line.find(',', start), line.size());
        fields_.push_back(line.substr(start, comma - start));
        start = comma + 1;
    }
    const size_t n = info_.channels.size();
    if (fields_.size() != n + 1)
        fail(fmt::format("{} fields, the labels have {} (a time column and {} channels)", fields_.size(),
                         n + 1, n));
    if (!fields_[0].empty()) {
        // A block's first row: "sec.nsec", its realtime timestamp; the first one dates the trace.
        const std::string& t = fields_[0];
        size_t dot = t.find('.');
        std::optional<int64_t> sec = parse_int(t.substr(0, dot));
        std::optional<int64_t> nsec =
            dot == std::string::npos ? std::optional<int64_t>(0) : parse_int(t.substr(dot + 1));
        if (!sec || !nsec || *nsec < 0 || *nsec > 999999999 ||
            (dot != std::string::npos && t.size() - dot - 1 != 9))
            fail(fmt::format("column 1: \"{}\" is not a timestamp SECONDS.NANOSECONDS (9 digits)", shown(t)));
        if (samples_ == 0 && (!have_start_ || *sec == info_.start_sec))
            info_.start_sec = *sec, info_.start_nsec = *nsec;
    }
    row.resize(n);
    for (size_t k = 0; k < n; ++k) {
        const Channel& ch = info_.channels[k];
        std::optional<int64_t> v = parse_int(fields_[k + 1]);
        if (!v)
            fail(fmt::format("column {} ({}): \"{}\" is not an integer (the logger writes raw values)", k + 2,
                             ch.name, shown(fields_[k + 1])));
        if (ch.binary() && *v != 0 && *v != 1)
            fail(fmt::format("column {} ({}): {} is not 0 or 1", k + 2, ch.name, *v));
        if (*v < INT32_MIN || *v > INT32_MAX)
            fail(fmt::format("column {} ({}): {} is out of range (a 32-bit value, as the logger stores it)",
                             k + 2, ch.name, *v));
        row[k] = *v;
    }
}

} // namespace gap8::trace
