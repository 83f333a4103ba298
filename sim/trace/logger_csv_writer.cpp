#include "sim/trace/logger_csv_writer.h"

#include <ctime>

#include <fmt/format.h>

#include "sim/trace/rld_format.h"

namespace gap8::trace {

LoggerCsvWriter::LoggerCsvWriter(std::string path, TraceInfo info)
    : file_(std::move(path)), info_(std::move(info)) {
    check_writable(info_, file_.path());
    std::time_t t = (std::time_t)info_.start_sec;
    std::tm tm{};
    gmtime_r(&t, &tm);
    char when[64];
    std::strftime(when, sizeof when, "%a %b %e %H:%M:%S %Y", &tm); // ctime() layout, UTC
    const auto& m = info_.mac;
    std::string head = fmt::format("RocketLogger CSV File\nFile Version,{}\nBlock Size,{}\n",
                                   info_.file_version, info_.block_size);
    counts_at_ = (long)head.size();
    head += fmt::format("Block Count,{:<20}\nSample Count,{:<20}\n", 0, 0);
    head += fmt::format("Sample Rate,{}\nMAC Address,{:02x}:{:02x}:{:02x}:{:02x}:{:02x}:{:02x}\n",
                        info_.sample_rate_Hz, m[0], m[1], m[2], m[3], m[4], m[5]);
    head += fmt::format("Start Time,{}\nComment,{}\n\n", when, info_.comment);
    for (const Channel& ch : info_.channels)
        head.append(",").append(csv_label(ch));
    file_.write(head + "\n");
}

void LoggerCsvWriter::add_row(std::span<const int64_t> row) {
    if (row.size() != info_.channels.size())
        throw TraceError(fmt::format("{}: sample has {} values for {} channels", file_.path(), row.size(),
                                     info_.channels.size()));
    std::string line;
    if (samples_ % info_.block_size == 0) {
        BlockTime t = block_time(info_, samples_ / info_.block_size);
        line = fmt::format("{}.{:09}", t.realtime_sec, t.realtime_nsec);
    }
    for (int64_t v : row)
        line += fmt::format(",{}", v);
    file_.write(line + "\n");
    ++samples_;
}

void LoggerCsvWriter::finish() {
    uint64_t blocks = (samples_ + info_.block_size - 1) / info_.block_size;
    std::string counts = fmt::format("Block Count,{:<20}\nSample Count,{:<20}\n", blocks, samples_);
    file_.seek(counts_at_);
    file_.write(counts);
    file_.commit();
}

} // namespace gap8::trace
