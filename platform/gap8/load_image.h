#pragma once
// Puts a checked ELF image into the RAMs an initiator's bus maps (the FC's): every segment is checked
// first, so that a program that does not fit is not half loaded. Gap8Soc::load uses it; the ELF loader's
// fuzz target too, on a bus with the default memories.
#include <stdexcept>
#include <string>

#include "sim/loader/elf.h"
#include "sim/mem/bus.h"

namespace gap8 {

/// A program that does not fit the memory map; the message names the file, the segment or symbol, the
/// addresses and the memories there are.
class LoadError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Checks every segment against the RAM regions of `bus` and the `tohost` symbol (if any) against its
/// writable RAM, then copies the segments' file bytes, zero-fills the rest of each, and arms tohost.
/// Throws LoadError, having written nothing, if anything does not fit.
void load_image(Bus& bus, const loader::ElfImage& image);

/// The RAM regions of `bus` as "rom 0x1a000000..0x1a002000, l2 ...", for messages.
std::string ram_regions_text(const Bus& bus);

} // namespace gap8
