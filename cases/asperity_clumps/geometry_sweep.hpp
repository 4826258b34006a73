// The clump geometry against the thesis's claims (thesis §5.4.8, Fig. 5-21, 5-23): Fig. 5-20,
// which defines clumps B and C, is not in the text, so the case's sub-disc counts and radius
// ratio are a reading. This sweep runs the four claims' models over a grid of geometries and
// says, geometry by geometry, which claims hold; part of the study asperity.clumps.
#pragma once

#include "cases/framework/study.hpp"

#include <string>

namespace demefg::cases {

struct ClumpGeometrySweep {
    Table table;              ///< one row per geometry and start: distances, claims held
    std::string finding;      ///< which geometries satisfy which claims, in words
    int geometries = 0;       ///< sub-disc geometries of the grid
    int rows_run = 0;         ///< (geometry, start) rows whose runs all ran
    int rows_refused = 0;     ///< rows the case refuses (the reason in the table)
    double worst_balance = 0; ///< the largest ledger error of the runs, / E_k(0)
    double wall_seconds = 0;
};

/// Sub-disc radius ratio (B and C alike) in {0.05, 0.1, 0.2, 0.3} x counts (B, C) in
/// {(4, 8), (8, 16), (12, 24)} (quick: 0.3 with (12, 24) only);
/// per geometry, from the trough and from the peak at 0.5 m/s: A1B2, B1B2, C1B2 with the
/// rotation fixed and B1B2, C1B2 free, and A1A2 once per start (it has no sub-discs); all on
/// both cores.
ClumpGeometrySweep clump_geometry_sweep(bool quick);

} // namespace demefg::cases
