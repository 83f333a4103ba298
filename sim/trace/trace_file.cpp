#include "sim/trace/trace_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sim/trace/logger_csv_reader.h"
#include "sim/trace/logger_csv_writer.h"
#include "sim/trace/power_channels.h"
#include "sim/trace/rld_reader.h"
#include "sim/trace/rld_writer.h"
#include "sim/trace/tidy_csv.h"
#include "sim/trace/tidy_csv_reader.h"

namespace gap8::trace {

const char* format_name(FileFormat f) {
    switch (f) {
    case FileFormat::Rld: return "rld";
    case FileFormat::TidyCsv: return "tidy-csv";
    case FileFormat::LoggerCsv: return "logger-csv";
    }
    return "?";
}

FileFormat output_format(const std::string& path, const std::string& name) {
    if (name == "rld") return FileFormat::Rld;
    if (name == "tidy-csv" || name == "csv") return FileFormat::TidyCsv;
    if (name == "logger-csv") return FileFormat::LoggerCsv;
    if (!name.empty()) throw TraceError("--to " + name + ": unknown format (rld, tidy-csv, logger-csv)");
    if (path.ends_with(".rld")) return FileFormat::Rld;
    if (path.ends_with(".csv")) return FileFormat::TidyCsv;
    throw TraceError(path + ": cannot tell the format from the extension (.rld, .csv); use --to");
}

FileFormat input_format(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw TraceError(path + ": cannot open: " + std::strerror(errno));
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw TraceError(path + ": cannot open: it is a directory");
    char start[32] = {};
    in.read(start, sizeof start - 1);
    std::string head(start, (size_t)in.gcount());
    if (head.starts_with("%RLD") || head.starts_with("BLR%")) return FileFormat::Rld;
    if (head.starts_with("\xEF\xBB\xBF")) head.erase(0, 3); // a byte-order mark (a spreadsheet's save)
    if (head.starts_with("RocketLogger CSV File")) return FileFormat::LoggerCsv;
    if (head.starts_with("time_s")) return FileFormat::TidyCsv;
    if (path.ends_with(".rld")) return FileFormat::Rld; // the reader reports the bad magic
    throw TraceError(
        path +
        ": neither an .rld file (magic %RLD), a RocketLogger CSV (first line \"RocketLogger CSV File\") "
        "nor a tidy CSV (header time_s,...)");
}

std::unique_ptr<RowSource> open_trace(const std::string& path) {
    switch (input_format(path)) {
    case FileFormat::Rld: return std::make_unique<RldReader>(path);
    case FileFormat::LoggerCsv: return std::make_unique<LoggerCsvReader>(path);
    case FileFormat::TidyCsv: return std::make_unique<TidyCsvReader>(path);
    }
    throw TraceError(path + ": unknown format");
}

Trace load_trace(const std::string& path) {
    std::unique_ptr<RowSource> source = open_trace(path);
    Trace t = read_all(*source);
    // Only the markers the file itself carries (a tidy CSV's layer column): DI1's depend on the convention,
    // which markers_of() reads from the comment or is given.
    t.markers = source->file_markers();
    return t;
}

std::unique_ptr<RowSink> create_trace(const std::string& path, FileFormat format, const TraceInfo& info) {
    switch (format) {
    case FileFormat::Rld: return std::make_unique<RldWriter>(path, info);
    case FileFormat::TidyCsv: return std::make_unique<TidyCsvWriter>(path, info);
    case FileFormat::LoggerCsv: return std::make_unique<LoggerCsvWriter>(path, info);
    }
    throw TraceError(path + ": unknown format");
}

} // namespace gap8::trace

namespace gap8::trace {
bool looks_like_rld(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char m[4] = {};
    in.read(m, 4);
    std::string s(m, (size_t)in.gcount());
    return s == "%RLD" || s == "BLR%";
}
} // namespace gap8::trace
