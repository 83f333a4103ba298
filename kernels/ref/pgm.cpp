#include "kernels/ref/pgm.h"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "kernels/ref/input_file.h"

namespace gap8::ref {

namespace {

/// A byte for a message: 'x' when printable, else 0xNN (never the raw byte).
std::string shown(int ch) {
    if (ch < 0) return "the end of the file";
    if (ch >= 0x21 && ch < 0x7f) return fmt::format("'{}'", char(ch));
    if (ch == ' ') return "a space";
    return fmt::format("byte 0x{:02x}", ch);
}

bool pgm_space(int ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'; }

/// Reads header bytes as netpbm's pm_getc: a comment ('#' to the next CR or LF) reads as that CR or LF.
class HeaderReader {
  public:
    HeaderReader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    size_t offset() const { return pos_; }

    /// The next byte, or -1 at the end of the bytes.
    int next() {
        int ch = raw();
        if (ch == '#')
            while (ch != '\n' && ch != '\r' && ch != -1)
                ch = raw();
        return ch;
    }

    [[noreturn]] void fail(size_t at, const std::string& what) const {
        throw std::runtime_error(fmt::format("{}: PGM header, byte {}: {}", name_, at, what));
    }

    /// A decimal number from 1 to `max` (after optional whitespace and comments) and the whitespace byte that
    /// ends it.
    int number(const char* what, int max, size_t* start = nullptr) {
        int ch;
        size_t at;
        do {
            at = pos_;
            ch = next();
        } while (pgm_space(ch));
        if (ch == -1)
            fail(at, fmt::format("expected the {} (a decimal number), found the end of the file "
                                 "(truncated header)",
                                 what));
        if (ch < '0' || ch > '9')
            fail(at, fmt::format("expected the {} (a decimal number), found {}", what, shown(ch)));
        if (start) *start = at;
        int64_t v = 0;
        for (; ch >= '0' && ch <= '9'; ch = next()) {
            v = v * 10 + (ch - '0');
            if (v > max) fail(at, fmt::format("the {} is more than {}, the largest accepted", what, max));
        }
        if (v == 0) fail(at, fmt::format("the {} is 0", what));
        if (!pgm_space(ch))
            fail(pos_ - (ch == -1 ? 0 : 1),
                 fmt::format("expected whitespace after the {} {}, found {}{}", what, v, shown(ch),
                             ch == -1 ? " (truncated header)" : ""));
        return int(v);
    }

  private:
    int raw() {
        if (pos_ >= kMaxPgmHeaderBytes)
            fail(pos_, fmt::format("no raster after {} bytes: the header (with its comments) is longer than "
                                   "the {} bytes accepted",
                                   pos_, kMaxPgmHeaderBytes));
        if (pos_ >= bytes_.size()) return -1;
        return uint8_t(bytes_[pos_++]);
    }

    std::string_view bytes_;
    const std::string& name_;
    size_t pos_ = 0;
};

/// What a wrong magic number is, for the message.
const char* magic_hint(std::string_view m) {
    if (m == "P2") return " (P2 is plain, ASCII PGM: only binary P5 is read)";
    if (m == "P1" || m == "P4") return " (a PBM bitmap)";
    if (m == "P3" || m == "P6") return " (a colour PPM)";
    if (m == "P7") return " (a PAM)";
    return "";
}

} // namespace

PgmHeader parse_pgm_header(std::string_view bytes, const std::string& name) {
    HeaderReader in(bytes, name);
    const std::string_view magic = bytes.substr(0, 2);
    if (magic != "P5") {
        std::string found;
        for (unsigned char c : magic)
            found += c >= 0x20 && c < 0x7f && c != '"' && c != '\\' ? std::string(1, char(c))
                                                                    : fmt::format("\\x{:02x}", c);
        in.fail(0, fmt::format("expected the magic number \"P5\" (binary PGM), found {}{}",
                               magic.empty() ? "an empty file" : "\"" + found + "\"", magic_hint(magic)));
    }
    in.next(), in.next();
    const size_t at = in.offset();
    const int after_magic = in.next();
    if (!pgm_space(after_magic))
        in.fail(at, fmt::format("expected whitespace after \"P5\", found {}", shown(after_magic)));
    PgmHeader h;
    h.width = in.number("width", kMaxPgmSide);
    h.height = in.number("height", kMaxPgmSide);
    size_t maxval_at = 0;
    h.maxval = in.number("maxval", 65535, &maxval_at);
    if (h.maxval != 255)
        in.fail(maxval_at,
                fmt::format("maxval {}: only 8-bit PGM with maxval 255 is read (the network's input "
                            "is 0..255{})",
                            h.maxval, h.maxval > 255 ? "; this is a 16-bit image" : ""));
    h.pixel_offset = in.offset();
    return h;
}

Tensor parse_pgm(std::string_view bytes, const std::string& name) {
    const PgmHeader h = parse_pgm_header(bytes, name);
    const size_t pixels = size_t(h.width) * size_t(h.height);
    const size_t have = bytes.size() - h.pixel_offset;
    if (have < pixels)
        throw std::runtime_error(fmt::format("{}: truncated PGM: {} pixel bytes from byte {}, the header's "
                                             "{}x{} needs {}",
                                             name, have, h.pixel_offset, h.width, h.height, pixels));
    Tensor t({h.height, h.width, 1});
    std::memcpy(t.data.data(), bytes.data() + h.pixel_offset, pixels);
    return t;
}

Tensor read_pgm(const std::string& path) {
    InputFile file(path, "a binary PGM image (P5)");
    std::string bytes;
    file.read_into(bytes, kMaxPgmHeaderBytes);
    const PgmHeader h = parse_pgm_header(bytes, path);
    const size_t want = h.pixel_offset + size_t(h.width) * size_t(h.height);
    if (bytes.size() < want) file.read_into(bytes, want - bytes.size());
    return parse_pgm(bytes, path);
}

} // namespace gap8::ref
