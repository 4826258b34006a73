// What a run may end with, and the exit status of each (README, "Exit status"):
//   0  answered: every output finite, result.json written;
//   2  refused before running (UsageError): bad parameter, option or --out; nothing written;
//   3  the run started and failed (RunFailure): a solver gave up, the scene went unstable,
//      memory ran out, or an output came out non-finite; nothing written.
// (1 is `demefg report` with a failing study, or a benchmark that failed.)
#pragma once

#include "cases/framework/atomic_files.hpp"
#include "cases/framework/case_registry.hpp"

#include <functional>
#include <stdexcept>
#include <string>

namespace demefg::cases {

/// A run that started and failed; the message says what was being computed, with which of
/// the user's parameters, and why.
class RunFailure : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Run `compute` (the case's kernel run or oracle) and return its result, or throw:
/// UsageError passes through (refused, exit 2); any other failure -- a library's exception
/// (CVODE, CHOLMOD, Spectra, Eigen), an instability, std::bad_alloc -- becomes a RunFailure
/// naming the case, the engine and the parameters the user set; a result with a non-finite
/// output or series value is a RunFailure too, never written as a number.
CaseResult guarded_run(const std::string& case_name, const std::string& engine,
                       const Parameters& params, const std::function<CaseResult()>& compute);

/// "--out" checked before any work and opened as a staged folder (DIR.incomplete, swapped in
/// whole when the run has answered; removed if it does not). Refused (UsageError) when DIR is
/// a file, when it is a folder that holds files but no `marker` (result.json for a run,
/// export.json for an export: not a demefg output, its files would be lost), or when the
/// staging folder cannot be created beside it. Replacing an earlier output whole leaves no
/// stale file of another case or run.
StagedDirectory open_output_folder(const std::string& dir,
                                   const std::string& marker = "result.json");

} // namespace demefg::cases
