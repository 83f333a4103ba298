#include "platform/gap8/schema.h"

#include <array>

namespace gap8 {
namespace {

using config::Param;
using config::Type;

constexpr double k_u32_max = 4294967295.0;
constexpr double k_max_latency_cycles = 1000; // far beyond any GAP8 path (gap8.md A5: at most 13)
constexpr double k_max_instr_cycles = 100;    // the slowest RI5CY instruction is div by zero, 35

constexpr Param uint_param(std::string_view path, double min, double max, std::string_view doc) {
    return {.path = path, .type = Type::UInt, .min = min, .max = max, .doc = doc};
}
constexpr Param pow2_param(std::string_view path, double min, double max, std::string_view doc) {
    return {.path = path, .type = Type::UInt, .min = min, .max = max, .doc = doc, .power_of_two = true};
}
constexpr Param mhz_param(std::string_view path, std::string_view doc) {
    return {.path = path, .type = Type::Double, .min = 1, .max = 1000, .doc = doc};
}
constexpr Param bool_param(std::string_view path, std::string_view doc) {
    return {.path = path, .type = Type::Bool, .doc = doc};
}
constexpr Param base(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_u32_max, doc);
}
constexpr Param size(std::string_view path, std::string_view doc) {
    return uint_param(path, 1, k_u32_max, doc);
}
constexpr Param latency(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_max_latency_cycles, doc);
}
constexpr Param cycles(std::string_view path, std::string_view doc) {
    return uint_param(path, 1, k_max_instr_cycles, doc);
}
constexpr Param stall(std::string_view path, std::string_view doc) {
    return uint_param(path, 0, k_max_instr_cycles, doc);
}

