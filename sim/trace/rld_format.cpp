// RocketLogger format facts: units, sizes, timestamps, writer checks, standard channels.
#include "sim/trace/rld_format.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

namespace gap8::trace {

bool is_known_unit(uint32_t code) { return code <= 10 || code == 0xFFFFFFFF; }

namespace {
constexpr int32_t kScales[] = {-12, -11, -9, -8, -6, -3, 0, 3, 6, 9, 12};
} // namespace

bool is_known_scale(int32_t scale) {
    for (int32_t s : kScales)
        if (s == scale) return true;
    return false;
}

const char* known_scales_text() { return "-12, -11, -9, -8, -6, -3, 0, 3, 6, 9, 12"; }

const char* unit_description(Unit unit) {
    switch (unit) {
    case Unit::Unitless: return "unit-less";
    case Unit::Volt: return "voltage";
    case Unit::Ampere: return "current";
    case Unit::Binary: return "binary";
    case Unit::RangeValid: return "data valid (binary)";
    case Unit::Lux: return "illuminance";
    case Unit::DegC: return "temperature";
    case Unit::Integer: return "integer";
    case Unit::Percent: return "percent";
    case Unit::Pascal: return "pressure";
    case Unit::Second: return "time delta";
    case Unit::Undefined: return "undefined";
    }
    return "undefined";
}

const char* unit_symbol(Unit unit) {
    switch (unit) {
    case Unit::Volt: return "V";
    case Unit::Ampere: return "A";
    case Unit::Second: return "s";
    case Unit::Lux: return "lx";
    case Unit::DegC: return "C";
    case Unit::Percent: return "%";
    case Unit::Pascal: return "Pa";
    default: return "";
    }
}

std::string csv_label(const Channel& channel) {
    const char* suffix = channel.unit == Unit::Volt     ? "V]"
                         : channel.unit == Unit::Ampere ? "A]"
                         : channel.unit == Unit::Second ? "s]"
                                                        : nullptr;
    if (!suffix) return channel.name;
    const char* prefix = "";
    switch (channel.scale) {
    case -3: prefix = "m"; break;
    case -6: prefix = "u"; break;
    case -8: prefix = "10n"; break;
    case -9: prefix = "n"; break;
    case -11: prefix = "10p"; break;
    default: break;
    }
    return channel.name + " [" + prefix + suffix;
}

size_t row_bytes(const TraceInfo& info) {
    size_t nb = info.binary_count();
    return 4 * ((nb + 31) / 32) + 4 * (info.channels.size() - nb);
}

size_t block_bytes(const TraceInfo& info) { return kBlockTimestampBytes + info.block_size * row_bytes(info); }

size_t comment_field_bytes(const std::string& comment) { return (comment.size() + 1 + 3) / 4 * 4; }

size_t header_bytes(const TraceInfo& info) {
    return kLeadInBytes + comment_field_bytes(info.comment) + kChannelEntryBytes * info.channels.size();
}

BlockTime block_time(const TraceInfo& info, uint64_t index) {
    // One sample lasts sample_period_ps(); the offset in ns is exact for the supported rates.
    unsigned __int128 offset_ps = (unsigned __int128)index * info.block_size * info.sample_period_ps();
    auto offset_ns = (int64_t)(offset_ps / 1000);
    BlockTime t;
    int64_t real_ns = info.start_nsec + offset_ns % 1000000000;
    t.realtime_sec = info.start_sec + offset_ns / 1000000000 + real_ns / 1000000000;
    t.realtime_nsec = real_ns % 1000000000;
    t.monotonic_sec = offset_ns / 1000000000;
    t.monotonic_nsec = offset_ns % 1000000000;
    return t;
}

uint32_t writable_block_size(const TraceInfo& info) {
    if (info.block_size >= 1 && info.block_size <= kMaxWriterBlockSize) return info.block_size;
    return std::clamp<uint32_t>(info.sample_rate_Hz, 1, kMaxWriterBlockSize);
}

void check_writable(const TraceInfo& info, const std::string& path) {
    auto fail = [&](const std::string& what) { throw TraceError(path + ": cannot write: " + what); };
    if (info.file_version != 3 && info.file_version != 4)
        fail(fmt::format("file version {} (the writer writes 3 or 4)", info.file_version));
    if (info.sample_rate_Hz == 0 || info.sample_rate_Hz > 64000)
        fail(fmt::format("sample rate {} Sps (1 ... 64000)", info.sample_rate_Hz));
    if (info.block_size == 0 || info.block_size > kMaxWriterBlockSize)
        fail(
            fmt::format("block size {} samples (1 ... {}: the logger's blocks are sample_rate / update_rate)",
                        info.block_size, kMaxWriterBlockSize));
    if (info.channels.empty()) fail("no channels");
    for (char c : info.comment)
        if (c < 0x20 || c > 0x7E) fail("the comment must be printable ASCII");
    if (header_bytes(info) > 0xFFFF) fail("header longer than 65535 bytes (comment too long?)");
    std::set<std::string> names;
    bool seen_analog = false;
    for (size_t i = 0; i < info.channels.size(); ++i) {
        const Channel& ch = info.channels[i];
        std::string where = fmt::format("channel {} '{}': ", i, ch.name);
        if (ch.name.empty() || ch.name.size() > 15) fail(where + "name must have 1 to 15 characters");
        for (char c : ch.name)
            if (c <= 0x20 || c > 0x7E) fail(where + "name must be printable ASCII without spaces");
        if (ch.name == "bin") fail(where + "'bin' is reserved by the Python reader");
        if (!names.insert(ch.name).second) fail(where + "duplicate name");
        if (!is_known_unit((uint32_t)ch.unit) || (ch.unit == Unit::Second && info.file_version < 4))
            fail(where +
                 fmt::format("unit {} is not defined in version {}", (uint32_t)ch.unit, info.file_version));
        if (!is_known_scale(ch.scale))
            fail(where +
                 fmt::format("scale {} is not one the format defines ({})", ch.scale, known_scales_text()));
        if (ch.binary()) {
            if (seen_analog) fail(where + "binary channels must come before all analog channels");
            if (ch.scale != 0 || ch.link != kNoLink) fail(where + "a binary channel has scale 0 and no link");
        } else {
            seen_analog = true;
        }
        if (ch.link != kNoLink &&
            (ch.link >= info.channels.size() || info.channels[ch.link].unit != Unit::RangeValid))
            fail(where + fmt::format("valid link {} is not a range-valid channel", ch.link));
    }
}

std::vector<Channel> sim_channels(uint16_t file_version) {
    std::vector<Channel> ch;
    for (int i = 1; i <= 6; ++i)
        ch.push_back({fmt::format("DI{}", i), Unit::Binary, 0});
    ch.push_back({"I1L_valid", Unit::RangeValid, 0});
    ch.push_back({"I2L_valid", Unit::RangeValid, 0});
    Channel v1{"V1", Unit::Volt, -8}, v2{"V2", Unit::Volt, -8};
    Channel i1l{"I1L", Unit::Ampere, -11, 6}, i1h{"I1H", Unit::Ampere, -9};
    Channel i2l{"I2L", Unit::Ampere, -11, 7}, i2h{"I2H", Unit::Ampere, -9};
    if (file_version >= 4)
        ch.insert(ch.end(), {v1, v2, i1l, i1h, i2l, i2h});
    else
        ch.insert(ch.end(), {i1h, i1l, v1, v2, i2h, i2l});
    return ch;
}

int TraceInfo::find(std::string_view name) const {
    for (size_t i = 0; i < channels.size(); ++i)
        if (channels[i].name == name) return (int)i;
    return -1;
}

size_t TraceInfo::binary_count() const {
    size_t n = 0;
    for (const Channel& c : channels)
        n += c.binary();
    return n;
}

uint64_t TraceInfo::sample_period_ps() const {
    // 1 / (rate × (100e6/49) / 2.048e6) s = 1.00352 / rate s.
    return sample_rate_Hz ? 1003520000000ull / sample_rate_Hz : 0;
}

Trace read_all(RowSource& source) {
    Trace t;
    t.info = source.info();
    std::vector<int64_t> row;
    while (source.next_row(row))
        t.values.insert(t.values.end(), row.begin(), row.end());
    return t;
}

} // namespace gap8::trace
