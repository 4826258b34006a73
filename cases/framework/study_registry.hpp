// The studies the `demefg` program, the report and the tests know, in report order. Each is
// registered once, by one line of cases/studies.cmake (id, summary, test labels); CMake
// generates the list all_studies() returns. The runner, not the study, stamps the id, the
// summary and the wall time into the Study it returns, so they cannot drift apart.
#pragma once

#include "cases/framework/study.hpp"

#include <string>
#include <vector>

namespace demefg::cases {

struct StudyInfo {
    const char* id;      ///< e.g. "restitution.e_of_zeta": the report's section id as well
    const char* summary; ///< one line, printed by `demefg list` and under the report heading
    Study (*run)(const StudyOptions&);
};

/// Every study in report order (generated from cases/studies.cmake).
const std::vector<StudyInfo>& all_studies();

/// The study with this id; throws UsageError naming the known ids.
const StudyInfo& find_study(const std::string& id);

/// The studies whose id matches the POSIX extended regular expression `pattern` (as ctest -R);
/// throws UsageError for an invalid pattern or one that matches none (`option` names the
/// command-line option in the message).
std::vector<const StudyInfo*> matching_studies(const std::string& pattern,
                                               const std::string& option = "--filter");

/// Runs the study and stamps id, summary and wall time [s] (steady clock) into it.
Study run_study(const StudyInfo& info, const StudyOptions& options);

} // namespace demefg::cases
