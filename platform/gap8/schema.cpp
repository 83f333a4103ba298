#include "platform/gap8/schema.h"

#include <vector>

#include "platform/gap8/param_decls.h"

namespace gap8 {

std::span<const config::Param> schema() {
    // Views into param_decls(), which is built once and never changes.
    static const std::vector<config::Param> params = [] {
        std::vector<config::Param> out;
        for (const ParamDecl& d : param_decls())
            out.push_back({.path = d.path,
                           .type = d.type,
                           .min = d.min,
                           .max = d.max,
                           .doc = d.doc,
                           .power_of_two = d.power_of_two});
        return out;
    }();
    return params;
}

} // namespace gap8
