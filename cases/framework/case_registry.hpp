// The cases the `demefg` program knows: each declares its parameters and offers a kernel run
// and the matching oracle, both returning named outputs in the same names.
#pragma once

#include "cases/framework/parameters.hpp"
#include "cases/framework/study.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace demefg::cases {

struct CaseResult {
    std::string engine; ///< dem | efg | coupled | oracle
    /// Named scalar outputs in SI units; nullopt where the engine does not define the output.
    std::vector<std::pair<std::string, std::optional<double>>> outputs;
    std::vector<Table> series; ///< written as <name>.csv beside result.json
    std::vector<std::string> notes;
    /// The physical outcome where a case has several (restitution: "rebounds" or "rests on
    /// the base"); empty where there is one. A physical outcome is a result, not an error.
    std::string outcome;
    /// The run's own error estimate above its documented tolerance, in words: printed on
    /// stderr and listed in result.json ("warnings", empty when none).
    std::vector<std::string> warnings;
    double wall_seconds = 0.0;

    void output(const std::string& name, std::optional<double> value) {
        outputs.emplace_back(name, value);
    }
    std::optional<double> get(const std::string& name) const;
};

/// Options of a run that are not physics parameters.
struct RunOptions {
    long vtk_every = 0;  ///< write a .vtp snapshot every N steps (0: never)
    std::string out_dir; ///< where snapshots go (the run's --out directory)
};

/// One file of an export to another code (a LAMMPS input deck, its data file).
struct ExportFile {
    std::string name; ///< file name in the export folder
    std::string text;
};

struct CaseInfo {
    std::string name;
    std::string summary; ///< one line: experiment and thesis figure
    std::function<Parameters()> parameters;
    std::function<CaseResult(const Parameters&, const RunOptions&)> run;
    std::function<CaseResult(const Parameters&)> oracle;
    bool writes_snapshots = false; ///< has particles: `--vtk N` applies
    /// `demefg export lammps`: the deck and data file that reproduce the case's scene and
    /// contact law in LAMMPS (throws UsageError naming what LAMMPS cannot express); empty for
    /// a case without one.
    std::function<std::vector<ExportFile>(const Parameters&)> export_lammps;
};

/// Every case, in the order of cases/registry.cmake (generated from it).
const std::vector<CaseInfo>& all_cases();
const CaseInfo& find_case(const std::string& name); ///< throws UsageError listing the cases

} // namespace demefg::cases
