#pragma once
// Derived quantities of a trace: the merged current of a domain (I = IL when valid, else IH, as the
// RocketLogger tools merge them, rocketlogger.md §2), its power V × I, and the layer markers on DI1.
#include <map>
#include <optional>
#include <string>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

/// One measured domain: channel 1 is the FC/SoC domain, channel 2 the cluster domain.
struct Domain {
    std::string label;       ///< "fc" or "cl"
    int voltage = -1;        ///< V<n>
    int low = -1, high = -1; ///< I<n>L, I<n>H; a lone current channel I<n> is in `high`
    int valid = -1;          ///< the range-valid channel linked from I<n>L
    bool has_current() const { return low >= 0 || high >= 0; }
    bool has_power() const { return voltage >= 0 && has_current(); }
};

/// The domains found in `info` (channels 1 and 2), in that order; those without a current are left out.
std::vector<Domain> find_domains(const TraceInfo& info);

/// The SI value of channel `k` in `row`.
double si_value(const TraceInfo& info, std::span<const int64_t> row, int k);
/// The merged current of `d` in A.
double current_A(const TraceInfo& info, const Domain& d, std::span<const int64_t> row);
/// V × I of `d` in W (0 without a voltage channel).
double power_W(const TraceInfo& info, const Domain& d, std::span<const int64_t> row);

/// Layer names stored in the comment as "layers=a,b,c" up to a ';' or the end (the writer's convention).
std::vector<std::string> marker_names(const std::string& comment);

/// How DI1 marks layers (traces/README.md, "The model"): high during each layer, or toggled at every
/// boundary.
enum class MarkerConvention { Level, Toggle };
/// "level", "toggle".
const char* convention_name(MarkerConvention c);
/// From "level" or "toggle" (a --markers value); TraceError otherwise.
MarkerConvention parse_convention(const std::string& text);
/// The convention the comment states ("markers=toggle" or "markers=level"), or none.
std::optional<MarkerConvention> comment_convention(const std::string& comment);
/// True when the comment says the DI1 toggle convention ("markers=toggle", a run's traces).
bool toggle_markers(const std::string& comment);

/// The samples whose window holds two or more layer-pad edges, with their count, as a run's comment lists
/// them after its convention ("markers=toggle,groups=S:C,S:C,..."): DI1 shows C mod 2 edges there, so a
/// layer whose two edges share a window (shorter than a sample) leaves no trace in DI1 alone. Empty when
/// the comment lists none; `complete` false when the writer had more than it could list.
struct EdgeGroups {
    std::map<uint64_t, uint32_t> count; ///< sample -> edges in its window (>= 2)
    bool complete = true;
};
EdgeGroups edge_groups(const std::string& comment);
/// The comment's groups field for `layers` (a run's, `per_frame` layers each frame: frame f's layers are
/// layers[f x per_frame ...], touching, so that N layers have N + 1 edges): "groups=S:C,..." or "" when every
/// edge has a sample of its own; "groups=overflow" past kMaxGroupsChars.
std::string edge_groups_field(const std::vector<Marker>& layers, size_t per_frame);
inline constexpr size_t kMaxGroupsChars = 16384;

/// The layers a trace's DI1 (and DI2) mark, named from the comment's layers= (else "L1", "L2", ...).
/// * Default (traces/README.md): the high intervals of DI1 are the layers.
/// * Toggle convention (comment has markers=toggle): every DI1 edge is a layer boundary. Once DI2 (the frame
///   pad) has been 1, only edges inside a DI2-high interval count (an edge at the sample where DI2 falls is
///   inside) and each frame's consecutive edges delimit its layers: N names, N + 1 edges per frame, frame f's
///   layer k is names[k], extra intervals are L<n> (in a gap8sim run's trace, whose frames have exactly
///   N + 1 edges, edge N + 1 opens the next frame instead: two frames can share one DI2 interval when the
///   frame pad falls and rises inside one sample); a layer a frame leaves open is dropped. Without DI2,
///   frames are groups of N + 1 edges (every pair of consecutive edges when there are no names).
/// An edge at sample k is a change of DI1 between samples k - 1 and k (before sample 0 DI1 is taken as 0).
/// Toggle convention with groups in the comment: a listed sample holds that many boundaries, whatever DI1
/// shows there (the layers between them are empty: first_sample == end_sample).
/// The convention is the comment's; `fallback` (a --markers option) when the comment states none; else level.
class MarkerTracker {
  public:
    explicit MarkerTracker(const TraceInfo& info, std::optional<MarkerConvention> fallback = std::nullopt);
    void add_row(std::span<const int64_t> row);
    /// Closes an interval still open at the end (drops a trailing tentative one, see above).
    std::vector<Marker> finish();
    /// Name of the marker that the last row belongs to, or empty.
    const std::string& current() const { return current_; }

  private:
    void add_high_row(bool high);
    void add_toggle_row(bool level, bool frame);
    void boundary();
    std::string layer_name(size_t index_in_frame) const;

    int di1_, di2_;
    bool toggle_;
    EdgeGroups groups_;
    std::vector<std::string> names_;
    std::vector<Marker> markers_;
    uint64_t sample_ = 0;
    bool high_ = false;
    std::string current_;
    // Toggle convention.
    bool prev_level_ = false, prev_frame_ = false, gated_ = false, open_ = false;
    uint64_t last_edge_ = 0;
    size_t frame_layers_ = 0; ///< layers closed in the current frame
    bool run_ = false;        ///< a gap8sim run's trace (its comment): N + 1 edges per frame, never more
};

/// The markers of an in-memory trace: its own list if it has one, else from DI1 (`fallback` as for
/// MarkerTracker).
std::vector<Marker> markers_of(const Trace& trace, std::optional<MarkerConvention> fallback = std::nullopt);
/// The convention `trace`'s markers follow: its comment's, else `fallback`, else level.
MarkerConvention convention_of(const TraceInfo& info,
                               std::optional<MarkerConvention> fallback = std::nullopt);

} // namespace gap8::trace
