// Contact-detection studies (issue 4): the broad and narrow phases against CGAL's exact
// predicates and box intersection, the narrow phase's degenerate cases, and the cost of
// detection. Tests (verification/geometry_*.cpp) assert on these studies; the report
// renders the same objects.
#pragma once

#include "cases/framework/case_registry.hpp"
#include "cases/framework/study.hpp"

#include <cstddef>
#include <vector>

namespace demefg::cases {

/// Random scenes in 2D and 3D, N = 1e2 ... 1e5: pairs missed and false against the exact
/// decision, candidate pairs against CGAL box intersection, overlap and normal errors.
Study geometry_detection_exact(const StudyOptions& options);

/// Narrow phase in degenerate cases: coincident centres, exact touching, zero-length
/// segments, 1e6 m coordinates with 1e-3 m radii, radius ratio 1:100, the polyline vertex
/// (thesis Fig. 6-4), disc-segment and sphere-triangle decisions against exact predicates.
Study geometry_narrow_phase(const StudyOptions& options);

/// Cost of one detection pass: cell grid against brute force, time per particle, memory, and
/// the saving from never testing fixed-fixed pairs (the asperity scene). Timing is reported,
/// never asserted.
Study geometry_detection_cost(const StudyOptions& options);

/// The cost study up to the given sizes (the bench program runs it to 1e6 discs, 1e5
/// spheres): polydisperse discs and spheres from 1e3, brute force up to max_brute, asperity
/// scenes with 100 ... max_base fixed base discs.
Study geometry_detection_cost_sweep(std::size_t max_discs, std::size_t max_spheres,
                                    std::size_t max_brute, std::size_t max_base);

std::vector<StudyInfo> geometry_studies();

} // namespace demefg::cases
