#include "sim/config/yaml_reader.h"

#include <cerrno>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
// yaml-cpp's parser recurses once per nesting level; from 0.7 on it stops at a fixed depth with
// YAML::DeepRecursion instead of overflowing the stack. An older yaml-cpp fails to compile here.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "sim/config/located_error.h"
#include "sim/config/scalar.h"
#include "sim/config/schema_lookup.h"

namespace gap8::config {
namespace {

std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return fmt::format("\"{}\"", printable(node.Scalar()));
    default: return "no value";
    }
}

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

class Reader {
  public:
    Reader(const std::string& source, std::span<const Param> schema) : source_(source), schema_(schema) {}

    void read_group(const YAML::Node& map, const std::string& group, int line) {
        if (!map.IsMap())
            throw located_error(source_, line, group,
                                fmt::format("expected a map with keys {}, got {}",
                                            fmt::join(child_names(schema_, group), ", "), describe(map)));
        for (const auto& entry : map) {
            const YAML::Node& key = entry.first;
            const int key_line = line_of(key);
            if (!key.IsScalar())
                throw located_error(source_, key_line, group,
                                    fmt::format("a key must be a name, got {}", describe(key)));
            const std::string path = group.empty() ? key.Scalar() : group + "." + key.Scalar();
            if (!seen_.insert(path).second) throw located_error(source_, key_line, path, "duplicate key");
            if (const auto index = find_leaf(schema_, path))
                settings_.push_back(read_leaf(entry.second, schema_, *index, source_, key_line));
            else if (is_group(schema_, path))
                read_group(entry.second, path, key_line);
            else
                throw located_error(source_, key_line, path, "unknown key" + suggestion(schema_, path));
        }
    }

    std::vector<Setting> take() { return std::move(settings_); }

  private:
    const std::string& source_;
    std::span<const Param> schema_;
    std::set<std::string> seen_;
    std::vector<Setting> settings_;
};

/// Flow nesting this deep is surely what yaml-cpp refused (it stops at a few hundred levels).
constexpr int k_deep_flow = 100;

/// Sees only where documents start, to find a second one.
class DocumentStarts : public YAML::EventHandler {
  public:
    std::vector<int> lines; ///< 1-based

    void OnDocumentStart(const YAML::Mark& mark) override { lines.push_back(mark.line + 1); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

/// The line where a second YAML document starts, if there is one.
std::optional<int> second_document_line(const std::string& yaml) {
    std::istringstream in(yaml);
    YAML::Parser parser(in);
    DocumentStarts starts;
    try {
        for (int documents = 0; documents < 2 && parser.HandleNextDocument(starts); ++documents) {
        }
    } catch (const YAML::ParserException&) {
        if (starts.lines.size() < 2) throw; // an error in the first document: load_yaml reports it
    }
    if (starts.lines.size() < 2) return std::nullopt;
    return starts.lines[1];
}

/// Where flow nesting ("[", "{") is deepest: yaml-cpp's scanner reads a run of flow openers to its
/// end before its parser gives up, so its mark shows where the text ends, not where it nests. Quotes
/// and comments are skipped, and an opener counts only where a value can start; this only locates
/// an error that yaml-cpp found, so a rare miscount costs a line number, nothing else.
struct DeepestFlow {
    int depth = 0;
    int line = 0; ///< 1-based, the first line where `depth` is reached
};
DeepestFlow deepest_flow(std::string_view text) {
    DeepestFlow deepest;
    int depth = 0, line = 1;
    char previous = '\n'; // the last character that was not a space
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const bool value_starts =
            previous == '\n' || std::string_view("[{,:-?").find(previous) != std::string_view::npos;
        if (c == '\n') {
            ++line;
            previous = '\n';
            continue;
        }
        if (c == ' ' || c == '\t') continue;
        if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
            while (i + 1 < text.size() && text[i + 1] != '\n')
                ++i;
            continue;
        }
        if ((c == '"' || c == '\'') && value_starts) {
            for (++i; i < text.size(); ++i) {
                if (text[i] == '\n') ++line;
                if (c == '"' && text[i] == '\\') {
                    ++i;
                    continue;
                }
                if (text[i] != c) continue;
                if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
                    ++i; // '' is a quote inside single quotes
                    continue;
                }
                break;
            }
            previous = c;
            continue;
        }
        if ((c == '[' || c == '{') && value_starts && ++depth > deepest.depth) deepest = {depth, line};
        if ((c == ']' || c == '}') && depth > 0) --depth;
        previous = c;
    }
    return deepest;
}

} // namespace

