#pragma once
// What `gap8sim run` prints about a network run: a header, the per-layer tables, the totals of each
// inference, the two outputs, the phases outside the inference and the --check result; as text, and as one
// JSON document (every field in traces/README.md).
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "kernels/run/network_run.h"

namespace gap8::session {

/// The scale of the two int32 outputs: NEMO_QUANTUM of the Crazyflie app (workload.md A.3).
inline constexpr double kNemoQuantum = 0.0006;
/// The peak per cluster core: one 4-way int8 SIMD dot product a cycle (8 cores: 32, workload.md C.1).
inline constexpr int kPeakMacsPerCoreCycle = 4;

/// What the report needs besides the result.
struct ReportOptions {
    run::Check check = run::Check::None; ///< what --check compared
    bool synthetic_params = true;        ///< synthetic weights: the outputs mean nothing
    int status = 0;                      ///< the process status (JSON "status")
    std::string expected_dir;            ///< Check::Expected: the folder of DORY's out_layerN.txt
};

/// out[0] * kNemoQuantum.
double steering(int32_t raw);
/// sigmoid(out[1] * kNemoQuantum).
double collision_probability(int32_t raw);

/// The whole text report (stdout of `gap8sim run`).
std::string network_report_text(const run::NetworkRunResult& r, const ReportOptions& o);
/// The per-layer table and the per-core table of one frame (part of network_report_text).
std::string layer_tables_text(const run::NetworkRunResult& r, const run::FrameResult& f);
/// "check outputs: ..." (a match or the mismatch: layer, first differing (h, w, c), both values); empty
/// without a check.
std::string check_line(const run::NetworkRunResult& r, run::Check check,
                       const std::string& expected_dir = {});
/// The same report as one JSON document.
nlohmann::ordered_json network_report_json(const run::NetworkRunResult& r, const ReportOptions& o);

} // namespace gap8::session
