#pragma once
// The summary of a run, as one JSON object (fields documented in traces/README.md)
// and as the text that `gap8sim exec` prints after the program's output.
#include <string>

#include <nlohmann/json.hpp>

#include "platform/gap8/soc.h"
#include "sim/loader/elf.h"

namespace gap8::session {

nlohmann::ordered_json run_report(Gap8Soc& soc, const RunResult& result, const loader::ElfImage& image);
std::string run_report_text(const nlohmann::ordered_json& report);
/// The message for a run that stopped on an unhandled trap: cause, pc, instruction, address.
std::string fault_message(const Fault& fault, const loader::ElfImage& image, const std::string& core = "fc");

} // namespace gap8::session
