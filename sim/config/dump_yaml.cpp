// Config::dump_yaml: the resolved configuration as nested YAML that parse() reads back.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "sim/config/config.h"
#include "sim/config/located_error.h"
#include "sim/config/scalar.h"

namespace gap8::config {
namespace {

std::vector<std::string_view> split_path(std::string_view path) {
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
        const std::size_t dot = path.find('.', start);
        parts.push_back(path.substr(start, dot - start));
        if (dot == std::string_view::npos) return parts;
        start = dot + 1;
    }
}

struct Line {
    std::string text;
    std::string comment; ///< empty for group headers
};

constexpr std::size_t k_max_comment_column = 48;

} // namespace

std::string Config::dump_yaml() const {
    std::vector<Line> lines;
    std::vector<std::string_view> open; // the groups the previous key was in
    for (std::size_t i = 0; i < schema_.size(); ++i) {
        const Param& p = schema_[i];
        const std::vector<std::string_view> parts = split_path(p.path);
        const std::size_t depth = parts.size() - 1;
        std::size_t common = 0;
        while (common < std::min(open.size(), depth) && open[common] == parts[common])
            ++common;
        open.resize(common);
        for (std::size_t d = common; d < depth; ++d) {
            if (d == 0 && !lines.empty()) lines.push_back({"", ""});
            lines.push_back({fmt::format("{:{}}{}:", "", 2 * d, parts[d]), ""});
            open.push_back(parts[d]);
        }
        const Setting& s = values_[i];
        std::string comment = fmt::format("# {}", p.doc);
        if (s.source != source_) comment += fmt::format(" [set by {}]", location(s.source, s.line));
        lines.push_back({fmt::format("{:{}}{}: {}", "", 2 * depth, parts.back(), format_value(p, s.value)),
                         std::move(comment)});
    }
    std::size_t column = 0;
    for (const Line& l : lines)
        if (!l.comment.empty()) column = std::max(column, std::min(l.text.size() + 2, k_max_comment_column));
    std::string out = fmt::format("# gap8sim resolved configuration; defaults from {}.\n", source_);
    for (const Line& l : lines) {
        if (l.comment.empty()) {
            out += l.text + "\n";
            continue;
        }
        const std::size_t pad = l.text.size() + 2 > column ? 2 : column - l.text.size();
        out += fmt::format("{}{:{}}{}\n", l.text, "", pad, l.comment);
    }
    return out;
}

} // namespace gap8::config
