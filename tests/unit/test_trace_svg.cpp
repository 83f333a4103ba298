// The SVG plot: well-formed XML (checked by a small recursive-descent parser below), one labelled band
// per marker, the series, axes with units, a legend; the overlay.
#include <catch2/catch.hpp>

#include <map>

#include "sim/trace/power_channels.h"
#include "sim/trace/power_plot.h"
#include "sim/trace/svg_writer.h"
#include "sim/trace/synthetic_trace.h"

using namespace gap8::trace;

namespace {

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

void collect(const Node& n, const std::string& tag, std::vector<const Node*>& out) {
    if (n.tag == tag) out.push_back(&n);
    for (const Node& c : n.children)
        collect(c, tag, out);
}

std::vector<const Node*> all(const Node& root, const std::string& tag) {
    std::vector<const Node*> out;
    collect(root, tag, out);
    return out;
}

std::vector<const Node*> layers(const Node& root) {
    std::vector<const Node*> out;
    for (const Node* g : all(root, "g"))
        if (g->attrs.count("class") && g->attrs.at("class") == "layer") out.push_back(g);
    return out;
}

} // namespace

TEST_CASE("XML checker rejects what is not well-formed", "[trace]") {
    for (const char* bad :
         {"<a>", "<a></b>", "<a x=\"1\" x=\"2\"/>", "<a>&nbsp;</a>", "<a/><b/>", "<a x=1/>"}) {
        INFO(bad);
        CHECK_THROWS(XmlParser(bad).document());
    }
    CHECK(XmlParser("<?xml version=\"1.0\"?>\n<a x=\"&lt;\"><b/>t&amp;</a>").document().children.size() == 1);
}

TEST_CASE("SVG writer escapes text and attributes", "[trace]") {
    SvgWriter w(100, 50);
    w.element("text", {{"data-name", "a\"<b>&'"}}, "x < y & z");
    Node root = XmlParser(w.finish()).document();
    REQUIRE(root.children.size() == 1);
    CHECK(root.children[0].attrs.at("data-name") == "a\"<b>&'");
    CHECK(root.children[0].text == "x < y & z");
}

TEST_CASE("SVG plot: well-formed, one labelled band per layer, series, axes, legend", "[trace]") {
    SyntheticSpec spec;
    spec.layers = {"conv1", "dw2 <&>", "fc3"};
    Trace t = synthetic_trace(spec);
    t.markers = markers_of(t);
    REQUIRE(t.markers.size() == 3);
    PlotOptions o;
    o.title = "synthetic";
    std::string svg = plot_svg(t, nullptr, o);
    Node root = XmlParser(svg).document();
    CHECK(root.tag == "svg");
    CHECK(root.attrs.at("viewBox") == "0 0 960 540");
    auto bands = layers(root);
    REQUIRE(bands.size() == 3);
    for (size_t i = 0; i < 3; ++i) {
        CHECK(bands[i]->attrs.at("data-name") == spec.layers[i]);
        auto rects = all(*bands[i], "rect");
        auto texts = all(*bands[i], "text");
        REQUIRE(rects.size() == 1);
        REQUIRE(texts.size() == 1);
        CHECK(texts[0]->text == spec.layers[i]);
        CHECK(std::stod(rects[0]->attrs.at("width")) > 10);
    }
    // fc power, cl power, total power.
    CHECK(all(root, "polyline").size() == 3);
    std::string texts;
    for (const Node* n : all(root, "text"))
        texts += n->text + "|";
    CHECK_THAT(texts, Catch::Contains("time (s)"));
    CHECK_THAT(texts, Catch::Contains("power (mW)"));
    CHECK_THAT(texts, Catch::Contains("fc power|"));
    CHECK_THAT(texts, Catch::Contains("cl power|"));
    CHECK_THAT(texts, Catch::Contains("total power|"));
}

TEST_CASE("SVG plot with an overlay: dashed second trace, both in the legend", "[trace]") {
    Trace a = synthetic_trace({});
    SyntheticSpec slower;
    slower.samples = 4000;
    slower.vdd_V = 1.0;
    Trace b = synthetic_trace(slower);
    a.markers = markers_of(a);
    PlotOptions o;
    o.main_name = "sim";
    o.overlay_name = "measured";
    Node root = XmlParser(plot_svg(a, &b, o)).document();
    auto lines = all(root, "polyline");
    REQUIRE(lines.size() == 6);
    CHECK(lines[5]->attrs.count("stroke-dasharray") == 1);
    CHECK(lines[0]->attrs.count("stroke-dasharray") == 0);
    std::string texts;
    for (const Node* n : all(root, "text"))
        texts += n->text + "|";
    CHECK_THAT(texts, Catch::Contains("fc power (measured)"));
    CHECK_THAT(texts, Catch::Contains("total power (sim)"));
    CHECK(layers(root).size() == 3);
}

TEST_CASE("SVG plot of a long trace stays small (min/max envelope per pixel)", "[trace]") {
    SyntheticSpec spec;
    spec.samples = 200000;
    spec.block_size = 1000;
    Trace t = synthetic_trace(spec);
    std::string svg = plot_svg(t, nullptr, {});
    CHECK(svg.size() < 300000);
    CHECK_NOTHROW(XmlParser(svg).document());
}
