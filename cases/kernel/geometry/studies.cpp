// The contact-detection studies as the report and the `demefg list` command see them.
#include "cases/kernel/geometry/studies.hpp"

namespace demefg::cases {

std::vector<StudyInfo> geometry_studies() {
    return {
        {"geometry.detection_exact",
         "broad + narrow phase against CGAL exact predicates, N = 1e2 ... 1e5, 2D and 3D",
         geometry_detection_exact},
        {"geometry.narrow_phase",
         "degenerate narrow-phase cases (coincident, touching, far from origin, 1:100, Fig. 6-4)",
         geometry_narrow_phase},
        {"geometry.detection_cost",
         "detection time and memory: cell grid vs brute force, "
         "fixed-fixed skip on the asperity scene",
         geometry_detection_cost},
    };
}

} // namespace demefg::cases
