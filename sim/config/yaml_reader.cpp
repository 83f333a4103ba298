#include "sim/config/yaml_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "sim/config/located_error.h"
#include "sim/config/scalar.h"
#include "sim/config/schema_lookup.h"

namespace gap8::config {
namespace {

std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return fmt::format("\"{}\"", node.Scalar());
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

} // namespace

YAML::Node load_yaml(std::string_view text, const std::string& source) {
    try {
        return YAML::Load(std::string(text));
    } catch (const YAML::ParserException& e) {
        throw located_error(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                            fmt::format("YAML syntax error: {}", e.msg));
    }
}

std::string read_text_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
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
