#pragma once
// The power-trace model: a uniformly sampled series of named channels, as a RocketLogger records it.
// Values are raw integers in each channel's unit and power-of-ten scale (SI value = raw × 10^scale),
// so that every file format round-trips bit for bit; binary channels hold 0 or 1.
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gap8::trace {

/// RocketLogger unit codes (rocketlogger.md §1.4); no other value may appear in a file.
enum class Unit : uint32_t {
    Unitless = 0,
    Volt = 1,
    Ampere = 2,
    Binary = 3,
    RangeValid = 4,
    Lux = 5,
    DegC = 6,
    Integer = 7,
    Percent = 8,
    Pascal = 9,
    Second = 10,
    Undefined = 0xFFFFFFFF,
};

inline constexpr uint16_t kNoLink = 0xFFFF;

/// One channel of the table: binary channels (Binary, RangeValid) come before all analog ones.
struct Channel {
    std::string name; ///< at most 15 ASCII characters, unique in the table
    Unit unit = Unit::Unitless;
    int32_t scale = 0;       ///< SI value = raw × 10^scale
    uint16_t link = kNoLink; ///< 0-based table index of the RangeValid channel that flags this one
    bool binary() const { return unit == Unit::Binary || unit == Unit::RangeValid; }
};

/// A named interval of samples [first_sample, end_sample), e.g. one CNN layer.
struct Marker {
    std::string name;
    uint64_t first_sample = 0;
    uint64_t end_sample = 0;
};

/// Everything about a trace except its samples.
struct TraceInfo {
    uint16_t file_version = 4;
    uint32_t sample_rate_Hz = 1000; ///< nominal rate, as the logger states it
    uint32_t block_size = 1000;     ///< samples per RLD data block (sample_rate / update_rate)
    std::string comment;
    std::array<uint8_t, 6> mac{};
    int64_t start_sec = 0; ///< UNIX time of the first sample
    int64_t start_nsec = 0;
    std::vector<Channel> channels;

    /// Index of the channel called `name`, or -1.
    int find(std::string_view name) const;
    size_t binary_count() const;
    /// Real spacing of the samples in ps: the logger's ADC runs 0.996492× slower than nominal
    /// (rocketlogger.md §1.7), so 1 kSps means 1.00352 ms; exact for every supported rate.
    uint64_t sample_period_ps() const;
    double sample_period_s() const { return sample_period_ps() * 1e-12; }
};

/// A trace held in memory (reading files, tests); writers stream rows instead.
struct Trace {
    TraceInfo info;
    std::vector<int64_t> values; ///< row-major: rows() × info.channels.size()
    std::vector<Marker> markers;
    size_t rows() const { return info.channels.empty() ? 0 : values.size() / info.channels.size(); }
    std::span<const int64_t> row(size_t i) const {
        return {values.data() + i * info.channels.size(), info.channels.size()};
    }
};

/// A file that is not what it claims to be, or cannot be written: names the file and the rule.
class TraceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Where rows come from (a file reader); rows have one value per channel of info().
class RowSource {
  public:
    virtual ~RowSource() = default;
    virtual const TraceInfo& info() const = 0;
    /// Fills `row` with the next sample; false at the end.
    virtual bool next_row(std::vector<int64_t>& row) = 0;
    /// Named intervals the file itself carries (a tidy CSV's layer column), known after the last row.
    virtual std::vector<Marker> file_markers() const { return {}; }
    /// How often the file's own markers have opened or closed one so far (a tidy CSV's layer column changes
    /// at the row where a layer starts or ends); 0 for a file without markers of its own.
    virtual uint64_t file_marker_changes() const { return 0; }
};

/// Where rows go (a file writer). finish() makes the file whole; without it there is no file.
class RowSink {
  public:
    virtual ~RowSink() = default;
    virtual void add_row(std::span<const int64_t> row) = 0;
    virtual void finish() = 0;
};

/// Reads every row of `source` into memory.
Trace read_all(RowSource& source);

} // namespace gap8::trace
