// Seeded mixed asperity surfaces (cases/asperity/mixed_surface.hpp).
#include "cases/asperity/mixed_surface.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace demefg::cases {

namespace {

// A normal draw truncated to [low, high] by redrawing (low < mean < high, so a draw lands
// inside with probability >= 0.5 when the bounds are at least one sd away, and the loop ends).
double truncated_normal(gsl_rng* rng, double mean, double sd, double low, double high) {
    if (sd == 0.0) return mean;
    for (;;) {
        const double x = mean + gsl_ran_gaussian(rng, sd);
        if (x >= low && x <= high) return x;
    }
}

} // namespace

oracle::AsperitySurface mixed_asperity_surface(const MixedSurfaceSpec& m) {
    if (m.count < 2 || !(m.mean_radius > 0.0) || !(m.radius_sd >= 0.0) ||
        !(m.mean_gap_ratio >= 0.0) || !(m.gap_ratio_sd >= 0.0))
        throw std::invalid_argument("mixed_asperity_surface: count >= 2, mean_radius > 0 and "
                                    "non-negative deviations and gap ratio are required");
    const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                                &gsl_rng_free);
    gsl_rng_set(rng.get(), m.seed);
    oracle::AsperitySurface s;
    double x = 0.0, previous_radius = 0.0, gap = 0.0;
    for (int j = 0; j < m.count; ++j) {
        const double largest = m.mean_radius + 3.0 * m.radius_sd;
        const double r =
            j == 0
                ? largest
                : truncated_normal(rng.get(), m.mean_radius, m.radius_sd,
                                   std::max(m.mean_radius / 5.0, m.mean_radius - 3.0 * m.radius_sd),
                                   largest);
        x = j == 0 ? r : x + previous_radius + gap + r;
        s.centre_x.push_back(x);
        s.radius.push_back(r);
        const double eta = truncated_normal(rng.get(), m.mean_gap_ratio, m.gap_ratio_sd,
                                            std::max(0.0, m.mean_gap_ratio - 3.0 * m.gap_ratio_sd),
                                            m.mean_gap_ratio + 3.0 * m.gap_ratio_sd);
        gap = eta * m.mean_radius;
        previous_radius = r;
    }
    return s;
}

} // namespace demefg::cases
