// Tidy CSV writer: exact decimals for the raw channels, %.9g for the derived ones.
#include "sim/trace/tidy_csv.h"

#include <fmt/format.h>

#include "sim/trace/decimal.h"

namespace gap8::trace {

namespace {

constexpr TidyUnit kUnitNames[] = {
    {Unit::Volt, "_V", 0},    {Unit::Ampere, "_mA", -3},  {Unit::Second, "_s", 0}, {Unit::Lux, "_lx", 0},
    {Unit::DegC, "_degC", 0}, {Unit::Percent, "_pct", 0}, {Unit::Pascal, "_Pa", 0}};

} // namespace

std::span<const TidyUnit> tidy_units() { return kUnitNames; }

const TidyUnit* tidy_unit(Unit u) {
    for (const TidyUnit& n : kUnitNames)
        if (n.unit == u) return &n;
    return nullptr;
}

int tidy_exponent(const Channel& ch) {
    const TidyUnit* n = tidy_unit(ch.unit);
    return ch.scale - (n ? n->shift : 0);
}

std::string tidy_column(const Channel& ch) {
    const TidyUnit* n = tidy_unit(ch.unit);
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
    unsigned __int128 time_ps = (unsigned __int128)samples_ * info_.sample_period_ps();
    if (time_ps > INT64_MAX) // the reader's limit too: time_s in 64-bit picoseconds
        throw TraceError(fmt::format("{}: sample {}: time_s beyond {} s", file_.path(), samples_,
                                     format_scaled(INT64_MAX, -12)));
    std::string line = format_scaled((int64_t)time_ps, -12);
    for (size_t k = 0; k < row.size(); ++k)
        line.append(",").append(format_scaled(row[k], tidy_exponent(info_.channels[k])));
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

} // namespace gap8::trace
