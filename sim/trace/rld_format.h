#pragma once
// RocketLogger file-format facts shared by the readers and writers (rocketlogger.md §1, §2).
#include <optional>
#include <string>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

inline constexpr uint32_t kRldMagic = 0x444C5225;    ///< "%RLD"
inline constexpr uint32_t kRldOldMagic = 0x25524C42; ///< version 1 "BLR%"
inline constexpr size_t kLeadInBytes = 56;
inline constexpr size_t kChannelEntryBytes = 28;
inline constexpr size_t kBlockTimestampBytes = 32;
inline constexpr size_t kChannelNameBytes = 16;

/// True for the unit codes of §1.4 (version 3 has no Second).
bool is_known_unit(uint32_t code);
/// True for the power-of-ten scales rl_file.h defines (§1.4: PICO -12 ... TERA 12; binary channels 0).
bool is_known_scale(int32_t scale);
/// "-12, -11, -9, -8, -6, -3, 0, 3, 6, 9, 12" for messages.
const char* known_scales_text();
/// The Python reader's description ("voltage", "current", ...).
const char* unit_description(Unit unit);
/// The SI symbol ("V", "A", "s", ...), empty for units without one.
const char* unit_symbol(Unit unit);
/// The logger CSV column label: "V1 [10nV]", "I1L [10pA]", "DI1".
std::string csv_label(const Channel& channel);

/// Bytes of one data row: the packed binary words, then the analog values (int32 each).
size_t row_bytes(const TraceInfo& info);
size_t block_bytes(const TraceInfo& info);
/// Bytes of the comment field: text + NUL, rounded up to a multiple of 4.
size_t comment_field_bytes(const std::string& comment);
size_t header_bytes(const TraceInfo& info);

/// The block timestamps the logger writes: the time of the block's first sample.
struct BlockTime {
    int64_t realtime_sec = 0, realtime_nsec = 0;
    int64_t monotonic_sec = 0, monotonic_nsec = 0;
};
/// Timestamps of block `index`: start time + index × block duration at the real ADC rate (§6.6).
BlockTime block_time(const TraceInfo& info, uint64_t index);

/// The largest block a writer writes, in samples: the logger's block is sample_rate / update_rate samples
/// (rocketlogger.md §1.7, §3: update rates 1, 2, 5, 10 Hz), at most 64000 (64 kSps at 1 Hz). A reader
/// accepts up to 2^32 - 1 (a header-only file can claim that), which a writer is not to copy: padding one
/// sample to such a block would write 2^32 - 1 rows.
inline constexpr uint32_t kMaxWriterBlockSize = 64000;

/// The block size for writing a trace read with `info`: its own if a writer writes it (1 ...
/// kMaxWriterBlockSize), else the logger's at its 1 Hz update rate: the sample rate (clamped to 1 ... 64000).
uint32_t writable_block_size(const TraceInfo& info);

/// Checks what a writer must guarantee (§6): binary first, known units, unique short ASCII names,
/// links to RangeValid channels, ASCII comment, header length fits, a block of 1 ... kMaxWriterBlockSize
/// samples. Throws TraceError naming `path`.
void check_writable(const TraceInfo& info, const std::string& path);

/// The channel set the simulation writes: DI1–DI6 (layer markers on DI1), I1L_valid, I2L_valid,
/// then V1, V2, I1L, I1H, I2L, I2H in the logger's order for `file_version` (4: V first; 3: 1.x order).
std::vector<Channel> sim_channels(uint16_t file_version = 4);

/// Low-range current limit in A: beyond it the logger flags I*L invalid (observed saturation, §3).
inline constexpr double kLowRangeLimit_A = 2.0e-3;

} // namespace gap8::trace
