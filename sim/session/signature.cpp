#include "sim/session/signature.h"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace gap8::session {

SignatureRange signature_range(const loader::ElfImage& image) {
    auto begin = image.symbol("begin_signature"), end = image.symbol("end_signature");
    if (!begin || !end)
        throw std::runtime_error(image.path + ": no begin_signature/end_signature symbols for --signature");
    if (*end < *begin)
        throw std::runtime_error(fmt::format("{}: end_signature 0x{:08x} is below begin_signature 0x{:08x}",
                                             image.path, *end, *begin));
    return {*begin, *end};
}

void write_signature(trace::AtomicFile& out, SignatureRange range, const loader::ElfImage& image, Bus& bus) {
    std::string text;
    for (uint32_t a = range.begin; a < range.end; a += 4) {
        uint32_t w = 0;
        if (!bus.peek(a, 4, w))
            throw std::runtime_error(
                fmt::format("{}: signature word at 0x{:08x} is not in RAM", image.path, a));
        text += fmt::format("{:08x}\n", w);
    }
    out.write(text);
    out.commit();
}

} // namespace gap8::session
