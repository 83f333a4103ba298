#pragma once
// A trace that looks like what `gap8sim run --trace-dir` writes (the toggle convention: DI1 toggles at every
// layer boundary, DI2 high during each frame, the run's comment), built from a piecewise-constant power model
// with exact window energies; and "measured" versions of it: idle prepended (an offset), a gain on the
// currents, deterministic noise, dropped DI1 edges, another sample rate, no DI1. For `trace compare`'s tests.
#include <string>
#include <vector>

#include "sim/trace/power_trace.h"

namespace gap8::test {

struct RunLikeSpec {
    uint32_t rate_Hz = 64000;
    std::vector<std::string> names = {"conv0", "pool1", "conv2", "conv3", "conv4",
                                      "add5",  "conv6", "conv7", "fc8"};
    std::vector<double> layer_ms = {4.1, 2.3, 7.9, 3.3, 5.6, 2.8, 6.4, 3.7, 4.9}; ///< one frame's layers
    std::vector<double> fc_mW = {6, 7, 5, 8, 6, 5, 7, 6, 4};
    std::vector<double> cl_mW = {22, 30, 41, 18, 35, 26, 38, 20, 12};
    double idle_fc_mW = 2.0, idle_cl_mW = 0.3;
    double lead_ms = 0.8, gap_ms = 1.5,
           tail_ms = 1.2; ///< idle before the first frame, between, after the last
    int frames = 1;
    bool frame_pad = true; ///< DI2 high from 0.2 ms before each frame's first edge to 0.1 ms after its last
    bool layer_pad = true; ///< DI1 toggles (false: DI1 stays 0)
    bool comment = true;   ///< the run's comment: layers= and markers=toggle
    double offset_ms = 0;  ///< idle prepended: model time 0 is at offset_ms in the trace
    double gain = 1;       ///< on both currents
    double noise = 0;      ///< each current times (1 + noise x u), u uniform in [-1, 1), deterministic
    std::vector<size_t> drop_edges; ///< DI1 edges (over all frames, in order) that are not toggled
    double fc_vdd_V = 1.2, cl_vdd_V = 1.0;
    /// DI1 high during each layer instead of toggled (the level convention), low for level_gap_ms between
    /// two layers (from the start of the next one); drop_edges does not apply.
    bool level = false;
    double level_gap_ms = 0.05;
};

/// The trace: sim_channels(4), currents I = E / (V x spacing) through encode_current. With the comment, the
/// samples that hold several edges are listed in it as a run's are (markers=toggle,groups=...).
trace::Trace run_like_trace(const RunLikeSpec& spec);

/// The DI1 edges of the model (every frame, none dropped), in model time (s).
std::vector<double> run_like_edges_s(const RunLikeSpec& spec);

} // namespace gap8::test
