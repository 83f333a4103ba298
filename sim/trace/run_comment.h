#pragma once
// The parts of a run's comment ("gap8sim run; LABEL; OPERATING POINT; run_samples=N; run_end_ps=T;
// layers=...;markers=toggle", traces/README.md) that a reader of any trace file needs: the samples that are
// the run, before the padding of the last block, and where the run (its last, partial window) ends.
// sim/tracing/run_traces.h writes the comment.
#include <cstdint>
#include <string>

namespace gap8::trace {

/// The N of a comment's "run_samples=N" field (the samples that are the run, before the padding of the
/// last block), or 0 when there is none.
uint64_t run_samples(const std::string& comment);

/// The T of a comment's "run_end_ps=T" field (the run's end in ps: the last of the run's samples is the
/// window [(run_samples - 1) x spacing, T), which may be shorter than a spacing), or 0 when there is none.
uint64_t run_end_ps(const std::string& comment);

} // namespace gap8::trace
