// The whole instruction table: RV32IMC + Zicsr, then Xpulpv2 / Xgap8. Concatenated once;
// the RV32 entries keep their indices, so a Decoded's spec index means the same either way.
#include <vector>

#include "sim/isa/isa_table.h"

namespace gap8 {

std::span<const InsnSpec> isa_table() {
    static const std::vector<InsnSpec> table = [] {
        std::vector<InsnSpec> t(rv32_insns().begin(), rv32_insns().end());
        t.insert(t.end(), xpulp_insns().begin(), xpulp_insns().end());
        return t;
    }();
    return table;
}

} // namespace gap8
