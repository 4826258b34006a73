// The oracle of case `cantilever-disc` (case.cpp has the case card): the cantilever carrying
// the disc as a tip mass M = m under its weight P = m g applied suddenly at t = 0, by modal
// superposition, as a Timoshenko beam (oracles/beam/timoshenko_tip_mass: shear deformation and
// rotary inertia, the modes below the cut-off; the answer) and as an Euler-Bernoulli beam
// (oracles/beam/cantilever_tip_mass; the thesis's beam theory, eq. 6.63-6.64). The disc moves
// with the tip, so the contact force is F = m (g - w''(L, t)) (w downward), F(0) = 0 as the
// series' w''(L, 0) -> P / M. Sampled at the coupled run's EFG steps (the peaks are the
// largest samples); the crossing of m g is refined by Brent on the continuous series.
#include "cases/cantilever_disc/case.hpp"

#include "oracles/beam/cantilever_frequencies.hpp"
#include "oracles/beam/cantilever_tip_mass.hpp"
#include "oracles/beam/timoshenko_tip_mass.hpp"
#include "oracles/common/brent_root.hpp"

#include <cmath>

namespace demefg::cases {

oracle::BeamSection cantilever_disc_section(const CantileverEfgParameters& b) {
    oracle::BeamSection beam;
    beam.length = b.length;
    beam.youngs_modulus = b.youngs_modulus;
    beam.shear_modulus = b.youngs_modulus / (2.0 * (1.0 + b.poisson_ratio));
    beam.density = b.density;
    beam.area = b.depth * b.thickness;
    beam.second_moment = b.thickness * b.depth * b.depth * b.depth / 12.0;
    beam.shear_coefficient = oracle::rectangular_shear_coefficient(b.poisson_ratio);
    return beam;
}

namespace {

/// The tip response of a list of modes (omega_k, w_k(L)^2 / (omega_k^2 m_k)) to P at t >= 0.
struct ModalResponse {
    std::vector<oracle::TipModalShare> modes;
    double load = 0.0;
    double deflection(double t) const {
        double w = 0.0;
        for (const auto& m : modes) {
            const double half = std::sin(0.5 * m.omega * t);
            w += load * m.flexibility * 2.0 * half * half;
        }
        return w;
    }
    double acceleration(double t) const {
        double a = 0.0;
        for (const auto& m : modes)
            a += load * m.flexibility * m.omega * m.omega * std::cos(m.omega * t);
        return a;
    }
};

void sample(const CantileverDiscSetup& s, const ModalResponse& r, CantileverDiscOracle& o) {
    const double m = s.disc_mass(), weight = s.disc_weight();
    auto force = [&](double t) { return m * (s.gravity - r.acceleration(t)); };
    o.first_period = 2.0 * M_PI / r.modes.front().omega;
    o.history.name = "cantilever_disc_oracle_history";
    o.history.columns = {"time", "tip_deflection", "contact_force"};
    const long steps = std::lround(s.end_time / s.efg_time_step);
    double previous = force(0.0);
    for (long n = 1; n <= steps; ++n) {
        const double t = double(n) * s.efg_time_step;
        const double w = r.deflection(t), f = force(t);
        o.history.add_row({t, w, f});
        if (w > o.tip_deflection_max) {
            o.tip_deflection_max = w;
            o.time_of_max_deflection = t;
        }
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
}

} // namespace

CantileverDiscOracle cantilever_disc_oracle(const CantileverDiscSetup& s, int modes,
                                            BeamTheory theory) {
    const oracle::BeamSection beam = cantilever_disc_section(s.beam);
    ModalResponse r;
    r.load = s.disc_weight();
    if (theory == BeamTheory::timoshenko) {
        r.modes = oracle::timoshenko_tip_mass_modes(beam, s.disc_mass(), modes);
    } else {
        // The Euler-Bernoulli modes' shares from the closed-form series at one time: the
        // flexibility of mode k is its static part (cantilever_tip_mass.hpp).
        const auto omega = oracle::tip_mass_cantilever_frequencies(beam, s.disc_mass(), modes);
        double below = 0.0;
        for (int k = 0; k < modes; ++k) {
            const double upto =
                oracle::tip_mass_static_tip_deflection(beam, s.disc_mass(), 1.0, k + 1);
            r.modes.push_back({omega[std::size_t(k)], upto - below});
            below = upto;
        }
    }
    CantileverDiscOracle o;
    sample(s, r, o);
    o.modes = int(r.modes.size());
    return o;
}

} // namespace demefg::cases
