#pragma once
// The profile and the timelines of `run` (observers.h): attached to the runner once it is loaded, with the
// network's layers and the runner's four code regions, and the timelines' power from the run's own model.
#include <memory>

#include "kernels/run/network_run.h"
#include "sim/session/observers.h"

namespace gap8::session {

/// Opens the files `request` names (before the run) and sets `spec.observers` to attach them; the caller
/// keeps the result until run::run_network returned, which finishes them at the end of the run (their
/// error(), if any, says what could not be written).
std::shared_ptr<RunObservers> network_observers(run::RunSpec& spec, const ObserverRequest& request);

} // namespace gap8::session
