// The instruction table's power-class column: every entry has one, the choices documented at
// PowerClass hold for the instructions named there, and the decoder carries it into Decoded.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <string_view>

#include "sim/isa/decoder.h"
#include "sim/isa/isa_table.h"
#include "sim/isa/power_class.h"

using namespace gap8;

namespace {

/// The entry called `name`, printed as `print` (several forms share a mnemonic, e.g. p.sw).
const InsnSpec& entry(std::string_view name, Print print) {
    for (const InsnSpec& s : isa_table())
        if (s.name == name && s.print == print) return s;
    FAIL("no table entry " << name);
    return isa_table()[0];
}

/// The entry called `name` when only one form has that mnemonic.
const InsnSpec& entry(std::string_view name) {
    const InsnSpec* found = nullptr;
    for (const InsnSpec& s : isa_table())
        if (s.name == name) {
            REQUIRE(found == nullptr); // ambiguous: say the print form
            found = &s;
        }
    REQUIRE(found != nullptr);
    return *found;
}

std::string power_of(std::string_view name) { return power_class_name(entry(name).power); }

} // namespace

TEST_CASE("power class: every entry has a valid one, and every class is used", "[isa][power]") {
    std::set<PowerClass> used;
    for (const InsnSpec& s : isa_table()) {
        INFO(s.name);
        CHECK(s.power < PowerClass::Count);
        used.insert(s.power);
    }
    CHECK(used.size() == static_cast<size_t>(PowerClass::Count));
}

TEST_CASE("power class: names are distinct, Count has none", "[isa][power]") {
    std::set<std::string> names;
    for (int i = 0; i < static_cast<int>(PowerClass::Count); ++i)
        names.insert(power_class_name(static_cast<PowerClass>(i)));
    CHECK(names.size() == static_cast<size_t>(PowerClass::Count));
    CHECK(names.count("?") == 0);
    CHECK(std::string(power_class_name(PowerClass::Count)) == "?");
    CHECK(std::string(power_class_name(PowerClass::SimdDot)) == "simd_dot");
}

TEST_CASE("power class: the documented choices", "[isa][power]") {
    CHECK(power_of("add") == "alu");
    CHECK(power_of("p.clip") == "alu");
    CHECK(power_of("mul") == "mul");
    CHECK(power_of("mulh") == "mul");
    CHECK(power_of("mulhu") == "mul");
    CHECK(power_of("p.mulsN") == "mul");
    CHECK(power_of("div") == "div");
    CHECK(power_of("remu") == "div");
    CHECK(power_of("lw") == "load");
    CHECK(power_of("c.lwsp") == "load");
    CHECK(std::string(power_class_name(entry("p.lw", Print::RdImmRs1Inc).power)) == "load");
    CHECK(power_of("p.elw") == "load");
    CHECK(power_of("sw") == "store");
    CHECK(std::string(power_class_name(entry("p.sw", Print::Rs2ImmRs1Inc).power)) == "store");
    CHECK(std::string(power_class_name(entry("p.sw", Print::Rs2Rs3Rs1).power)) == "store");
    CHECK(power_of("beq") == "branch");
    CHECK(power_of("p.bneimm") == "branch");
    CHECK(power_of("jal") == "branch");
    CHECK(power_of("c.jr") == "branch");
    CHECK(power_of("mret") == "branch");
    CHECK(power_of("ecall") == "branch");
    CHECK(power_of("c.ebreak") == "branch");
    CHECK(power_of("fence.i") == "branch");
    CHECK(power_of("fence") == "alu");
    CHECK(power_of("wfi") == "alu");
    CHECK(power_of("p.mac") == "mac");
    CHECK(power_of("p.macsN") == "mac");
    CHECK(power_of("pv.sdotsp.b") == "simd_dot");
    CHECK(power_of("pv.dotup.sci.h") == "simd_dot");
    CHECK(power_of("pv.add.h") == "simd");
    CHECK(power_of("pv.shuffle2.b") == "simd");
    CHECK(power_of("csrrw") == "csr");
    CHECK(power_of("csrrci") == "csr");
    CHECK(power_of("lp.setup") == "hwloop");
    CHECK(power_of("lp.counti") == "hwloop");
}

TEST_CASE("power class: the dot products are SimdDot, every other pv.* Simd", "[isa][power]") {
    int dots = 0;
    for (const InsnSpec& s : isa_table()) {
        if (!s.name.starts_with("pv.")) continue;
        INFO(s.name);
        bool dot = s.name.starts_with("pv.dot") || s.name.starts_with("pv.sdot");
        CHECK(s.power == (dot ? PowerClass::SimdDot : PowerClass::Simd));
        dots += dot;
    }
    CHECK(dots == 6 * 6); // dotup, dotusp, dotsp, sdotup, sdotusp, sdotsp, each in six forms
}

TEST_CASE("power class: only the overrides differ from the timing class's default", "[isa][power]") {
    const std::set<std::string_view> overrides = {"ecall", "ebreak", "c.ebreak", "mret", "p.mulsN"};
    for (const InsnSpec& s : isa_table()) {
        INFO(s.name);
        bool dot = s.name.starts_with("pv.dot") || s.name.starts_with("pv.sdot");
        CHECK((s.power != default_power_class(s.timing)) == (dot || overrides.count(s.name) > 0));
    }
}

TEST_CASE("power class: decode carries the entry's class into Decoded", "[isa][power]") {
    auto table = isa_table();
    int checked = 0;
    for (size_t i = 0; i < table.size(); ++i) {
        Decoded d = decode(table[i].match);
        if (d.spec != i) continue; // a reserved operand (c.lui 0) or a more specific entry nesting inside
        INFO(table[i].name);
        CHECK(d.power == table[i].power);
        ++checked;
    }
    CHECK(checked > static_cast<int>(table.size()) * 9 / 10);
    CHECK(decode(0x00000033).power == PowerClass::Alu); // add x0, x0, x0
}
