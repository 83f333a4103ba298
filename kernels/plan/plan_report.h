#pragma once
// What `gap8sim plan` prints: a network's plan as a text table or JSON, and the family summary.
// Every JSON field is documented in kernels/PLAN_FIELDS.md.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernels/plan/plan.h"

namespace gap8::plan {

nlohmann::ordered_json plan_json(const NetworkPlan& p);
std::string plan_text(const NetworkPlan& p);

/// One row per plan, plus the ratios of the first plan to the last (MACs, weights).
nlohmann::ordered_json family_json(const std::vector<NetworkPlan>& plans);
std::string family_text(const std::vector<NetworkPlan>& plans);

} // namespace gap8::plan
