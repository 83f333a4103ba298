#pragma once
// The power side of a run: the model's operating point from the platform, and the sampled waveform
// (PowerSeries) from the sampler's windows and the layer and frame pads' edges.
#include <string>
#include <vector>

#include "platform/gap8/params.h"
#include "platform/gap8/soc.h"
#include "sim/power/power_model.h"
#include "sim/power/power_sampler.h"
#include "sim/tracing/power_series.h"

namespace gap8::run {

/// The clocks (the SoC's two domains, which the model asks), supplies and sizes the power model needs.
power::PowerPoint power_point(Gap8Soc& soc);

/// The waveform: the sampler's windows (finished), DI1/DI2 as the pads' levels at each window's end (an
/// edge shows in the window that holds it), every layer of every inference in samples (layer i of a frame
/// starts at the window of its edge i and ends before the window of edge i + 1).
trace::PowerSeries power_series(const power::PowerSampler& sampler, uint32_t sample_rate_Hz,
                                const power::PowerPoint& point, const std::vector<TimePs>& layer_edges,
                                const std::vector<TimePs>& frame_edges,
                                const std::vector<std::string>& names);

} // namespace gap8::run
