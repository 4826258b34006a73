// The contact-detection cost sweep at sizes of the caller's choosing: the study
// `geometry.detection_cost` runs it at report sizes, the benchmark bench_broad_phase up to
// 1e6 discs. Timing is reported, never asserted.
#pragma once

#include "cases/framework/study.hpp"

#include <cstddef>

namespace demefg::cases {

/// Cost of one detection pass: polydisperse discs and spheres from 1e3 up to max_discs and
/// max_spheres, brute force up to max_brute, asperity scenes with 100 ... max_base fixed base
/// discs (the saving from never testing fixed-fixed pairs).
Study geometry_detection_cost_sweep(std::size_t max_discs, std::size_t max_spheres,
                                    std::size_t max_brute, std::size_t max_base);

} // namespace demefg::cases
