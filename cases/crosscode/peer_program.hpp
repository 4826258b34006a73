// What every peer driver shares, whatever the peer's input language: the program found on
// PATH with its version, the numbers one run printed (or why there are none), the result line
// a run ends with, and the shell plumbing of running the program. The drivers
// (lammps_driver.hpp, yade_driver.hpp) know their peer's language; this file knows none.
//
// The result line, one per run, in a file of its own: "demefg-result name value name value
// ..." (values as decimal text), or "demefg-error <the peer's error line>" when the run
// raised. A run that fails never yields a number.
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>

namespace demefg::cases::crosscode {

/// A peer program found on PATH and its version.
struct PeerProgram {
    std::string name;                 ///< "LAMMPS", "LIGGGHTS" or "Yade"
    std::filesystem::path executable; ///< e.g. /usr/bin/lmp
    std::string version;              ///< e.g. "29 Sep 2021 - Update 2", from `lmp -h`
};

/// What one run gave: the printed numbers, or why there are none.
struct PeerResult {
    std::map<std::string, double> values; ///< empty on failure
    std::string failure;                  ///< empty on success: the ERROR line, crash, ...
    bool ok() const { return failure.empty(); }
};

inline constexpr const char* result_marker = "demefg-result";
inline constexpr const char* error_marker = "demefg-error";

/// Parses a result file's text (the result line above) into values, or says why not: an error
/// line, a missing marker, a value that is not a finite number, no values.
PeerResult parse_peer_result(const std::string& text, const std::string& peer_name);

/// The first of `names` on PATH whose `version_of(executable)` is not empty, with that version;
/// nullopt when none is.
std::optional<PeerProgram>
find_peer(const std::string& peer, std::initializer_list<const char*> names,
          const std::function<std::string(const std::filesystem::path&)>& version_of);

std::string shell_quoted(const std::string& text);      ///< single-quoted for /bin/sh
std::string command_output(const std::string& command); ///< its standard output and error
std::string read_text(const std::filesystem::path& p);  ///< a file's text, empty if absent
std::string exit_description(int status);               ///< of std::system's status
/// A scratch folder name for one peer's batch, unique to this process (not created).
std::filesystem::path scratch_folder(const std::string& peer_name);

} // namespace demefg::cases::crosscode
