#pragma once
// The profile's files (columns in sim/profile/README.md): the table (tab-separated: scope, core, kind,
// name, cycles, instructions, cycles by cause) and the folded call stacks (one line per stack:
// `core;outer;...;inner CYCLES`, the format flamegraph.pl, inferno and speedscope read), and the top
// functions exec prints.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/engine/time.h"
#include "sim/profile/profile.h"

namespace gap8::profile {

/// The table's column names, tab-separated, without the newline.
std::string table_header();
/// The table: the whole run (`all`) per core and function, then, with layers, each layer per core by
/// function and by region. Rows of 0 cycles and 0 instructions are left out; costs as of `end`.
void write_table(std::FILE* out, const Profile& profile, TimePs end);
/// The folded stacks of every core as of `end`, cycles as the value; stacks of 0 cycles left out.
void write_folded(std::FILE* out, const Profile& profile, TimePs end);

struct TopFunction {
    std::string name;
    uint64_t cycles = 0, instructions = 0; ///< summed over the cores
    uint64_t stall_cycles = 0, sleep_cycles = 0;
};
/// The `n` functions of most cycles over every core, most first.
std::vector<TopFunction> top_functions(const Profile& profile, TimePs end, std::size_t n);

} // namespace gap8::profile