// Docs are one line: meaning, unit, source (configs/gap8.yaml has the longer story).
constexpr std::array k_schema = {
    mhz_param("clocks.fc_mhz", "FC / SoC clock, MHz; [SDK] max 250 at 1.2 V (A10)"),
    mhz_param("clocks.cl_mhz", "cluster clock, MHz; [SDK] max 175 at 1.2 V (A10)"),

    base("memory.rom.base", "boot ROM base address; [CFG] gap.json (A3)"),
    size("memory.rom.size_bytes", "boot ROM size, bytes; [CFG] 8 KiB (A3)"),
    latency("memory.rom.latency_cycles", "extra FC cycles per ROM access; assumed = L2 path (ll_ico 8)"),
    base("memory.fc_tcdm.base", "FC TCDM base address; [ARCHI] memory_map.h (A3)"),
    size("memory.fc_tcdm.size_bytes",
         "FC TCDM size, bytes; [ARCHI] 16 KiB (SDK doc 8 KB; GVSoC window 64 KiB)"),
    latency("memory.fc_tcdm.latency_cycles",
            "extra FC cycles per FC TCDM access; [CFG] fc_data_ico latency 0"),
    base("memory.fc_tcdm.alias_base", "where the FC also sees its TCDM; [CFG] fc_ico/alias (A3)"),
    base("memory.l2.base", "L2 base address; [ARCHI] [CFG] (A3)"),
    size("memory.l2.size_bytes", "L2 size, bytes; [ARCHI] ARCHI_L2_SIZE 512 KiB (A2)"),
    latency("memory.l2.latency_cycles",
            "extra FC cycles per L2 data access; [CFG] ll_ico -> l2 latency 8 (A5)"),

    base("periph.stdout.base", "virtual stdout (GVSoC) base address; [CFG] (A3)"),
    size("periph.stdout.size_bytes", "virtual stdout window, bytes; [CFG] (A3)"),
    latency("periph.stdout.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.soc_ctrl.base", "APB SoC control base address; [CFG] (A3)"),
    size("periph.soc_ctrl.size_bytes", "APB SoC control window, bytes; [CFG] (A3)"),
    latency("periph.soc_ctrl.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.gpio.base", "GPIO base address; [CFG] [ARCHI] (A3)"),
    size("periph.gpio.size_bytes", "GPIO window, bytes; [CFG] (A3)"),
    latency("periph.gpio.latency_cycles", "extra FC cycles per access; [CFG] apb_ico latency 8 (A5)"),
    base("periph.fc_timer.base", "FC timer base address; [ARCHI] [CFG] (A3)"),
    size("periph.fc_timer.size_bytes",
         "FC timer window, bytes; derived: FC event unit starts 0x400 later (A3)"),
    latency("periph.fc_timer.latency_cycles",
            "extra FC cycles per access; FC-private, fc_ico router default 0"),

    uint_param("fc.cluster_id", 0, 63,
               "FC cluster ID (6 bits of the stdout offset); [ARCHI] ARCHI_FC_CID 32 (A1)"),
    uint_param("fc.core_id", 0, 15, "FC core ID (4 bits of the stdout offset); [SDK-doc] 0 (A1)"),
    bool_param("fc.icache.enabled", "FC instruction cache on; [CFG] the FC has an icache (A2)"),
    pow2_param("fc.icache.size_bytes", 16, 1 << 20,
               "FC icache size, bytes; [CFG] 1 KiB ([SDK-doc] says 4 KB)"),
    pow2_param("fc.icache.ways", 1, 64, "FC icache associativity, ways; [CFG] nb_ways 4 (A2)"),
    pow2_param("fc.icache.line_bytes", 4, 1024, "FC icache line, bytes; [CFG] 16 (A2)"),
    latency("fc.icache.refill_latency_cycles",
            "FC cycles a miss stalls fetch; derived: fc_fetch_ico 5 + L2 8 (A5)"),

    cycles("fc.timing.alu_cycles", "ALU / integer instruction, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.mul_cycles", "mul, cycles; [CV32] 1 (GVSoC: 2 if the result is used next) (B1)"),
    cycles("fc.timing.mulh_cycles", "mulh/mulhsu/mulhu, cycles; [CV32] [GVP] 5 (B1)"),
    cycles("fc.timing.div_base_cycles", "div/rem, cycles before adding clz(divisor); [CV32] [GVP] 3 (B1)"),
    cycles("fc.timing.div_by_zero_cycles", "div/rem by zero, cycles; [CV32] [GVP] 35 (B1)"),
    cycles("fc.timing.load_cycles", "aligned load, cycles (plus the region latency); [CV32] [GVP] 1 (B1)"),
    cycles("fc.timing.store_cycles", "aligned store, cycles (plus the region latency); [CV32] 1 (B1)"),
    stall("fc.timing.load_use_stall_cycles",
          "stall when the next instruction uses a load result; [CV32] [GVP] 1"),
    cycles("fc.timing.branch_taken_cycles", "taken branch, cycles; [CV32] [GVP] 3 (B1)"),
    cycles("fc.timing.branch_not_taken_cycles", "branch not taken, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.jal_cycles", "jal, cycles; [CV32] 2 (B1)"),
    cycles("fc.timing.jalr_cycles", "jalr, cycles; [CV32] 2 (jumps resolve in ID) (B1)"),
    stall("fc.timing.jalr_dependency_stall_cycles",
          "jalr stall if rs1 is written just before; [CV32] [GVP] 1"),
    cycles("fc.timing.csr_slow_cycles",
           "mstatus/mepc/mtvec/mcause/mcycle/minstret/... access, cycles; [CV32] 4"),
    cycles("fc.timing.csr_fast_cycles", "any other CSR access, cycles; [CV32] 1 (B1)"),
    cycles("fc.timing.fence_i_cycles", "fence.i, cycles; [CV32] 2 (B1)"),
    cycles("fc.timing.system_cycles", "ecall/ebreak/mret/wfi/fence, cycles; assumed 1 (not in B1)"),
    cycles("fc.timing.unaligned_target_cycles",
           "extra cycles when a jump, taken branch or mret lands on a 32-bit instruction that is not word aligned; "
           "[CV32] jal 2 -> 3, taken branch 3 -> 4 (B1)"),
};

} // namespace

std::span<const config::Param> schema() { return k_schema; }

} // namespace gap8
