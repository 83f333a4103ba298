// RV32I, M, C (every RV32 compressed form) and Zicsr, plus the machine-mode
// system instructions. Encodings: The RISC-V Instruction Set Manual, Vol. I
// (unprivileged, 20191213) and Vol. II (privileged, 20211203).
#include <array>

#include "sim/isa/exec_rv32i.h"
#include "sim/isa/exec_rv32m.h"
#include "sim/isa/exec_zicsr.h"
#include "sim/isa/isa_table.h"

namespace gap8 {

namespace {

using F = Fmt;
using P = Print;
using T = TimingClass;
using PC = PowerClass; // given only where it differs from default_power_class(timing)
namespace x = exec;

constexpr uint32_t kR = 0xFE00707F, kI = 0x0000707F, kU = 0x0000007F, kExact = 0xFFFFFFFF;
constexpr uint32_t kC3 = 0xE003; // compressed: funct3 + quadrant

constexpr auto kTable = std::to_array<InsnSpec>({
    // ---- RV32I ----
    {"lui", 0x00000037, kU, F::U, P::RdUpper, x::lui, T::Alu},
    {"auipc", 0x00000017, kU, F::U, P::RdUpper, x::auipc, T::Alu},
    {"jal", 0x0000006F, kU, F::J, P::RdTarget, x::jal, T::Jal},
    {"jalr", 0x00000067, kI, F::I, P::RdImmRs1, x::jalr, T::Jalr},
    {"beq", 0x00000063, kI, F::B, P::Rs1Rs2Target, x::beq, T::Branch},
    {"bne", 0x00001063, kI, F::B, P::Rs1Rs2Target, x::bne, T::Branch},
    {"blt", 0x00004063, kI, F::B, P::Rs1Rs2Target, x::blt, T::Branch},
    {"bge", 0x00005063, kI, F::B, P::Rs1Rs2Target, x::bge, T::Branch},
    {"bltu", 0x00006063, kI, F::B, P::Rs1Rs2Target, x::bltu, T::Branch},
    {"bgeu", 0x00007063, kI, F::B, P::Rs1Rs2Target, x::bgeu, T::Branch},
    {"lb", 0x00000003, kI, F::I, P::RdImmRs1, x::lb, T::Load},
    {"lh", 0x00001003, kI, F::I, P::RdImmRs1, x::lh, T::Load},
    {"lw", 0x00002003, kI, F::I, P::RdImmRs1, x::lw, T::Load},
    {"lbu", 0x00004003, kI, F::I, P::RdImmRs1, x::lbu, T::Load},
    {"lhu", 0x00005003, kI, F::I, P::RdImmRs1, x::lhu, T::Load},
    {"sb", 0x00000023, kI, F::S, P::Rs2ImmRs1, x::sb, T::Store},
    {"sh", 0x00001023, kI, F::S, P::Rs2ImmRs1, x::sh, T::Store},
    {"sw", 0x00002023, kI, F::S, P::Rs2ImmRs1, x::sw, T::Store},
    {"addi", 0x00000013, kI, F::I, P::RdRs1Imm, x::addi, T::Alu},
    {"slti", 0x00002013, kI, F::I, P::RdRs1Imm, x::slti, T::Alu},
    {"sltiu", 0x00003013, kI, F::I, P::RdRs1Imm, x::sltiu, T::Alu},
    {"xori", 0x00004013, kI, F::I, P::RdRs1Imm, x::xori, T::Alu},
    {"ori", 0x00006013, kI, F::I, P::RdRs1Imm, x::ori, T::Alu},
    {"andi", 0x00007013, kI, F::I, P::RdRs1Imm, x::andi, T::Alu},
    {"slli", 0x00001013, kR, F::IShift, P::RdRs1Imm, x::slli, T::Alu},
    {"srli", 0x00005013, kR, F::IShift, P::RdRs1Imm, x::srli, T::Alu},
    {"srai", 0x40005013, kR, F::IShift, P::RdRs1Imm, x::srai, T::Alu},
    {"add", 0x00000033, kR, F::R, P::RdRs1Rs2, x::add, T::Alu},
    {"sub", 0x40000033, kR, F::R, P::RdRs1Rs2, x::sub, T::Alu},
    {"sll", 0x00001033, kR, F::R, P::RdRs1Rs2, x::sll, T::Alu},
    {"slt", 0x00002033, kR, F::R, P::RdRs1Rs2, x::slt, T::Alu},
    {"sltu", 0x00003033, kR, F::R, P::RdRs1Rs2, x::sltu, T::Alu},
    {"xor", 0x00004033, kR, F::R, P::RdRs1Rs2, x::xor_, T::Alu},
    {"srl", 0x00005033, kR, F::R, P::RdRs1Rs2, x::srl, T::Alu},
    {"sra", 0x40005033, kR, F::R, P::RdRs1Rs2, x::sra, T::Alu},
    {"or", 0x00006033, kR, F::R, P::RdRs1Rs2, x::or_, T::Alu},
    {"and", 0x00007033, kR, F::R, P::RdRs1Rs2, x::and_, T::Alu},
    {"fence", 0x0000000F, kI, F::None, P::None, x::fence, T::System},
    {"fence.i", 0x0000100F, kI, F::None, P::None, x::fence_i, T::FenceI},
    {"ecall", 0x00000073, kExact, F::None, P::None, x::ecall, T::System, kNoConstraint, PC::Branch},
    {"ebreak", 0x00100073, kExact, F::None, P::None, x::ebreak, T::System, kNoConstraint, PC::Branch},
    {"mret", 0x30200073, kExact, F::None, P::None, x::mret, T::System, kNoConstraint, PC::Branch},
    {"wfi", 0x10500073, kExact, F::None, P::None, x::wfi, T::System},
    // ---- Zicsr ----
    {"csrrw", 0x00001073, kI, F::Csr, P::RdCsrRs1, x::csrrw, T::Csr},
    {"csrrs", 0x00002073, kI, F::Csr, P::RdCsrRs1, x::csrrs, T::Csr},
    {"csrrc", 0x00003073, kI, F::Csr, P::RdCsrRs1, x::csrrc, T::Csr},
    {"csrrwi", 0x00005073, kI, F::CsrImm, P::RdCsrZimm, x::csrrwi, T::Csr},
    {"csrrsi", 0x00006073, kI, F::CsrImm, P::RdCsrZimm, x::csrrsi, T::Csr},
    {"csrrci", 0x00007073, kI, F::CsrImm, P::RdCsrZimm, x::csrrci, T::Csr},
    // ---- RV32M ----
    {"mul", 0x02000033, kR, F::R, P::RdRs1Rs2, x::mul, T::Mul},
    {"mulh", 0x02001033, kR, F::R, P::RdRs1Rs2, x::mulh, T::Mulh},
    {"mulhsu", 0x02002033, kR, F::R, P::RdRs1Rs2, x::mulhsu, T::Mulh},
    {"mulhu", 0x02003033, kR, F::R, P::RdRs1Rs2, x::mulhu, T::Mulh},
    {"div", 0x02004033, kR, F::R, P::RdRs1Rs2, x::div, T::Div},
    {"divu", 0x02005033, kR, F::R, P::RdRs1Rs2, x::divu, T::Div},
    {"rem", 0x02006033, kR, F::R, P::RdRs1Rs2, x::rem, T::Div},
    {"remu", 0x02007033, kR, F::R, P::RdRs1Rs2, x::remu, T::Div},
    // ---- RV32C, quadrant 0 ----
    {"c.addi4spn", 0x0000, kC3, F::CAddi4spn, P::RdRs1Imm, x::addi, T::Alu, kImmNonZero},
    {"c.lw", 0x4000, kC3, F::CLw, P::RdImmRs1, x::lw, T::Load},
    {"c.sw", 0xC000, kC3, F::CSw, P::Rs2ImmRs1, x::sw, T::Store},
    // ---- quadrant 1 ----
    {"c.nop", 0x0001, 0xFFFF, F::CNone, P::None, x::addi, T::Alu},
    {"c.addi", 0x0001, kC3, F::CAddi, P::RdImm, x::addi, T::Alu},
    {"c.jal", 0x2001, kC3, F::CJal, P::Target, x::jal, T::Jal},
    {"c.li", 0x4001, kC3, F::CLi, P::RdImm, x::addi, T::Alu},
    {"c.addi16sp", 0x6101, 0xEF83, F::CAddi16sp, P::RdImm, x::addi, T::Alu, kImmNonZero},
    {"c.lui", 0x6001, kC3, F::CLui, P::RdUpper, x::lui, T::Alu, kImmNonZero},
    {"c.srli", 0x8001, 0xFC03, F::CShift, P::RdImm, x::srli, T::Alu},
    {"c.srai", 0x8401, 0xFC03, F::CShift, P::RdImm, x::srai, T::Alu},
    {"c.andi", 0x8801, 0xEC03, F::CAndi, P::RdImm, x::andi, T::Alu},
    {"c.sub", 0x8C01, 0xFC63, F::CArith, P::RdRs2, x::sub, T::Alu},
    {"c.xor", 0x8C21, 0xFC63, F::CArith, P::RdRs2, x::xor_, T::Alu},
    {"c.or", 0x8C41, 0xFC63, F::CArith, P::RdRs2, x::or_, T::Alu},
    {"c.and", 0x8C61, 0xFC63, F::CArith, P::RdRs2, x::and_, T::Alu},
    {"c.j", 0xA001, kC3, F::CJ, P::Target, x::jal, T::Jal},
    {"c.beqz", 0xC001, kC3, F::CBranch, P::Rs1Target, x::beq, T::Branch},
    {"c.bnez", 0xE001, kC3, F::CBranch, P::Rs1Target, x::bne, T::Branch},
    // ---- quadrant 2 ----
    {"c.slli", 0x0002, 0xF003, F::CSlli, P::RdImm, x::slli, T::Alu},
    {"c.lwsp", 0x4002, kC3, F::CLwsp, P::RdImmRs1, x::lw, T::Load, kRdNonZero},
    {"c.jr", 0x8002, 0xF07F, F::CJr, P::Rs1, x::jalr, T::Jalr, kRs1NonZero},
    {"c.mv", 0x8002, 0xF003, F::CMv, P::RdRs2, x::add, T::Alu},
    {"c.ebreak", 0x9002, 0xFFFF, F::CNone, P::None, x::ebreak, T::System, kNoConstraint, PC::Branch},
    {"c.jalr", 0x9002, 0xF07F, F::CJalr, P::Rs1, x::jalr, T::Jalr, kRs1NonZero},
    {"c.add", 0x9002, 0xF003, F::CAdd, P::RdRs2, x::add, T::Alu},
    {"c.swsp", 0xC002, kC3, F::CSwsp, P::Rs2ImmRs1, x::sw, T::Store},
});

} // namespace

std::span<const InsnSpec> rv32_insns() { return kTable; }

} // namespace gap8
