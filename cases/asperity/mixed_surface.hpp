// A mixed asperity surface (thesis §5.4.6, Fig. 5-15 to 5-17): base disc radii and gap
// coefficients drawn independently from normal distributions, reproducibly from a seed.
//
// The thesis gives the two distributions only as figures (Fig. 5-16, 5-17, not in the text);
// its surfaces are "controlled to allow the moving object to travel over about 20 base
// discs". Here: radius r_j ~ N(mean_radius, radius_sd), gap ratio eta_j ~ N(mean_gap_ratio,
// gap_ratio_sd), each truncated to mean +- 3 sd by redrawing, and further to r_j >=
// mean_radius / 5 and eta_j >= 0 (base discs never overlap); the edge gap between discs j and
// j+1 is eta_j * mean_radius (thesis §5.4.4: "spaced per eta x r"). Disc 0, where the moving
// disc starts on top, is the tallest the distribution allows, mean_radius + 3 radius_sd, so
// that a disc placed on its top is clear of disc 1 whatever disc 1 is; it sits at x = r_0.
// Draws come from GSL's MT19937 seeded with `seed` (gsl_ran_gaussian, the Box-Muller polar
// method): radius (from disc 1 on), then gap, disc after disc, so a surface is the same on every
// run and build, and a longer row extends a shorter one with the same seed.
#pragma once

#include "oracles/asperity/model.hpp"

namespace demefg::cases {

struct MixedSurfaceSpec {
    int count = 0;             ///< base discs, >= 2
    double mean_radius = 0;    ///< [m] > 0
    double radius_sd = 0;      ///< [m] >= 0
    double mean_gap_ratio = 0; ///< >= 0
    double gap_ratio_sd = 0;   ///< >= 0
    unsigned long seed = 0;
};

oracle::AsperitySurface mixed_asperity_surface(const MixedSurfaceSpec& spec);

} // namespace demefg::cases
