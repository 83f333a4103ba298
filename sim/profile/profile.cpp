#include "sim/profile/profile.h"

#include "platform/gap8/elf_code_regions.h"

namespace gap8::profile {

namespace {

std::vector<FunctionRange> ranges_of(const loader::ElfImage& image) {
    std::vector<FunctionRange> v;
    for (const CodeFunction& f : code_functions(image))
        v.push_back({f.name, f.lo, f.hi});
    return v;
}

} // namespace

Profile::Profile(Gap8Soc& soc, const loader::ElfImage& image) : functions_(ranges_of(image)) {
    cores_.push_back(std::make_unique<CoreProfile>("fc", soc.fc_probe(), functions_));
    Cluster& cl = soc.cluster();
    for (uint32_t i = 0; i < cl.cores(); ++i)
        cores_.push_back(std::make_unique<CoreProfile>(cl.core(i).name(), cl.probe(i), functions_));
}

void Profile::set_layers(std::vector<std::string> layers, std::vector<CodeRegionSpec> regions) {
    layer_names_ = std::move(layers);
    layers_.assign(layer_names_.size(),
                   std::vector<std::vector<Cost>>(cores_.size(), std::vector<Cost>(functions_.size())));
    // The same rule as the code regions: a function belongs to the region of the longest prefix of its name.
    region_names_ = {"other"};
    for (const CodeRegionSpec& r : regions)
        region_names_.push_back(r.name);
    function_regions_.assign(functions_.size(), 0);
    for (uint32_t f = 1; f < functions_.size(); ++f) {
        std::size_t best = 0;
        for (std::size_t r = 0; r < regions.size(); ++r)
            for (const std::string& prefix : regions[r].prefixes)
                if (functions_.name(f).starts_with(prefix) && prefix.size() > best) {
                    best = prefix.size();
                    function_regions_[f] = uint8_t(r + 1);
                }
    }
}

void Profile::on_layer_edge(TimePs at) {
    if (layer_names_.empty()) return;
    std::vector<std::vector<Cost>> now;
    for (const auto& c : cores_)
        now.push_back(c->by_function(at));
    const std::size_t per_frame = layer_names_.size() + 1, k = edges_ % per_frame;
    if (k > 0)
        for (std::size_t c = 0; c < now.size(); ++c)
            for (std::size_t f = 0; f < now[c].size(); ++f) {
                Cost d = now[c][f];
                d.subtract(last_edge_[c][f]);
                layers_[k - 1][c][f].add(d);
            }
    last_edge_ = std::move(now);
    ++edges_;
}

} // namespace gap8::profile
