#include "cases/framework/case_registry.hpp"

#include "cases/asperity/case.hpp"
#include "cases/asperity/studies.hpp"
#include "cases/cantilever_efg/case.hpp"
#include "cases/cantilever_efg/studies.hpp"
#include "cases/kernel/geometry/studies.hpp"
#include "cases/restitution/case.hpp"
#include "cases/restitution/studies.hpp"

namespace demefg::cases {

const std::vector<CaseInfo>& all_cases() {
    static const std::vector<CaseInfo> cases = {restitution_case_info(), asperity_case_info(),
                                                cantilever_efg_case_info()};
    return cases;
}

const CaseInfo& find_case(const std::string& name) {
    std::string known;
    for (const auto& c : all_cases()) {
        if (c.name == name) return c;
        known += (known.empty() ? "" : ", ") + c.name;
    }
    throw UsageError("unknown case '" + name + "' (known: " + known + ")");
}

namespace {

// The element-free Galerkin kernel's studies (thesis §2.3.3, §6.2-6.3).
std::vector<StudyInfo> efg_studies() {
    return {
        {"efg.conditioning", "moment-matrix conditioning vs distance from the origin",
         [](const StudyOptions& o) { return efg_conditioning_study(o); }},
        {"efg.point_load", "Dirac point loads: force and moment of Phi(x0)^T F",
         [](const StudyOptions& o) { return efg_point_load_study(o); }},
        {"efg.patch_test", "patch test: a linear field with Gauss quadrature and penalty",
         [](const StudyOptions& o) { return efg_patch_test_study(o); }},
        {"efg.h_convergence", "Timoshenko beam: h-convergence of L2 and energy errors",
         [](const StudyOptions& o) { return cantilever_h_convergence_study(o); }},
        {"efg.penalty", "penalty factor sweep alpha/E 1e1..1e12",
         [](const StudyOptions& o) { return cantilever_penalty_study(o); }},
        {"efg.model_error", "thesis beam: EFG vs Euler-Bernoulli and the 2D solution",
         [](const StudyOptions& o) { return cantilever_model_error_study(o); }},
        {"efg.modal", "thesis beam: first three frequencies vs beam theories",
         [](const StudyOptions& o) { return cantilever_modal_study(o); }},
        {"efg.newmark", "Newmark free vibration: period error and decay vs dt",
         [](const StudyOptions& o) { return cantilever_newmark_study(o); }},
    };
}

} // namespace

const std::vector<StudyInfo>& all_studies() {
    static const std::vector<StudyInfo> studies = [] {
        std::vector<StudyInfo> all = restitution_studies();
        for (auto& s : efg_studies())
            all.push_back(std::move(s));
        for (auto& s : geometry_studies())
            all.push_back(std::move(s));
        for (auto& s : asperity_studies())
            all.push_back(std::move(s));
        return all;
    }();
    return studies;
}

} // namespace demefg::cases
