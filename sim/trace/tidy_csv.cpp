// Tidy CSV: exact decimals for the raw channels, %.9g for the derived ones.
#include "sim/trace/tidy_csv.h"

#include <fmt/format.h>

#include "sim/trace/decimal.h"
#include "sim/trace/rld_format.h"

namespace gap8::trace {

namespace {

struct UnitName {
    Unit unit;
    const char* suffix;
    int shift; ///< the column is in 10^shift of the SI unit (mA: -3)
};
constexpr UnitName kUnitNames[] = {
    {Unit::Volt, "_V", 0},    {Unit::Ampere, "_mA", -3},  {Unit::Second, "_s", 0}, {Unit::Lux, "_lx", 0},
    {Unit::DegC, "_degC", 0}, {Unit::Percent, "_pct", 0}, {Unit::Pascal, "_Pa", 0}};

const UnitName* unit_name(Unit u) {
    for (const UnitName& n : kUnitNames)
        if (n.unit == u) return &n;
    return nullptr;
}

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

} // namespace

std::string tidy_column(const Channel& ch) {
    const UnitName* n = unit_name(ch.unit);
    return n ? ch.name + n->suffix : ch.name;
}

TidyCsvWriter::TidyCsvWriter(std::string path, TraceInfo info)
    : file_(std::move(path)), info_(std::move(info)), domains_(find_domains(info_)), markers_(info_) {
    std::string head = "time_s";
    for (const Channel& ch : info_.channels)
        head.append(",").append(tidy_column(ch));
    bool any_power = false;
    for (const Domain& d : domains_) {
        if (d.voltage >= 0) head += "," + d.label + "_vdd_V";
        head += "," + d.label + "_current_mA";
        if (d.has_power()) head += "," + d.label + "_power_mW";
        any_power |= d.has_power();
    }
    if (any_power) head += ",total_power_mW";
    file_.write(head + ",layer\n");
}

void TidyCsvWriter::add_row(std::span<const int64_t> row) {
    if (row.size() != info_.channels.size())
        throw TraceError(fmt::format("{}: sample has {} values for {} channels", file_.path(), row.size(),
                                     info_.channels.size()));
    std::string line = format_scaled((int64_t)(samples_ * info_.sample_period_ps()), -12);
    for (size_t k = 0; k < row.size(); ++k) {
        const UnitName* n = unit_name(info_.channels[k].unit);
        line.append(",").append(format_scaled(row[k], info_.channels[k].scale - (n ? n->shift : 0)));
    }
    double total_W = 0;
    bool any_power = false;
    for (const Domain& d : domains_) {
        if (d.voltage >= 0) line += fmt::format(",{:.9g}", si_value(info_, row, d.voltage));
        line += fmt::format(",{:.9g}", current_A(info_, d, row) * 1e3);
        if (d.has_power()) {
            double p = power_W(info_, d, row);
            line += fmt::format(",{:.9g}", p * 1e3);
            total_W += p;
            any_power = true;
        }
    }
    if (any_power) line += fmt::format(",{:.9g}", total_W * 1e3);
    markers_.add_row(row);
    file_.write(line.append(",").append(markers_.current()).append("\n"));
    ++samples_;
}

void TidyCsvWriter::finish() { file_.commit(); }

TidyCsvReader::TidyCsvReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw TraceError(path + ": cannot open");
    std::vector<std::string> head;
    if (!read_line(head) || head.empty() || head[0] != "time_s")
        fail("not a tidy CSV: the first line must start with time_s");
    for (size_t c = 1; c < head.size(); ++c) {
        const std::string& name = head[c];
        int channel = -1;
        bool derived =
            name == "layer" || name == "total_power_mW" || name.starts_with("fc_") || name.starts_with("cl_");
        if (name == "layer") layer_column_ = (int)c;
        if (!derived) {
            Channel ch{name, Unit::Unitless, 0};
            for (const UnitName& n : kUnitNames)
                if (ends_with(name, n.suffix)) {
                    ch = {name.substr(0, name.size() - std::string_view(n.suffix).size()), n.unit, 0};
                    break;
                }
            if (ch.unit == Unit::Unitless) {
                if (name.starts_with("DI")) ch.unit = Unit::Binary;
                if (ends_with(name, "_valid")) ch.unit = Unit::RangeValid;
            }
            ch.scale = default_scale(ch.name, ch.unit);
            channel = (int)info_.channels.size();
            info_.channels.push_back(ch);
        }
        column_channel_.push_back(channel);
    }
    if (info_.channels.empty()) fail("no channel columns");
    for (Channel& ch : info_.channels) {
        int valid = info_.find(ch.name + "_valid");
        if (ch.unit == Unit::Ampere && valid >= 0 && info_.channels[valid].unit == Unit::RangeValid)
            ch.link = (uint16_t)valid;
    }
    for (size_t k = 1; k < info_.channels.size(); ++k)
        if (info_.channels[k].binary() && !info_.channels[k - 1].binary())
            fail("binary column " + info_.channels[k].name + " after an analog column");
    // The rate from the first time step, at the logger's real sample spacing.
    std::vector<std::string> first, second;
    if (read_line(first)) lookahead_.push_back({line_, first});
    if (read_line(second)) lookahead_.push_back({line_, second});
    info_.sample_rate_Hz = 1000;
    if (lookahead_.size() == 2) {
        auto t0 = parse_scaled(first[0], -12), t1 = parse_scaled(second[0], -12);
        if (!t0 || !t1 || *t1 <= *t0) fail("time_s must increase");
        info_.sample_rate_Hz = (uint32_t)((1003520000000ull + (*t1 - *t0) / 2) / (uint64_t)(*t1 - *t0));
    }
    info_.block_size = info_.sample_rate_Hz;
}

void TidyCsvReader::fail(const std::string& what) const {
    throw TraceError(fmt::format("{}: line {}: {}", path_, row_line_ ? row_line_ : line_, what));
}

bool TidyCsvReader::read_line(std::vector<std::string>& fields) {
    std::string line;
    if (!std::getline(in_, line)) return false;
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
    row.assign(info_.channels.size(), 0);
    for (size_t c = 1; c < fields.size(); ++c) {
        int k = column_channel_[c - 1];
        if ((int)c == layer_column_) {
            const std::string& name = fields[c];
            bool open = !markers_.empty() && markers_.back().end_sample == 0;
            if (open && markers_.back().name != name) markers_.back().end_sample = sample_, open = false;
            if (!open && !name.empty()) markers_.push_back({name, sample_, 0});
        }
        if (k < 0) continue;
        const Channel& ch = info_.channels[k];
        const UnitName* n = unit_name(ch.unit);
        auto v = parse_scaled(fields[c], ch.scale - (n ? n->shift : 0));
        if (!v)
            fail(fmt::format("column {}: '{}' is not a number with at most {} decimals", c + 1, fields[c],
                             -(ch.scale - (n ? n->shift : 0))));
        row[k] = *v;
    }
    ++sample_;
    return true;
}

} // namespace gap8::trace
