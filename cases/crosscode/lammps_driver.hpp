// Running LAMMPS, or its fork LIGGGHTS (same command line and input language), on decks we
// write, and reading back what it printed. The driver
// knows nothing of contact laws: a deck is LAMMPS input text that ends by printing named
// numbers to a result file; the driver runs a batch of decks in one `lmp` process (LAMMPS
// starts in about 0.45 s here, a one-contact deck runs in milliseconds) separated by `clear`,
// and hands back, per deck, the numbers or the reason there are none: the ERROR line LAMMPS
// printed, a crash, or a result file it did not write. A deck that fails never yields a number.
//
// Sample use: find_lammps() -> PeerProgram{"LAMMPS", "/usr/bin/lmp", "29 Sep 2021 - Update 2"};
// run_lammps_decks(lammps, decks, "/tmp/demefg-crosscode") -> one PeerResult per deck.
#pragma once

#include "cases/crosscode/peer_program.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace demefg::cases::crosscode {

/// The first of `lmp`, `lmp_serial` on PATH that answers `-log none -h` with LAMMPS's banner;
/// nullopt when neither is installed.
std::optional<PeerProgram> find_lammps();
/// `liggghts` on PATH, answering `-h` with "LIGGGHTS (Version ...)"; nullopt when absent.
std::optional<PeerProgram> find_liggghts();

/// One deck: LAMMPS commands that set up and run one simulation and end with
/// `print_result_command(...)`'s line. The driver adds `clear` between decks.
struct LammpsDeck {
    std::string label;    ///< what it runs, for failure messages
    std::string commands; ///< the input text, newline-separated
};

/// The commands that write `name value` pairs (equal-style expressions, evaluated when the
/// print runs, printed as LAMMPS formats an equal-style variable: 15 significant digits) to the
/// deck's result file; the driver replaces the placeholder with the deck's own path.
std::string print_result_command(const std::map<std::string, std::string>& expressions);
inline constexpr const char* result_file_placeholder = "@RESULT_FILE@";

/// Runs the decks in order in as few `PROGRAM -in DECK -log LOG -screen none` processes as their
/// failures allow: a deck that stops the process (ERROR, crash) is recorded with LAMMPS's
/// ERROR line and the batch resumes with the next deck in a new process. Files go into
/// `scratch` (created; one subfolder per process). Throws std::runtime_error only when the
/// scratch folder cannot be written.
std::vector<PeerResult> run_lammps_decks(const PeerProgram& lammps,
                                         const std::vector<LammpsDeck>& decks,
                                         const std::filesystem::path& scratch);

} // namespace demefg::cases::crosscode
