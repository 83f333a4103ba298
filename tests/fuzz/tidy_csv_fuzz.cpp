// libFuzzer target: the tidy-CSV reader must turn any input into rows or a TraceError, never a crash,
// a sanitizer report or a hang; what it accepts must keep the reader's promises (rows of the channel
// count, binary 0/1, analog values the logger's int32, a rate the RocketLogger formats hold, exact decimals).
#include <cstdlib>
#include <sstream>

#include "sim/trace/decimal.h"
#include "sim/trace/tidy_csv.h"
#include "sim/trace/tidy_csv_reader.h"

namespace {
void check(bool ok) {
    if (!ok) std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace gap8::trace;
    try {
        TidyCsvReader reader(std::make_unique<std::istringstream>(std::string((const char*)data, size)),
                             "fuzz.csv");
        const TraceInfo& info = reader.info();
        check(!info.channels.empty());
        check(info.sample_rate_Hz >= TidyCsvReader::kMinRate_Sps &&
              info.sample_rate_Hz <= TidyCsvReader::kMaxRate_Sps);
        check(info.block_size == info.sample_rate_Hz);
        size_t nb = info.binary_count();
        for (size_t k = 0; k < info.channels.size(); ++k)
            check(info.channels[k].binary() == (k < nb)); // binary columns first
        std::vector<int64_t> row;
        uint64_t rows = 0;
        while (reader.next_row(row)) {
            check(row.size() == info.channels.size());
            for (size_t k = 0; k < row.size(); ++k) {
                if (k < nb) {
                    check(row[k] == 0 || row[k] == 1);
                } else {
                    check(row[k] >= INT32_MIN && row[k] <= INT32_MAX);
                    int e = tidy_exponent(info.channels[k]);
                    check(parse_scaled(format_scaled(row[k], e), e) ==
                          row[k]); // the writer's text reads back
                }
            }
            ++rows;
        }
        uint64_t end = 0;
        for (const Marker& m : reader.file_markers()) {
            check(m.first_sample >= end && m.first_sample < m.end_sample && m.end_sample <= rows);
            end = m.end_sample;
        }
    } catch (const TraceError&) {
        // the expected outcome for most inputs
    }
    return 0;
}
