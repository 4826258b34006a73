// The oracle of case `cantilever-disc` (case.cpp has the case card): the Euler-Bernoulli
// cantilever carrying the disc as a tip mass M = m, under its weight P = m g applied suddenly
// at t = 0 (oracles/beam/cantilever_tip_mass). The disc moves with the tip, so the contact
// force is F = m (g - w''(L, t)) (w downward), F(0) = 0 as the series' w''(L, 0) -> P / M.
// Sampled at the coupled run's EFG steps (the peak is the largest sample); the crossing of
// m g is refined by Brent on the continuous series.
#include "cases/cantilever_disc/case.hpp"

#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_tip_mass.hpp"
#include "oracles/common/brent_root.hpp"

#include <cmath>

namespace demefg::cases {

CantileverDiscOracle cantilever_disc_oracle(const CantileverDiscSetup& s, int modes) {
    oracle::BeamSection beam;
    beam.length = s.beam.length;
    beam.youngs_modulus = s.beam.youngs_modulus;
    beam.shear_modulus = s.beam.youngs_modulus / (2.0 * (1.0 + s.beam.poisson_ratio));
    beam.density = s.beam.density;
    beam.area = s.beam.depth * s.beam.thickness;
    beam.second_moment = s.beam.thickness * std::pow(s.beam.depth, 3) / 12.0;
    beam.shear_coefficient = oracle::rectangular_shear_coefficient(s.beam.poisson_ratio);
    const double m = s.disc_mass(), weight = s.disc_weight();
    auto force = [&](double t) {
        return m * (s.gravity - oracle::tip_mass_step_acceleration(beam, m, weight, t, modes));
    };
    CantileverDiscOracle o;
    o.first_period = 2.0 * M_PI / oracle::tip_mass_cantilever_frequencies(beam, m, 1)[0];
    o.history.name = "cantilever_disc_oracle_history";
    o.history.columns = {"time", "tip_deflection", "contact_force"};
    const long steps = std::lround(s.end_time / s.efg_time_step);
    std::vector<double> times;
    for (long n = 1; n <= steps; ++n)
        times.push_back(double(n) * s.efg_time_step);
    const auto history = oracle::tip_mass_step_history(beam, m, weight, times, modes);
    double previous = force(0.0);
    for (std::size_t n = 0; n < times.size(); ++n) {
        const double t = times[n], w = history.deflection[n];
        const double f = m * (s.gravity - history.acceleration[n]);
        o.history.add_row({t, w, f});
        o.tip_deflection_max = std::max(o.tip_deflection_max, w);
        if (f > o.peak_contact_force) {
            o.peak_contact_force = f;
            o.time_of_peak = t;
        }
        if (o.time_force_equals_weight == 0.0 && previous < weight && f >= weight)
            o.time_force_equals_weight = oracle::detail::brent_root(
                [&](double x) { return force(x) - weight; }, t - s.efg_time_step, t,
                "cantilever-disc oracle: force = weight");
        previous = f;
    }
    return o;
}

} // namespace demefg::cases
