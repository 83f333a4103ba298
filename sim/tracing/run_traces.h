#pragma once
// The trace files of one simulated run (`gap8sim run --trace-dir DIR`): the PowerSeries as a Trace in the
// logger's channel set, written as power.rld, power.csv, power_tidy.csv, power.svg, plus report.json.
// Columns, channels and the comment convention: traces/README.md, "The run's trace files".
#include <string>

#include "sim/trace/run_comment.h"
#include "sim/trace/staged_files.h"
#include "sim/tracing/power_series.h"

namespace gap8::trace {

/// The block size the run's files use: rate / update rate at the logger's fastest update rate (10 Hz) that
/// divides the rate, so a block is at most 0.1 s of samples (rocketlogger.md §3: block_size = rate / update
/// rate, update 1, 2, 5 or 10 Hz); a run of fewer `samples` than that is one block of exactly its samples
/// (the format allows any block size), so that a short run's file is not mostly padding.
uint32_t run_block_size(uint32_t sample_rate_Hz, uint64_t samples);

/// "FC 50 MHz 1.00 V, cluster 100 MHz 1.00 V": the operating point as the comment and the title give it.
std::string operating_point_text(const PowerSeries& series);

/// `s` as printable ASCII for the comment: "γ" becomes "gamma", other non-ASCII bytes '?', and the
/// comment's separators (';', and ',' when `in_list`) become '_' so that the fields parse back.
std::string comment_text(const std::string& s, bool in_list = false);

/// The series as a trace in sim_channels(4), one row per window: V1/V2 the supplies (10 nV steps), the
/// currents I = E / (V1 or V2 as stored x spacing) through encode_current() (low range flagged invalid
/// from 2 mA), DI1/DI2 from the series, DI3..DI6 = 0, markers = series.layers, comment
/// "gap8sim run; LABEL; OPERATING POINT; run_samples=N; layers=a,b,...;markers=toggle" (N = the series'
/// windows: the files pad the last block after them), start time and MAC fixed as synthetic_trace's
/// (deterministic), block size run_block_size(). Throws TraceError on a series that is
/// empty, has vectors of different lengths, a non-finite or out-of-range energy (naming the window).
Trace power_series_trace(const PowerSeries& series);

/// Appends rows up to a whole number of blocks (the format stores full blocks only): zero current (the
/// run has ended; the files' energy stays the run's), the supplies and DI levels of the last row.
void pad_to_full_blocks(Trace& trace);

/// Writes DIR/power.rld (v4), power.csv (the logger's layout), power_tidy.csv, power.svg (titled `title`,
/// or the label when empty, with the operating point under it) and report.json (`report_json` as given),
/// each whole under a staged name (StagedFiles), and returns the set for publish(), which renames the
/// five at once. Creates DIR (and its parents) if needed. The three trace files hold the same rows: the
/// series, padded by pad_to_full_blocks(); the SVG shows the series' samples only. Throws TraceError
/// naming the directory or file and the reason; what was staged is removed then, and DIR keeps what it
/// held (an older set stays whole).
StagedFiles stage_run_traces(const std::string& dir, const PowerSeries& series,
                             const std::string& report_json, const std::string& title);

/// stage_run_traces() then publish(): DIR holds the whole set or, after an error, none of this run's files.
void write_run_traces(const std::string& dir, const PowerSeries& series, const std::string& report_json,
                      const std::string& title);

} // namespace gap8::trace
