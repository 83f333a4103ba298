#include "sim/trace/svg_writer.h"

#include <fmt/format.h>

namespace gap8::trace {

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += (c >= 0 && c < 0x20 && c != '\n' && c != '\t') ? '?' : c;
        }
    }
    return out;
}

std::string svg_num(double v) {
    std::string s = fmt::format("{:.2f}", v);
    while (s.back() == '0')
        s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

SvgWriter::SvgWriter(int width_px, int height_px) {
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                 {"width", std::to_string(width_px)},
                 {"height", std::to_string(height_px)},
                 {"viewBox", fmt::format("0 0 {} {}", width_px, height_px)},
                 {"font-family", "DejaVu Sans, Helvetica, Arial, sans-serif"}});
}

void SvgWriter::start_tag(const std::string& tag, const Attrs& attrs) {
    out_ += std::string(2 * open_.size(), ' ') + "<" + tag;
    for (const auto& [k, v] : attrs)
        out_ += " " + k + "=\"" + xml_escape(v) + "\"";
}

void SvgWriter::open(const std::string& tag, const Attrs& attrs) {
    start_tag(tag, attrs);
    out_ += ">\n";
    open_.push_back(tag);
}

void SvgWriter::close() {
    std::string tag = open_.back();
    open_.pop_back();
    out_ += std::string(2 * open_.size(), ' ') + "</" + tag + ">\n";
}

void SvgWriter::element(const std::string& tag, const Attrs& attrs, const std::string& text) {
    start_tag(tag, attrs);
    if (text.empty())
        out_ += "/>\n";
    else
        out_.append(">").append(xml_escape(text)).append("</").append(tag).append(">\n");
}

std::string SvgWriter::finish() {
    while (!open_.empty())
        close();
    return out_;
}

} // namespace gap8::trace
