#pragma once
// The steps of parse_elf, one file each; all throw ElfError through FileBytes::fail.
#include "sim/loader/elf.h"
#include "sim/loader/file_bytes.h"

#include <elf.h>
#include <vector>

namespace gap8::loader {

/// Checks magic, class, byte order, version, machine and type; returns the file header.
Elf32_Ehdr read_header(const FileBytes& file);
/// The PT_LOAD segments with a non-zero memory size; throws if there is none.
std::vector<Segment> read_segments(const FileBytes& file, const Elf32_Ehdr& header);
/// Functions, objects and labels from .symtab, sorted by value; empty if the file has no symbol table.
std::vector<Symbol> read_symbols(const FileBytes& file, const Elf32_Ehdr& header);

} // namespace gap8::loader
