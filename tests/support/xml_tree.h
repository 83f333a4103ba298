#pragma once
// A strict little XML parser for the tests of the SVG figures (test_trace_svg.cpp, test_plot_figure.cpp),
// and helpers to find elements in what it parsed.
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gap8::test {

/// An element of the parsed document.
struct Node {
    std::string tag;
    std::map<std::string, std::string> attrs;
    std::string text;
    std::vector<Node> children;
};

/// A strict little XML parser: prolog, nested elements, quoted attributes, the five entities.
/// Throws std::runtime_error with the offset on anything not well-formed.
class XmlParser {
  public:
    explicit XmlParser(const std::string& s) : s_(s) {}
    Node document() {
        if (s_.compare(0, 5, "<?xml") == 0) {
            size_t end = s_.find("?>");
            if (end == std::string::npos) fail("unterminated prolog");
            i_ = end + 2;
        }
        space();
        Node root = element();
        space();
        if (i_ != s_.size()) fail("content after the root element");
        return root;
    }

  private:
    [[noreturn]] void fail(const std::string& what) {
        throw std::runtime_error("XML offset " + std::to_string(i_) + ": " + what);
    }
    void space() {
        while (i_ < s_.size() && std::isspace((unsigned char)s_[i_]))
            ++i_;
    }
    void expect(char c) {
        if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    std::string name() {
        size_t start = i_;
        while (i_ < s_.size() &&
               (std::isalnum((unsigned char)s_[i_]) || s_[i_] == '-' || s_[i_] == ':' || s_[i_] == '_'))
            ++i_;
        if (i_ == start) fail("expected a name");
        return s_.substr(start, i_ - start);
    }
    std::string chars(char stop) {
        std::string out;
        while (i_ < s_.size() && s_[i_] != stop) {
            char c = s_[i_];
            if (c == '<' && stop == '"') fail("'<' in an attribute");
            if (c == '&') {
                size_t semi = s_.find(';', i_);
                if (semi == std::string::npos) fail("unterminated entity");
                std::string e = s_.substr(i_, semi - i_ + 1);
                static const std::map<std::string, char> entities = {
                    {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
                auto it = entities.find(e);
                if (it == entities.end()) fail("unknown entity " + e);
                out += it->second;
                i_ = semi + 1;
            } else {
                out += c;
                ++i_;
            }
        }
        return out;
    }
    Node element() {
        Node n;
        expect('<');
        n.tag = name();
        while (true) {
            space();
            if (i_ < s_.size() && (s_[i_] == '/' || s_[i_] == '>')) break;
            std::string key = name();
            expect('=');
            expect('"');
            std::string value = chars('"');
            expect('"');
            if (!n.attrs.emplace(key, value).second) fail("duplicate attribute " + key);
        }
        if (s_[i_] == '/') {
            ++i_;
            expect('>');
            return n;
        }
        expect('>');
        while (true) {
            n.text += chars('<');
            if (s_.compare(i_, 2, "</") == 0) break;
            n.children.push_back(element());
        }
        i_ += 2;
        if (name() != n.tag) fail("mismatched end tag for <" + n.tag + ">");
        space();
        expect('>');
        return n;
    }
    const std::string& s_;
    size_t i_ = 0;
};

inline void collect(const Node& n, const std::string& tag, std::vector<const Node*>& out) {
    if (n.tag == tag) out.push_back(&n);
    for (const Node& c : n.children)
        collect(c, tag, out);
}

inline std::vector<const Node*> all(const Node& root, const std::string& tag) {
    std::vector<const Node*> out;
    collect(root, tag, out);
    return out;
}

inline std::vector<const Node*> layers(const Node& root) {
    std::vector<const Node*> out;
    for (const Node* g : all(root, "g"))
        if (g->attrs.count("class") && g->attrs.at("class") == "layer") out.push_back(g);
    return out;
}

} // namespace gap8::test
