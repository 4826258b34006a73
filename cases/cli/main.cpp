// The `demefg` program: list | run CASE | oracle CASE | report | bench.
//   demefg list
//   demefg run CASE [--set NAME=VALUE]... [--out DIR] [--vtk N]
//   demefg oracle CASE [--set NAME=VALUE]... [--out DIR]
//   demefg report [--out DIR] [--quick] [--filter REGEX]
//   demefg bench [--filter REGEX]
//   demefg export lammps CASE [--set NAME=VALUE]... [--out DIR]
// Bad input: one line on stderr naming what is wrong and the allowed range, exit status 2,
// nothing written.
#include "cases/cli/bench_runner.hpp"
#include "cases/framework/atomic_files.hpp"
#include "cases/framework/case_registry.hpp"
#include "cases/framework/number_text.hpp"
#include "cases/framework/result_writer.hpp"
#include "cases/framework/run_guard.hpp"
#include "cases/framework/study_registry.hpp"

#include "reports/report.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using namespace demefg::cases;

namespace {

constexpr const char* usage =
    "usage: demefg list\n"
    "       demefg run CASE [--set NAME=VALUE]... [--out DIR] [--vtk N]\n"
    "       demefg oracle CASE [--set NAME=VALUE]... [--out DIR]\n"
    "       demefg report [--out DIR] [--quick] [--filter REGEX]\n"
    "       demefg bench [--filter REGEX]\n"
    "       demefg export lammps CASE [--set NAME=VALUE]... [--out DIR]\n";

int list() {
    std::cout << "cases:\n";
    for (const auto& c : all_cases())
        std::cout << "  " << c.name << "  " << c.summary << "\n";
    std::cout << "studies (demefg report [--filter REGEX]; the report's section ids):\n";
    for (const auto& s : all_studies())
        std::cout << "  " << s.id << "  " << s.summary << "\n";
    return 0;
}

std::string value_after(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) throw UsageError("option " + args[i] + " needs a value");
    return args[++i];
}

int run_case(const std::vector<std::string>& args, bool oracle) {
    if (args.size() < 2) throw UsageError(std::string("missing CASE\n") + usage);
    const CaseInfo& info = find_case(args[1]);
    Parameters params = info.parameters();
    std::string out = "out/" + info.name + (oracle ? "-oracle" : "");
    RunOptions options;
    for (std::size_t i = 2; i < args.size(); ++i) {
        if (args[i] == "--set")
            params.set(value_after(args, i));
        else if (args[i] == "--out")
            out = value_after(args, i);
        else if (args[i] == "--vtk" && !oracle) {
            const std::string v = value_after(args, i);
            const ParsedNumber n = parse_positive_integer(v, 1e9);
            if (!n.ok) throw UsageError("option --vtk = '" + v + "' " + n.problem);
            options.vtk_every = long(n.value);
        } else
            throw UsageError("unknown option '" + args[i] + "'");
    }
    params.check_applicability();
    if (options.vtk_every > 0 && !info.writes_snapshots)
        throw UsageError("option --vtk: case " + info.name +
                         " has no particles to write snapshots of");
    // Checked and opened before any work: a bad --out is refused with nothing computed.
    StagedDirectory folder = open_output_folder(out);
    options.out_dir = folder.path();
    // Echo what is run, so every log says it.
    std::cout << "demefg " << (oracle ? "oracle " : "run ") << info.name << " -> " << out << "\n";
    const CaseResult result = guarded_run(info.name, oracle ? "oracle" : "kernel run", params, [&] {
        return oracle ? info.oracle(params) : info.run(params, options);
    });
    write_result(folder.path(), info.name, params, result);
    folder.commit();
    for (const auto& w : result.warnings)
        std::cerr << "demefg: warning: " << w << "\n";
    std::cout << summary_text(info.name, params, result);
    return 0;
}

// demefg export lammps CASE ...: the case's LAMMPS deck and data file in DIR (default
// out/CASE-lammps), written as a whole or not at all.
int export_case(const std::vector<std::string>& args) {
    if (args.size() < 2 || args[1] != "lammps")
        throw UsageError("export: the target must be lammps (demefg export lammps CASE "
                         "[--set NAME=VALUE]... [--out DIR])");
    if (args.size() < 3) throw UsageError(std::string("missing CASE\n") + usage);
    const CaseInfo& info = find_case(args[2]);
    if (!info.export_lammps) {
        std::string with;
        for (const auto& c : all_cases())
            if (c.export_lammps) with += (with.empty() ? "" : ", ") + c.name;
        throw UsageError("case " + info.name + " has no LAMMPS export (cases with one: " + with +
                         ")");
    }
    Parameters params = info.parameters();
    std::string out = "out/" + info.name + "-lammps";
    for (std::size_t i = 3; i < args.size(); ++i) {
        if (args[i] == "--set")
            params.set(value_after(args, i));
        else if (args[i] == "--out")
            out = value_after(args, i);
        else
            throw UsageError("unknown option '" + args[i] + "'");
    }
    params.check_applicability();
    StagedDirectory folder = open_output_folder(out, "export.json");
    const std::vector<ExportFile> files = info.export_lammps(params);
    std::string manifest = "{\"case\": \"" + info.name + "\", \"target\": \"lammps\", \"files\": [";
    for (std::size_t k = 0; k < files.size(); ++k) {
        write_file_atomically((std::filesystem::path(folder.path()) / files[k].name).string(),
                              files[k].text);
        manifest += (k ? ", \"" : "\"") + files[k].name + "\"";
    }
    write_file_atomically((std::filesystem::path(folder.path()) / "export.json").string(),
                          manifest + "]}\n");
    folder.commit();
    std::cout << "demefg export lammps " << info.name << " -> " << out << ":";
    for (const auto& f : files)
        std::cout << " " << f.name;
    std::cout << "\n  run it: cd " << out << " && lmp -in " << files.front().name
              << "   (under MPI: mpirun -np N lmp -in " << files.front().name << ")\n";
    return 0;
}

int report(const std::vector<std::string>& args) {
    demefg::reports::ReportOptions options;
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] == "--out")
            options.out_dir = value_after(args, i);
        else if (args[i] == "--quick")
            options.quick = true;
        else if (args[i] == "--filter")
            options.filter = value_after(args, i);
        else
            throw UsageError("unknown option '" + args[i] + "'");
    }
    return demefg::reports::write_report(options) ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty()) throw UsageError(std::string("missing command\n") + usage);
        const std::string& command = args[0];
        if (command == "list") return list();
        if (command == "run") return run_case(args, false);
        if (command == "oracle") return run_case(args, true);
        if (command == "report") return report(args);
        if (command == "bench") return run_benchmarks(args);
        if (command == "export") return export_case(args);
        if (command == "--help" || command == "help") {
            std::cout << usage;
            return 0;
        }
        throw UsageError("unknown command '" + command + "'\n" + usage);
    } catch (const UsageError& e) {
        std::cerr << "demefg: " << e.what() << "\n";
        return 2;
    } catch (const RunFailure& e) {
        std::cerr << "demefg: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "demefg: error: " << e.what() << "\n";
        return 1;
    }
}
