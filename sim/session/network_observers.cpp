#include "sim/session/network_observers.h"

#include "kernels/run/power_run.h"

namespace gap8::session {

std::shared_ptr<RunObservers> network_observers(run::RunSpec& spec, const ObserverRequest& request) {
    auto observers = std::make_shared<RunObservers>(request);
    RunObservers* o = observers.get();
    const power::PowerParams params = spec.power;
    spec.observers = [o, params](Gap8Soc& soc, const loader::ElfImage& runner, const net::Network& net) {
        o->own_power = std::make_unique<power::PowerModel>(params, run::power_point(soc), soc.activity());
        o->attach(soc, runner, o->own_power.get());
        std::vector<std::string> names;
        for (const net::Layer& l : net.layers)
            names.push_back(l.name);
        o->set_layers(names, run::runner_code_regions());
        return [o](TimePs end) { o->finish_noexcept(end); };
    };
    return observers;
}

} // namespace gap8::session
