#pragma once
// The profile of a whole SoC (`--profile`): one CoreProfile per core (the FC's, then the cluster's), their
// functions from the ELF, and, in `run`, the same per layer: the layer pad's edges are marks, at which every
// core's per-function costs are read (as the layer markers read the registry), and a layer's costs are the
// difference of its two marks, summed over the frames.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/gap8/soc.h"
#include "sim/core/code_regions.h"
#include "sim/loader/elf.h"
#include "sim/profile/core_profile.h"
#include "sim/profile/function_table.h"

namespace gap8::profile {

class Profile {
  public:
    /// Profiles every core of `soc` (they must outlive it) with the functions of `image`.
    Profile(Gap8Soc& soc, const loader::ElfImage& image);
    Profile(const Profile&) = delete;
    Profile& operator=(const Profile&) = delete;

    const FunctionTable& functions() const { return functions_; }
    /// The FC's, then cluster core 0's, 1's, ...: the tracers to install.
    std::vector<std::unique_ptr<CoreProfile>>& cores() { return cores_; }
    const std::vector<std::unique_ptr<CoreProfile>>& cores() const { return cores_; }

    /// Per layer (`run`): `layers` names per inference; the layer pad toggles at every boundary (layers + 1
    /// edges per inference). `regions` (the runner's code regions) give each layer's view by region.
    void set_layers(std::vector<std::string> layers, std::vector<CodeRegionSpec> regions);
    /// A layer-pad edge at `at`: every core's costs are read there.
    void on_layer_edge(TimePs at);
    const std::vector<std::string>& layer_names() const { return layer_names_; }
    /// Layer k's costs: [core][function], summed over every inference whose layer k ended.
    const std::vector<std::vector<Cost>>& layer(std::size_t k) const { return layers_[k]; }
    /// The region of each function (index into region_names()), for the layers' view by region.
    const std::vector<uint8_t>& function_regions() const { return function_regions_; }
    const std::vector<std::string>& region_names() const { return region_names_; }

  private:
    FunctionTable functions_;
    std::vector<std::unique_ptr<CoreProfile>> cores_;
    std::vector<std::string> layer_names_;
    std::vector<std::vector<std::vector<Cost>>> layers_; ///< [layer][core][function]
    std::vector<std::vector<Cost>> last_edge_;           ///< [core][function] at the last edge
    std::size_t edges_ = 0;
    std::vector<uint8_t> function_regions_;
    std::vector<std::string> region_names_;
};

} // namespace gap8::profile