YamlResult parse_yaml(std::string_view text) {
    const std::string yaml(text);
    const auto line_of_mark = [](const YAML::Mark& mark) { return mark.is_null() ? 0 : mark.line + 1; };
    try {
        // YAML::Load reads the first document and ignores the rest: a second one is refused.
        if (const auto second = second_document_line(yaml))
            return {{},
                    *second,
                    "a second YAML document starts here; a configuration is one document (remove the "
                    "\"---\" or \"...\" line and what follows, or merge the documents)"};
        return {YAML::Load(yaml), 0, {}};
    } catch (const YAML::DeepRecursion& e) {
        // A deep flow collection is what stopped the parser when it nests far more than keys do.
        const DeepestFlow flow = deepest_flow(text);
        return {{},
                flow.depth >= k_deep_flow ? flow.line : line_of_mark(e.mark),
                "YAML nested too deeply (more levels than the parser takes; the configuration's keys nest "
                "at most a few levels)"};
    } catch (const YAML::ParserException& e) {
        return {{}, line_of_mark(e.mark), fmt::format("YAML syntax error: {}", printable(e.msg))};
    } catch (const YAML::Exception& e) {
        return {{}, line_of_mark(e.mark), fmt::format("YAML error: {}", printable(e.msg))};
    }
}

YAML::Node load_yaml(std::string_view text, const std::string& source) {
    YamlResult result = parse_yaml(text);
    if (!result.error.empty()) throw located_error(source, result.line, "", result.error);
    return std::move(result.root);
}

std::string read_text_file(const std::string& path) {
    const std::string name = path.empty() ? "\"\"" : path;
    const auto fail = [&](std::string_view what) {
        return ConfigError(fmt::format("{}: {}: {}", name, what, std::strerror(errno)));
    };
    // O_NONBLOCK: opening a FIFO that no one writes must not wait forever; reads block again below.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw fail("cannot open");
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    if (const int flags = ::fcntl(fd, F_GETFL); flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0)
        throw fail("cannot read");
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw fail("cannot read");
    if (S_ISDIR(st.st_mode)) throw ConfigError(fmt::format("{}: cannot read: is a directory", name));
    // Read at most one byte more than a configuration may have: /dev/zero or a FIFO must not
    // make this read without end.
    std::string text;
    char buffer[1 << 16];
    while (text.size() <= k_max_config_file_bytes) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw fail("cannot read");
        if (n == 0) return text;
        text.append(buffer, static_cast<std::size_t>(n));
    }
    throw ConfigError(fmt::format("{}: larger than {} KiB, more than a configuration file can be", name,
                                  k_max_config_file_bytes / 1024));
}

std::vector<Setting> read_settings(const YAML::Node& root, const std::string& source,
                                   std::span<const Param> schema) {
    if (root.IsNull()) return {};
    Reader reader(source, schema);
    reader.read_group(root, "", line_of(root));
    return reader.take();
}

Setting read_leaf(const YAML::Node& node, std::span<const Param> schema, std::size_t index,
                  const std::string& source, int line) {
    const Param& param = schema[index];
    if (!node.IsScalar())
        throw located_error(source, line, param.path,
                            fmt::format("expected {}, got {}", expected_what(param.type), describe(node)));
    ScalarResult result = convert_scalar(param, node.Scalar());
    if (!result.value) throw located_error(source, line, param.path, result.error);
    return Setting{index, std::move(*result.value), source, line};
}

} // namespace gap8::config
