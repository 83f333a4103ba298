#pragma once
// The binary PGM reader (netpbm's P5 format, 8-bit): its header parser and an entry on bytes, shared by the
// file reader and the fuzz target (tests/fuzz/pgm_reader_fuzz.cpp).
#include <cstddef>
#include <string>
#include <string_view>

#include "kernels/ref/tensor.h"

namespace gap8::ref {

/// Largest width and height accepted: a declared size above it is refused before anything is allocated
/// (the network takes 200x200; the Himax camera frame is 324x244).
constexpr int kMaxPgmSide = 4096;
/// Largest header accepted (magic, sizes, maxval and '#' comments), so that a reader reads a bounded prefix.
constexpr size_t kMaxPgmHeaderBytes = 65536;

struct PgmHeader {
    int width = 0, height = 0, maxval = 0;
    size_t pixel_offset = 0; ///< byte offset of the first pixel (after maxval's single whitespace byte)
};

/// Parses a P5 header as netpbm does: "P5", width, height and maxval as decimal numbers separated by
/// whitespace (space, tab, CR, LF), a '#' comment anywhere before the raster running to the end of its line
/// (it counts as that line end), one whitespace byte after maxval. Only maxval 255 is accepted. Throws
/// std::runtime_error "<name>: PGM header, byte <offset>: expected <what>, found <byte, escaped>".
PgmHeader parse_pgm_header(std::string_view bytes, const std::string& name);

/// parse_pgm_header, then the width*height pixel bytes that follow it (trailing bytes are ignored, as netpbm
/// reads the first image of a stream). Truncated pixels throw std::runtime_error naming `name`, the offset
/// and both counts.
Tensor parse_pgm(std::string_view bytes, const std::string& name);

/// Reads a binary PGM file through parse_pgm, reading no more than the header limit plus the pixels the
/// header declares. A directory, a missing or unreadable file throws std::runtime_error naming the file
/// and the reason.
Tensor read_pgm(const std::string& path);

} // namespace gap8::ref
