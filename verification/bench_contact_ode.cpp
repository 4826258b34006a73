// Benchmark (label bench; never run by default): the cost of one call of the one-contact
// ODE oracle (CVODE, rtol 1e-12) for the thesis drop (§4.2.2) under three laws -- linear
// viscous, Hertz elastic, Hertz viscous -- as the restitution studies call it. Prints the
// time per call and the restitution coefficient; asserts nothing about time.
#define BOOST_TEST_MODULE bench_contact_ode
#include <boost/test/unit_test.hpp>

#include "cases/framework/settings.hpp"
#include "cases/restitution/case.hpp"

#include <chrono>
#include <cstdio>

using namespace demefg::cases;

BOOST_AUTO_TEST_CASE(contact_ode_call_time) {
    constexpr int repetitions = 100;
    const std::pair<const char*, Settings> laws[] = {
        {"linear viscous full", {{"model", "linear"}, {"damping_ratio", 0.3}}},
        {"Hertz elastic full", {{"model", "hertz"}, {"damping_ratio", 0.0}}},
        {"Hertz viscous full", {{"model", "hertz"}, {"damping_ratio", 0.3}}},
    };
    std::printf("%-22s %14s %12s\n", "law", "us per call", "e");
    for (const auto& [label, settings] : laws) {
        const RestitutionSetup setup = restitution_setup(with(restitution_parameters(), settings));
        double e = run_restitution_oracle(setup).restitution_coefficient; // warm-up
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repetitions; ++i)
            e = run_restitution_oracle(setup).restitution_coefficient;
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count() /
            repetitions;
        std::printf("%-22s %14.1f %12.9f\n", label, us, e);
        BOOST_TEST(e > 0.0); // the oracle answered (not a timing assertion)
    }
}
