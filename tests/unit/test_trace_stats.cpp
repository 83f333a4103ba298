// trace info's numbers per layer and per frame: each layer's energy is the sum of its samples' energies, the
// per-name means and standard deviations over the frames; and the run's check of the layers its layer pad
// cannot mark at a rate (sim/tracing/marker_resolution.h).
#include <catch2/catch.hpp>

#include <cmath>

#include <filesystem>

#include "sim/trace/power_channels.h"
#include "sim/trace/tidy_csv.h"
#include "sim/trace/tidy_csv_reader.h"
#include "sim/trace/trace_stats.h"
#include "sim/tracing/marker_resolution.h"
#include "tests/support/run_like_trace.h"

using namespace gap8::trace;
using gap8::test::RunLikeSpec;

namespace {

/// A RowSource over an in-memory trace.
class MemorySource : public RowSource {
  public:
    explicit MemorySource(const Trace& t) : t_(t) {}
    const TraceInfo& info() const override { return t_.info; }
    bool next_row(std::vector<int64_t>& row) override {
        if (k_ >= t_.rows()) return false;
        auto r = t_.row(k_++);
        row.assign(r.begin(), r.end());
        return true;
    }

  private:
    const Trace& t_;
    size_t k_ = 0;
};

/// The energy of samples [a, b) of `t`, both domains.
double energy(const Trace& t, uint64_t a, uint64_t b) {
    std::vector<Domain> d = find_domains(t.info);
    double e = 0;
    for (uint64_t k = a; k < b; ++k)
        for (const Domain& x : d)
            e += power_W(t.info, x, t.row(k)) * t.info.sample_period_s();
    return e;
}

} // namespace

TEST_CASE("trace stats: energy and power per layer and per frame, mean and sd per name", "[trace][info]") {
    RunLikeSpec spec;
    spec.rate_Hz = 16000;
    spec.frames = 3;
    Trace t = gap8::test::run_like_trace(spec);
    MemorySource src(t);
    TraceStats s = compute_stats(src);
    CHECK(s.convention == "toggle");
    REQUIRE(s.energy_names == std::vector<std::string>{"fc", "cl", "total"});
    REQUIRE(s.layers.size() == 27);
    REQUIRE(s.frames.size() == 3);
    for (const IntervalStats& l : s.layers) {
        INFO(l.name << " at " << l.first_sample);
        REQUIRE(l.energy_J.size() == 3);
        CHECK(l.energy_J[2] == Approx(energy(t, l.first_sample, l.end_sample)).epsilon(1e-9));
        CHECK(l.energy_J[0] + l.energy_J[1] == Approx(l.energy_J[2]).epsilon(1e-9));
        CHECK(l.power_W()[2] == Approx(l.energy_J[2] / l.duration_s).epsilon(1e-12));
        CHECK(l.frame == (int)((&l - s.layers.data()) / 9));
    }
    for (const IntervalStats& f : s.frames)
        CHECK(f.energy_J[2] == Approx(energy(t, f.first_sample, f.end_sample)).epsilon(1e-9));
    REQUIRE(s.per_name.size() == 9);
    // conv2: 46 mW for 7.9 ms in each frame; the frames are alike to a sample's quantisation.
    const LayerSummary& conv2 = s.per_name[2];
    CHECK(conv2.name == "conv2");
    CHECK(conv2.count == 3);
    CHECK(conv2.mean_duration_s == Approx(7.9e-3).margin(t.info.sample_period_s()));
    CHECK(conv2.sd_duration_s <= t.info.sample_period_s());
    CHECK(conv2.mean_energy_J[2] == Approx(46e-3 * 7.9e-3).epsilon(0.01));
    CHECK(conv2.sd_energy_J[2] < 0.01 * conv2.mean_energy_J[2]);
    CHECK(conv2.mean_power_W[2] == Approx(46e-3).epsilon(0.01));
}

TEST_CASE("trace stats: a tidy CSV's layers (its layer column) get the energies the .rld's get",
          "[trace][info]") {
    RunLikeSpec spec;
    spec.rate_Hz = 1000;
    spec.layer_ms = {4.1, 0.3, 7.9, 3.3, 0.4, 0.2, 6.4, 3.7, 4.9}; // boundaries DI1 does not show
    spec.tail_ms = 3;
    Trace t = gap8::test::run_like_trace(spec);
    std::string path = (std::filesystem::temp_directory_path() / "gap8_stats_layers.csv").string();
    TidyCsvWriter w(path, t.info);
    for (size_t r = 0; r < t.rows(); ++r)
        w.add_row(t.row(r));
    w.finish();
    MemorySource src(t);
    TraceStats a = compute_stats(src);
    TidyCsvReader reader(path);
    TraceStats b = compute_stats(reader);
    std::vector<const IntervalStats*> with_samples;
    for (const IntervalStats& l : a.layers)
        if (l.end_sample > l.first_sample)
            with_samples.push_back(&l); // a layer column cannot hold the others
    REQUIRE(b.layers.size() == with_samples.size());
    for (size_t i = 0; i < b.layers.size(); ++i) {
        INFO(b.layers[i].name);
        CHECK(b.layers[i].name == with_samples[i]->name);
        REQUIRE(b.layers[i].energy_J.size() == 3);
        CHECK(b.layers[i].energy_J[2] == Approx(with_samples[i]->energy_J[2]).epsilon(1e-9));
    }
}

TEST_CASE("marker resolution: the layers whose edges share a window, and the rate that resolves them",
          "[trace][markers]") {
    // 1 kSps spacing is 1.00352 ms. Layer b lasts 0.2 ms inside window 3; c 1.2 ms across a boundary.
    const uint64_t ms = 1000000000;
    std::vector<std::vector<TimedLayer>> frames{
        {{"a", ms / 10, 31 * ms / 10}, {"b", 31 * ms / 10, 33 * ms / 10}, {"c", 33 * ms / 10, 45 * ms / 10}}};
    MarkerResolution m = marker_resolution(frames, 1000);
    REQUIRE(m.unmarked.size() == 1);
    CHECK(m.unmarked[0].name == "b");
    CHECK(m.unmarked[0].layer == 1);
    CHECK(m.unmarked[0].duration_s == Approx(0.2e-3));
    CHECK(m.shortest_s == Approx(0.2e-3));
    CHECK(m.resolving_rate_Sps == 8000); // 0.1254 ms <= 0.2 ms; 4 kSps (0.2509 ms) is not
    std::string w = marker_resolution_warning(m, 1000);
    CHECK_THAT(w, Catch::Contains("at 1000 Sps") && Catch::Contains("b (layer 1, 0.2 ms)") &&
                      Catch::Contains("--sample-rate 8000"));
    CHECK(marker_resolution(frames, 8000).unmarked.empty());
    CHECK(marker_resolution_warning(marker_resolution(frames, 8000), 8000).empty());
    // Shorter than 64 kSps's spacing: no rate resolves it.
    frames[0][1].end_ps = frames[0][2].start_ps = 31 * ms / 10 + 4 * ms / 1000; // 4 us, in window 197
    CHECK_THAT(marker_resolution_warning(marker_resolution(frames, 64000), 64000),
               Catch::Contains("no RocketLogger rate resolves them"));
}
