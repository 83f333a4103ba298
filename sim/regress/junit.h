#pragma once
// A check's outcome as JUnit XML, the report CI systems read (Jenkins, GitLab, GitHub actions): one
// <testsuite> per run, one <testcase> per layer (classname the run, name the layer); a layer that moved
// beyond the tolerance, or is gone or new, is a <failure> whose text is the diff; a run that gave no numbers
// is one <testcase name="run"> with an <error>.
#include <span>
#include <string>

#include "sim/regress/compare.h"

namespace gap8::regress {

/// The document; `name` names the whole (<testsuites name=...>), "gap8sim regress check BASELINE".
std::string junit_xml(std::span<const RunComparison> runs, const Tolerances& tolerances,
                      const std::string& name);

/// `text` with &, <, >, " and ' escaped and the characters XML 1.0 cannot hold dropped.
std::string xml_escape(const std::string& text);

} // namespace gap8::regress
