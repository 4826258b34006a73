// The asperity studies (thesis §5.2-5.4.3, Fig. 5-7 to 5-10): each runs the kernel and the
// hard-disc references and returns a Study that a test asserts on and the report renders.
// Fast ones first.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/study.hpp"

#include <vector>

namespace demefg::cases {

/// 1. Fig. 5-7: horizontal velocity against distance for v0 = 0.3, 0.5, 1.0 m/s, DEM against
///    the event-driven oracle: error norm over the first second, rest positions.
Study asperity_fig_5_7(const StudyOptions& options);
/// 2. Overlap influence (§5.2.2, Fig. 5-3): DEM -> oracle as G grows (observed order against
///    stiffness) and dt convergence at the thesis stiffness (with wall times).
Study asperity_overlap_convergence(const StudyOptions& options);
/// 3. Fig. 5-8 and 5-9: beta_n = 0.1 ... 0.9: collisions and energy lost per base disc
///    (primary against total), and whether the travel depends on beta_n.
Study asperity_damping(const StudyOptions& options);
/// 4. Fig. 5-10: energy transformation along the travel and the ledger's balance error.
Study asperity_energy(const StudyOptions& options);
/// 5. Which restitution mapping (Kawaguchi or Hertz-dashpot) makes the hard disc agree with
///    the Hertz DEM, and by how much.
Study asperity_restitution_mapping(const StudyOptions& options);
/// 6. Work-precision of the references: oracle error against wall time over CVODE
///    tolerances, the chattering threshold, and the thesis's stepped algorithm against dt.
Study asperity_reference_numerics(const StudyOptions& options);
/// 7. The thesis comparison (§5.3, §5.4.1-5.4.3) beside our DEM and oracle.
Study asperity_thesis_comparison(const StudyOptions& options);

std::vector<StudyInfo> asperity_studies();

} // namespace demefg::cases
