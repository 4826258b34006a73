// LAMMPS driver: see lammps_driver.hpp.
#include "cases/crosscode/lammps_driver.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace demefg::cases::crosscode {

namespace fs = std::filesystem;

namespace {

constexpr const char* result_marker = "demefg-result";
constexpr const char* lammps_banner =
    "Large-scale Atomic/Molecular Massively Parallel Simulator - ";
constexpr const char* liggghts_banner = "LIGGGHTS (Version ";

/// Single-quoted for /bin/sh.
std::string shell_quoted(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) {
        if (c == '\'')
            quoted += "'\\''";
        else
            quoted += c;
    }
    return quoted + "'";
}

/// Standard output and error of a shell command (at most what it prints).
std::string command_output(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
    if (!pipe) return {};
    std::string output;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe.get()))
        output += buffer.data();
    return output;
}

/// The version after a banner in `PROGRAM -h`, up to `end` or the end of its line; empty if
/// the banner is not there.
std::string version_from_help(const std::string& help, const std::string& banner, char end) {
    const auto at = help.find(banner);
    if (at == std::string::npos) return {};
    const auto begin = at + banner.size();
    const auto stop = std::min(help.find('\n', begin), help.find(end, begin));
    return help.substr(begin, stop - begin);
}

bool is_executable(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// LAMMPS's ERROR line (the first one) in a log or screen text, or empty.
std::string error_line(const std::string& text) {
    const auto at = text.find("ERROR");
    if (at == std::string::npos) return {};
    return text.substr(at, text.find('\n', at) - at);
}

/// Parses "demefg-result name value name value ..." (one line) into values, or says why not.
PeerResult parse_result(const std::string& text) {
    PeerResult r;
    std::istringstream in(text);
    std::string marker;
    in >> marker;
    if (marker != result_marker) {
        r.failure = "result file without its marker line: \"" + text.substr(0, 80) + "\"";
        return r;
    }
    std::string name, number;
    while (in >> name >> number) {
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(number.c_str(), &end);
        if (end == number.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x)) {
            r.values.clear();
            r.failure = "LAMMPS printed " + name + " = " + number + ", not a finite number";
            return r;
        }
        r.values[name] = x;
    }
    if (r.values.empty()) r.failure = "result line without values";
    return r;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

std::string exit_description(int status) {
    if (status == -1) return "could not be started";
    if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
    return "exited with status " + std::to_string(WEXITSTATUS(status));
}

/// The first program of `names` on PATH whose `-h` shows `banner`.
std::optional<PeerProgram> find_peer(const std::string& peer,
                                     std::initializer_list<const char*> names,
                                     const std::string& banner, char end) {
    const char* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    for (const char* name : names) {
        std::istringstream dirs(path);
        std::string dir;
        while (std::getline(dirs, dir, ':')) {
            if (dir.empty()) continue;
            const fs::path candidate = fs::path(dir) / name;
            if (!is_executable(candidate)) continue;
            const std::string version = version_from_help(
                command_output(shell_quoted(candidate.string()) + " -log none -h"), banner, end);
            if (!version.empty()) return PeerProgram{peer, candidate, version};
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<PeerProgram> find_lammps() {
    return find_peer("LAMMPS", {"lmp", "lmp_serial"}, lammps_banner, '\n');
}

std::optional<PeerProgram> find_liggghts() {
    return find_peer("LIGGGHTS", {"liggghts"}, liggghts_banner, ',');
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
            results[j] = parse_result(read_text(result_path(j)));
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
