// Power keys that are each in range but add up to a power no GAP8 draws are warned about (power_config.h:
// power_sum_warnings), and the built-in coefficients are not.
#include <catch2/catch.hpp>

#include "sim/power/power_config.h"

using namespace gap8;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("power_sum: the built-in keys add up to a GAP8's power, without a warning", "[power]") {
    const power::PowerParams& p = power::default_power_params();
    for (const power::PowerSumPoint& at : {power::PowerSumPoint{}, power::PowerSumPoint{1.0, 1.0, 50, 100}}) {
        const power::PowerSum s = power::power_sum(p, at);
        INFO("FC " << at.fc_mhz << " MHz, cluster " << at.cl_mhz << " MHz: " << s.total_mW() << " mW");
        CHECK(s.total_mW() > 10);   // a dearest-everything bound: above what a network draws (tens of mW)
        CHECK(s.total_mW() < 1000); // and far from the warning
        CHECK(power::power_sum_warnings(p, at).empty());
    }
    // The parts, by hand at 1.2 V, 250 / 175 MHz: leakage 726.3 uW (SoC) and 8 x 30 + 16 x 17.07 + 85.8 uW.
    const power::PowerSum s = power::power_sum(p, {});
    CHECK(s.fc_leakage_mW == Approx(0.7263));
    CHECK(s.cl_leakage_mW == Approx(0.59892));
}

TEST_CASE("power_sum_warnings: keys each in range adding up to 3e14 mW", "[power]") {
    config::Config cfg = power::default_power_config();
    // Both in their ranges (0.5 ... 1.5 V, 0.05 ... 10 V): leakage at 1.2 V is then 10^14 x its 0.5 V value.
    cfg.apply_override("power.reference_vdd_v=0.5");
    cfg.apply_override("power.leakage.volts_per_decade=0.05");
    const power::PowerParams p = power::load_power_params(cfg);
    const power::PowerSum s = power::power_sum(p, {});
    CHECK(s.total_mW() == Approx(3.18e14).epsilon(0.01));
    const std::vector<std::string> w = power::power_sum_warnings(p, {});
    REQUIRE(w.size() == 1);
    CHECK_THAT(
        w[0],
        StartsWith("the power keys add up to 3.18e+14 mW at FC 250 MHz 1.20 V, cluster 175 MHz 1.20 V") &&
            Contains("more than 9604 mW, 100 x GAP8's 96 mW vendor peak"));
    // At the threshold's edge: a dynamic scale that lifts the built-in keys just past 9.6 W warns, just below
    // does not.
    power::PowerParams q = power::default_power_params();
    const double base = power::power_sum(q, {}).total_mW();
    const double leak = power::power_sum(q, {}).fc_leakage_mW + power::power_sum(q, {}).cl_leakage_mW;
    const double scale_at_limit = q.dynamic_scale * (power::k_power_sum_warn_mW - leak) / (base - leak);
    q.dynamic_scale = scale_at_limit * 1.001;
    CHECK(power::power_sum_warnings(q, {}).size() == 1);
    q.dynamic_scale = scale_at_limit * 0.999;
    CHECK(power::power_sum_warnings(q, {}).empty());
}
