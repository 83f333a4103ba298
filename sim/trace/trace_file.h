#pragma once
// Opening and creating trace files by format: .rld, tidy .csv, the logger's .csv.
#include <memory>
#include <string>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

enum class FileFormat { Rld, TidyCsv, LoggerCsv };

/// "rld", "tidy-csv", "logger-csv".
const char* format_name(FileFormat f);
/// From a --to value, or from the extension when `name` is empty (.rld, .csv = tidy).
FileFormat output_format(const std::string& path, const std::string& name);

/// The format of an existing file, from its first bytes: an .rld (its magic, whatever the name), a logger
/// CSV (first line "RocketLogger CSV File", as gap8sim and the RocketLogger in CSV mode write it) or a tidy
/// CSV (header time_s,...); anything else is a TraceError.
FileFormat input_format(const std::string& path);
/// Opens a trace for reading, in the format input_format() finds.
std::unique_ptr<RowSource> open_trace(const std::string& path);
/// The whole trace in memory, with the markers the file carries (a tidy CSV's layer column); for the others
/// markers_of() reads DI1.
Trace load_trace(const std::string& path);
/// A writer for `format`; `info` must suit it (an .rld needs version 3 or 4).
std::unique_ptr<RowSink> create_trace(const std::string& path, FileFormat format, const TraceInfo& info);

} // namespace gap8::trace

namespace gap8::trace {
/// True when the file starts with an RLD magic (either version's).
bool looks_like_rld(const std::string& path);
} // namespace gap8::trace
