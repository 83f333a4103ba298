#include "sim/isa/power_class.h"

#include <iterator>

namespace gap8 {

namespace {

constexpr const char* kNames[] = {"alu", "mul",      "div",  "load", "store", "branch",
                                  "mac", "simd_dot", "simd", "csr",  "hwloop"};
static_assert(std::size(kNames) == static_cast<std::size_t>(PowerClass::Count));

} // namespace

const char* power_class_name(PowerClass c) {
    auto i = static_cast<std::size_t>(c);
    return i < std::size(kNames) ? kNames[i] : "?";
}

} // namespace gap8
