// LAMMPS driver: see lammps_driver.hpp.
#include "cases/crosscode/lammps_driver.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <stdexcept>

namespace demefg::cases::crosscode {

namespace fs = std::filesystem;

namespace {

constexpr const char* lammps_banner =
    "Large-scale Atomic/Molecular Massively Parallel Simulator - ";
constexpr const char* liggghts_banner = "LIGGGHTS (Version ";

/// The version after a banner in `PROGRAM -h`, up to `end` or the end of its line; empty if
/// the banner is not there.
std::string version_from_help(const std::string& help, const std::string& banner, char end) {
    const auto at = help.find(banner);
    if (at == std::string::npos) return {};
    const auto begin = at + banner.size();
    const auto stop = std::min(help.find('\n', begin), help.find(end, begin));
    return help.substr(begin, stop - begin);
}

/// LAMMPS's ERROR line (the first one) in a log or screen text, or empty.
std::string error_line(const std::string& text) {
    const auto at = text.find("ERROR");
    if (at == std::string::npos) return {};
    return text.substr(at, text.find('\n', at) - at);
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

/// The version `PROGRAM -log none -h` shows after `banner`, or empty.
std::function<std::string(const fs::path&)> help_version(const std::string& banner, char end) {
    return [banner, end](const fs::path& executable) {
        return version_from_help(
            command_output(shell_quoted(executable.string()) + " -log none -h"), banner, end);
    };
}

} // namespace

std::optional<PeerProgram> find_lammps() {
    return find_peer("LAMMPS", {"lmp", "lmp_serial"}, help_version(lammps_banner, '\n'));
}

std::optional<PeerProgram> find_liggghts() {
    return find_peer("LIGGGHTS", {"liggghts"}, help_version(liggghts_banner, ','));
}

std::string print_result_command(const std::map<std::string, std::string>& expressions) {
    std::string commands, line = std::string("print \"") + result_marker;
    for (const auto& [name, expression] : expressions) {
        commands += "variable demefg_" + name + " equal " + expression + "\n";
        line += " " + name + " ${demefg_" + name + "}";
    }
    return commands + line + "\" file " + result_file_placeholder + "\n";
}

std::vector<PeerResult> run_lammps_decks(const PeerProgram& lammps,
                                         const std::vector<LammpsDeck>& decks,
                                         const fs::path& scratch) {
    if (scratch.string().find_first_of(" \t\"'") != std::string::npos)
        throw std::runtime_error("crosscode scratch folder " + scratch.string() +
                                 ": LAMMPS file names may not hold spaces or quotes");
    std::vector<PeerResult> results(decks.size());
    std::size_t next = 0;
    for (int process = 0; next < decks.size(); ++process) {
        const fs::path dir = scratch / ("process_" + std::to_string(process));
        fs::remove_all(dir);
        fs::create_directories(dir);
        const auto result_path = [&](std::size_t j) {
            return dir / ("result_" + std::to_string(j) + ".txt");
        };
        std::ofstream input(dir / "in.deck");
        for (std::size_t j = next; j < decks.size(); ++j) {
            std::string commands = decks[j].commands;
            replace_all(commands, result_file_placeholder, result_path(j).string());
            input << (j > next ? "clear\n" : "") << "# deck " << j << ": " << decks[j].label << "\n"
                  << commands;
        }
        input.close();
        if (!input) throw std::runtime_error("cannot write " + (dir / "in.deck").string());
        const std::string command = shell_quoted(lammps.executable.string()) + " -in " +
                                    shell_quoted((dir / "in.deck").string()) + " -log " +
                                    shell_quoted((dir / "log.lammps").string()) +
                                    " -screen none > " + shell_quoted((dir / "output").string()) +
                                    " 2>&1 < /dev/null";
        const int status = std::system(command.c_str());
        std::size_t j = next;
        for (; j < decks.size() && fs::exists(result_path(j)); ++j)
            results[j] = parse_peer_result(read_text(result_path(j)), lammps.name);
        if (j == decks.size()) break;
        // Deck j stopped the process: say why, and go on with the next deck.
        std::string why = error_line(read_text(dir / "log.lammps"));
        if (why.empty()) why = error_line(read_text(dir / "output"));
        if (why.empty())
            why = lammps.executable.filename().string() + " " + exit_description(status) +
                  " without writing the deck's result";
        results[j].failure = why;
        next = j + 1;
    }
    return results;
}

} // namespace demefg::cases::crosscode
