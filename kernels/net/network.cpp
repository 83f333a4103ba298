#include "kernels/net/network.h"

#include <stdexcept>

#include <fmt/format.h>

namespace gap8::net {

int64_t Network::total_macs() const {
    int64_t n = 0;
    for (const Layer& l : layers)
        n += l.macs();
    return n;
}

int64_t Network::total_weights_bytes() const {
    int64_t n = 0;
    for (const Layer& l : layers)
        n += l.weights_bytes();
    return n;
}

int64_t Network::total_constants_bytes() const {
    int64_t n = 0;
    for (const Layer& l : layers)
        n += l.constants_bytes();
    return n;
}

int64_t Network::bn_channels() const {
    int64_t n = 0;
    for (const Layer& l : layers)
        if (l.op == Op::Conv) n += l.out.c;
    return n;
}

namespace {

/// `text` for a message: printable ASCII as is, a backslash doubled, any other byte (a control byte, a NUL,
/// UTF-8) as \xNN, at most 40 bytes; so a name cannot move the cursor, ring the bell or cut the message.
std::string shown_name(const std::string& text) {
    constexpr size_t kMaxShown = 40;
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (i == kMaxShown) return out + "...";
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\\')
            out += "\\\\";
        else if (c >= 0x20 && c < 0x7F)
            out += static_cast<char>(c);
        else
            out += fmt::format("\\x{:02X}", c);
    }
    return out;
}

} // namespace

const char* block_name(Block b) { return b == Block::ResBlock ? "resblock" : "depthwise"; }

Block parse_block(const std::string& name) {
    if (name == "resblock") return Block::ResBlock;
    if (name == "depthwise") return Block::Depthwise;
    throw std::invalid_argument("unknown network '" + shown_name(name) + "' (known: resblock, depthwise)");
}

void check_gamma(double gamma) {
    for (double g : {0.125, 0.25, 0.5, 1.0})
        if (gamma == g) return;
    throw std::invalid_argument(fmt::format("gamma {} is not one of 0.125, 0.25, 0.5, 1.0", gamma));
}

Variant make_variant(const std::string& block, double gamma, bool bypass, bool no_bypass) {
    if (bypass && no_bypass) throw std::invalid_argument("--bypass and --no-bypass are mutually exclusive");
    Variant v;
    v.block = parse_block(block);
    check_gamma(gamma);
    v.gamma = gamma;
    v.bypass = no_bypass ? false : bypass ? true : v.block == Block::ResBlock;
    return v;
}

std::string gamma_text(double gamma) {
    return gamma == double(int64_t(gamma)) ? fmt::format("{:.1f}", gamma) : fmt::format("{}", gamma);
}

std::string variant_id(const Variant& v) {
    return fmt::format("{}-g{}-{}", block_name(v.block), gamma_text(v.gamma),
                       v.bypass ? "bypass" : "nobypass");
}

} // namespace gap8::net
