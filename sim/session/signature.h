#pragma once
// The signature of a test program (Spike's +signature=): the words from begin_signature to end_signature,
// one per line as 8 hex digits.
#include <cstdint>

#include "sim/loader/elf.h"
#include "sim/mem/bus.h"
#include "sim/trace/atomic_file.h"

namespace gap8::session {

/// The signature's word range, found before the run so that a program without the symbols fails at once.
struct SignatureRange {
    uint32_t begin = 0, end = 0;
};

/// The range `image`'s symbols give; std::runtime_error naming the file when they are missing or reversed.
SignatureRange signature_range(const loader::ElfImage& image);

/// Writes the words of `range`, read through `bus`, into `out` and commits it; a word outside RAM is a
/// std::runtime_error naming its address.
void write_signature(trace::AtomicFile& out, SignatureRange range, const loader::ElfImage& image, Bus& bus);

} // namespace gap8::session
