#pragma once
// A small SVG (XML) writer: elements with escaped attributes and text, nesting checked.
#include <string>
#include <utility>
#include <vector>

namespace gap8::trace {

class SvgWriter {
  public:
    using Attrs = std::vector<std::pair<std::string, std::string>>;
    /// Starts the document: <svg> with the size in px and a matching viewBox.
    SvgWriter(int width_px, int height_px);
    void open(const std::string& tag, const Attrs& attrs = {});
    void close();
    /// <tag attrs/> or, with text, <tag attrs>text</tag>.
    void element(const std::string& tag, const Attrs& attrs, const std::string& text = "");
    /// Closes everything still open and returns the document.
    std::string finish();

  private:
    void start_tag(const std::string& tag, const Attrs& attrs);
    std::string out_;
    std::vector<std::string> open_;
};

/// XML escaping of &, <, >, " and '.
std::string xml_escape(const std::string& text);
/// A number for SVG coordinates: at most 2 decimals, no trailing zeros.
std::string svg_num(double v);

} // namespace gap8::trace
