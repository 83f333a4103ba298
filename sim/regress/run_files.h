#pragma once
// Where a baseline's runs come from: the run file's path as the baseline keeps it (relative to the
// baseline's folder, so that a baseline committed next to its run files works from any checkout and any
// current directory), the run's name, and the files the run reads, each with its SHA-256, so that a check
// refuses to run a run file, a model, an input or an operating point that changed since the record.
#include <string>
#include <vector>

#include "sim/regress/baseline.h"
#include "sim/session/run_config.h"

namespace gap8::regress {

/// `path` (as given, relative to the current directory) relative to the folder of `baseline_path`;
/// absolute when the two share no root.
std::string path_from_baseline(const std::string& path, const std::string& baseline_path);
/// A recorded path back as the current directory sees it: relative ones under the baseline's folder.
std::string path_to_baseline_entry(const std::string& recorded, const std::string& baseline_path);

/// "dory-residual" for ".../dory-residual.yaml": the run's name in the baseline.
std::string run_name(const std::string& run_file);

/// The files the run file's choices name that the run reads: `model`, `input` (unless synthetic) and
/// `opp` when it is a file, in that order, with their SHA-256 (paths relative to the baseline's folder).
/// The `weights` and `expected` folders are not hashed.
std::vector<InputFile> run_inputs(const session::RunChoices& choices, const std::string& baseline_path);

/// Why the run `recorded` cannot be checked again as it was recorded: the run file's content
/// (`run_file_sha256` now) or one of its inputs (`inputs` now) changed, or "" when all are the same.
std::string changed_since_record(const RunRecord& recorded, const std::string& run_file_sha256,
                                 const std::vector<InputFile>& inputs);

} // namespace gap8::regress
