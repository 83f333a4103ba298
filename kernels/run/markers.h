#pragma once
// The layer and frame markers of a run: the runner toggles a GPIO pad at every layer boundary and raises
// another while an inference is offloaded; at every edge the activity registry is read (not a callback per
// event: one read per edge), and the per-layer numbers are the differences between two edges.
#include <cstdint>
#include <functional>
#include <vector>

#include "kernels/deploy/image.h"
#include "kernels/run/network_run.h"
#include "platform/gap8/soc.h"

namespace gap8::run {

class MarkerLog {
  public:
    /// Watches the SoC's GPIO; `layers` per inference; pads from the image (layer 0, frame 1).
    MarkerLog(Gap8Soc& soc, int layers, uint32_t layer_pad = 0, uint32_t frame_pad = 1);
    /// Called at the end marker of every layer, while the simulation is at that time (L2 holds its output).
    void on_layer_end(std::function<void(int frame, int layer)> f) { layer_end_ = std::move(f); }
    /// Called at the end marker of every inference (the FC lowers the frame pad; the cluster is idle).
    void on_frame_end(std::function<void(int frame)> f) { frame_end_ = std::move(f); }
    /// Also reads `model`'s counters at every edge, for each layer's energy (before the run).
    void set_power_model(const power::PowerModel& model) { power_ = &model; }
    /// The times of the layer pad's and the frame pad's edges, in order.
    std::vector<TimePs> layer_edge_times() const;
    std::vector<TimePs> frame_edge_times() const;
    /// The per-frame, per-layer results; throws std::runtime_error if the markers do not match the network.
    void fill(NetworkRunResult& r, const net::Network& net, const deploy::DeployImage& img) const;
    /// The same for a run that stopped early (--max-cycles, a signal, a fault): the frames that finished (the
    /// FC lowered the frame pad: every layer's end marker seen, the outputs copied), and the set-up and
    /// offload times if the run got that far (else they stay nullopt).
    void fill_finished(NetworkRunResult& r, const net::Network& net, const deploy::DeployImage& img) const;

  private:
    struct Snapshot {
        TimePs time_ps = 0;
        std::vector<uint64_t> values; ///< one per counters_
        power::PowerSnapshot power;   ///< the power model's counters (with set_power_model)
    };
    Snapshot take(TimePs at) const;
    /// Frames 0 .. frames - 1 into r.frames, from their layer edges.
    void fill_frames(NetworkRunResult& r, const net::Network& net, const deploy::DeployImage& img,
                     int frames) const;
    uint64_t delta(const Snapshot& a, const Snapshot& b, size_t counter) const {
        return b.values[counter] - a.values[counter];
    }

    Gap8Soc& soc_;
    const power::PowerModel* power_ = nullptr;
    int layers_;
    uint32_t layer_pad_, frame_pad_;
    int cores_;
    /// The counters read at every edge, bound through typed handles when the log is built (a missing one
    /// is a CounterBindError there), in the order of values[].
    std::vector<CounterRef> counters_;
    // Indices into counters_.
    size_t core_base_ = 0; ///< per core: running, stalled, asleep, im2col, matmul, dma_wait, l3_wait
    static constexpr size_t kPerCore = 7;
    size_t dma_in_ = 0, dma_out_ = 0, l3_bytes_ = 0, fc_asleep_ = 0;
    size_t soc_busy_ = 0;       ///< the cluster SoC bridge's busy SoC cycles
    size_t dma_queue_wait_ = 0; ///< core-cycles asleep on a full MCHAN queue
    uint32_t padout_ = 0;
    std::vector<Snapshot> layer_edges_, frame_edges_;
    std::function<void(int, int)> layer_end_;
    std::function<void(int)> frame_end_;
};

/// The warning `gap8sim run --trace-dir` prints when the layer pad cannot mark some of `r`'s layers at
/// `sample_rate_Hz` (sim/tracing/marker_resolution.h), or "" when it marks every one.
std::string marker_resolution_warning(const NetworkRunResult& r, uint32_t sample_rate_Hz);

} // namespace gap8::run
