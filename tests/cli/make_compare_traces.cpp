// Writes the traces tests/cli/trace_compare.sh compares (tests/support/run_like_trace.h): DIR/sim.rld (a
// run-like trace, 64 kSps, 9 layers, the toggle convention), DIR/meas.csv (the same 3.7 ms later, x 1.08,
// 1 % noise, DI1 edge 4 dropped, 10 kSps tidy CSV), DIR/meas_nodi1.rld (as meas.csv at 1 kSps, without DI1
// and DI2), DIR/sim_fc.rld (sim.rld with the FC domain only), DIR/meas_cl.csv (meas.csv with the cluster
// only). Usage: make_compare_traces DIR
//
// DIR/meas_level_logger.csv: as meas.csv without the dropped edge, four frames, DI1 high during each layer
// (the level convention, 0.2 ms low between layers), in the logger's CSV layout.
//
// make_compare_traces --from SIM.rld OUT.csv SAMPLES GAIN NOISE EDGE: a "measured" trace made from a real
// simulated run's trace: SAMPLES idle samples first (a copy of the first sample, DI low: a time offset),
// every current x GAIN x (1 + NOISE x a deterministic uniform -1..1), DI1 edge EDGE (0-based) dropped (DI1
// inverted from it on), no comment (a measurement has no layer names), as a tidy CSV. DI1 and DI2 are what a
// logger samples, the level at the sample's time: a run's files hold each level at its window's end, so
// sample k of the measurement has the level of the run's sample k - 1.
#include <cstdint>
#include <cstdlib>
#include <iostream>

#include "sim/trace/power_channels.h"
#include "sim/trace/synthetic_trace.h"

#include "sim/trace/trace_file.h"
#include "tests/support/run_like_trace.h"

using namespace gap8;

namespace {

/// Writes `t` in the format of `path`'s extension, with the logger's smallest blocks (a 10 Hz update: the
/// .rld's last block is padded with copies of the last sample, as the logger's files are).
void write(trace::Trace t, const std::string& path) {
    t.info.block_size = t.info.sample_rate_Hz / 10;
    trace::FileFormat f =
        path.ends_with("_logger.csv") ? trace::FileFormat::LoggerCsv : trace::output_format(path, "");
    auto sink = trace::create_trace(path, f, t.info);
    for (size_t r = 0; r < t.rows(); ++r)
        sink->add_row(t.row(r));
    sink->finish();
}

/// Renames domain `from`'s channels (V<n>, I<n>...) to domain 3, which no one compares.
trace::Trace without_domain(trace::Trace t, char from) {
    for (trace::Channel& ch : t.info.channels)
        if (ch.name.size() >= 2 && ch.name[1] == from && (ch.name[0] == 'V' || ch.name[0] == 'I'))
            ch.name[1] = '3';
    return t;
}

} // namespace

/// The --from mode (see the header).
int perturb(const std::string& in, const std::string& out, uint64_t idle, double gain, double noise,
            int edge) {
    trace::Trace t = trace::load_trace(in);
    const trace::TraceInfo& info = t.info;
    const size_t width = info.channels.size();
    trace::Trace m;
    m.info = info;
    m.info.comment = "";
    const int di1 = info.find("DI1"), di2 = info.find("DI2");
    std::vector<int64_t> first(t.row(0).begin(), t.row(0).end());
    first[size_t(di1)] = first[size_t(di2)] = 0;
    for (uint64_t k = 0; k < idle; ++k)
        m.values.insert(m.values.end(), first.begin(), first.end());
    uint64_t state = 12345;
    int edges = 0;
    bool invert = false;
    int64_t prev_di1 = 0;
    const std::vector<trace::Domain> domains = trace::find_domains(info);
    for (size_t r = 0; r < t.rows(); ++r) {
        std::vector<int64_t> row(t.row(r).begin(), t.row(r).end());
        row[size_t(di1)] = r > 0 ? t.row(r - 1)[size_t(di1)] : 0;
        row[size_t(di2)] = r > 0 ? t.row(r - 1)[size_t(di2)] : 0;
        if (r > 0 && row[size_t(di1)] != prev_di1 && edges++ == edge) invert = true;
        prev_di1 = row[size_t(di1)];
        if (invert) row[size_t(di1)] ^= 1;
        for (const trace::Domain& d : domains) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            const double u = double(state >> 11) / double(1ull << 53) * 2 - 1;
            const double i = trace::current_A(info, d, t.row(r)) * gain * (1 + noise * u);
            int64_t low = 0, high = 0, valid = 0;
            trace::encode_current(i, low, high, valid);
            if (d.low >= 0) row[size_t(d.low)] = low;
            if (d.high >= 0) row[size_t(d.high)] = high;
            if (d.valid >= 0) row[size_t(d.valid)] = valid;
        }
        m.values.insert(m.values.end(), row.begin(), row.end());
    }
    (void)width;
    write(m, out);
    return 0;
}

int main(int argc, char** argv) {
    if (argc == 8 && std::string(argv[1]) == "--from")
        return perturb(argv[2], argv[3], std::strtoull(argv[4], nullptr, 10), std::atof(argv[5]),
                       std::atof(argv[6]), std::atoi(argv[7]));
    if (argc != 2) {
        std::cerr << "usage: make_compare_traces DIR\n";
        return 2;
    }
    std::string dir = argv[1];
    test::RunLikeSpec sim;
    test::RunLikeSpec meas = sim;
    meas.rate_Hz = 10000;
    meas.offset_ms = 3.7;
    meas.gain = 1.08;
    meas.noise = 0.01;
    meas.comment = false;
    meas.tail_ms = 5;
    meas.drop_edges = {4};
    test::RunLikeSpec nodi1 = meas;
    nodi1.rate_Hz = 1000;
    nodi1.layer_pad = nodi1.frame_pad = false;
    nodi1.drop_edges.clear();
    trace::Trace s = test::run_like_trace(sim), m = test::run_like_trace(meas);
    write(s, dir + "/sim.rld");
    write(m, dir + "/meas.csv");
    write(test::run_like_trace(nodi1), dir + "/meas_nodi1.rld");
    write(without_domain(s, '2'), dir + "/sim_fc.rld");
    write(without_domain(m, '1'), dir + "/meas_cl.csv");
    // A board wired "high during the layer", 4 frames, recorded in the logger's CSV layout at 10 kSps.
    test::RunLikeSpec level = meas;
    level.drop_edges.clear();
    level.level = true;
    level.level_gap_ms = 0.2;
    level.frames = 4;
    write(test::run_like_trace(level), dir + "/meas_level_logger.csv");
    return 0;
}
