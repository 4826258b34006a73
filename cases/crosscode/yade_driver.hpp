// Running Yade on Python scripts we write, and reading back what they returned. The driver
// knows nothing of contact laws: a script is Python text, run with Yade's names in scope
// (O, utils, ViscElMat, ...) and a dict `result` that it fills with named numbers. The driver
// runs a batch of scripts in one `yade -n -x -j1` process (Yade starts in about 1.4 s here; a
// one-contact script of 8e3 to 6.4e4 steps runs in 0.05 to 0.4 s), each in a fresh scene
// (O.reset()), and hands back, per script, the numbers or the reason there are none: the
// exception the script raised (its type and first line), a crash of the process, or a result
// it did not write. A script that fails never yields a number.
//
// Documentation read: `yade --help` (2023.02a: -n no GUI, -x exit when the script finishes,
// -j OpenMP threads) and the yade.utils docstrings installed with Debian's python3-yade.
//
// Sample use: find_yade() -> PeerProgram{"Yade", "/usr/bin/yade", "2023.02a"};
// run_yade_scripts(yade, scripts, "/tmp/demefg-crosscode-Yade") -> one PeerResult per script.
#pragma once

#include "cases/crosscode/peer_program.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace demefg::cases::crosscode {

/// `yade` on PATH answering `--version` with "Yade version: ..."; nullopt when absent.
std::optional<PeerProgram> find_yade();

/// One script: Python statements run at module level in a namespace holding Yade's names and
/// `result` (a dict); the script stores finite numbers in it, result["name"] = value.
struct YadeScript {
    std::string label;  ///< what it runs, for failure messages
    std::string python; ///< the statements, newline-separated
};

/// Runs the scripts in order in as few Yade processes as their failures allow: a script that
/// raises is recorded with its exception ("ZeroDivisionError: float division by zero") and the
/// batch goes on in the same process; a script that ends the process (a crash, sys.exit) is
/// recorded with Yade's exit and its last line of output, and the batch resumes with the next
/// script in a new process. Files go into `scratch` (created; one subfolder per process).
/// Throws std::runtime_error only when the scratch folder cannot be written.
std::vector<PeerResult> run_yade_scripts(const PeerProgram& yade,
                                         const std::vector<YadeScript>& scripts,
                                         const std::filesystem::path& scratch);

} // namespace demefg::cases::crosscode
