#include "sim/regress/junit.h"

#include <fmt/format.h>

namespace gap8::regress {

std::string xml_escape(const std::string& text) {
    std::string out;
    for (const char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            if (c < 0x20 && ch != '\n' && ch != '\t' && ch != '\r') break; // not a character of XML 1.0
            out += ch;
        }
    }
    return out;
}

std::string junit_xml(std::span<const RunComparison> runs, const Tolerances& tolerances,
                      const std::string& name) {
    std::size_t tests = 0, failures = 0, errors = 0;
    double seconds = 0;
    std::string suites;
    for (const RunComparison& r : runs) {
        const std::string run = xml_escape(r.run);
        std::string cases;
        std::size_t run_tests = 0, run_failures = 0, run_errors = 0;
        if (!r.error.empty()) {
            run_tests = run_errors = 1;
            cases += fmt::format("    <testcase classname=\"{0}\" name=\"run\">\n"
                                 "      <error message=\"{1}\" type=\"run\">{1}</error>\n"
                                 "    </testcase>\n",
                                 run, xml_escape(r.error));
        }
        for (const LayerComparison& l : r.layers) {
            ++run_tests;
            const std::string layer = xml_escape(l.label);
            if (!l.failed()) {
                cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\"/>\n", run, layer);
                continue;
            }
            ++run_failures;
            RunComparison one{r.run, "", {l}, 0, 0};
            const std::string message =
                l.presence == LayerComparison::Presence::Missing ? "in the baseline, not in this run"
                : l.presence == LayerComparison::Presence::New   ? "in this run, not in the baseline"
                                                                 : "moved beyond the tolerance";
            cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\">\n"
                                 "      <failure message=\"{}\" type=\"regression\">{}</failure>\n"
                                 "    </testcase>\n",
                                 run, layer, message, xml_escape(failure_text(one, tolerances)));
        }
        suites += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" "
                              "skipped=\"0\" time=\"{:.3f}\">\n{}  </testsuite>\n",
                              run, run_tests, run_failures, run_errors, r.seconds, cases);
        tests += run_tests;
        failures += run_failures;
        errors += run_errors;
        seconds += r.seconds;
    }
    return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                       "<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n"
                       "{}</testsuites>\n",
                       xml_escape(name), tests, failures, errors, seconds, suites);
}

} // namespace gap8::regress
