// Peer programs on PATH and their result lines: see peer_program.hpp.
#include "cases/crosscode/peer_program.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace demefg::cases::crosscode {

namespace fs = std::filesystem;

namespace {

bool is_executable(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

} // namespace

PeerResult parse_peer_result(const std::string& text, const std::string& peer_name) {
    PeerResult r;
    std::istringstream in(text);
    std::string marker;
    in >> marker;
    if (marker == error_marker) {
        std::string why;
        std::getline(in >> std::ws, why);
        r.failure = why.empty() ? peer_name + " raised an error without a message" : why;
        return r;
    }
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
            r.failure = peer_name + " printed " + name + " = " + number + ", not a finite number";
            return r;
        }
        r.values[name] = x;
    }
    if (r.values.empty()) r.failure = "result line without values";
    return r;
}

std::optional<PeerProgram>
find_peer(const std::string& peer, std::initializer_list<const char*> names,
          const std::function<std::string(const fs::path&)>& version_of) {
    const char* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    for (const char* name : names) {
        std::istringstream dirs(path);
        std::string dir;
        while (std::getline(dirs, dir, ':')) {
            if (dir.empty()) continue;
            const fs::path candidate = fs::path(dir) / name;
            if (!is_executable(candidate)) continue;
            const std::string version = version_of(candidate);
            if (!version.empty()) return PeerProgram{peer, candidate, version};
        }
    }
    return std::nullopt;
}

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

std::string command_output(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
    if (!pipe) return {};
    std::string output;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe.get()))
        output += buffer.data();
    return output;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string exit_description(int status) {
    if (status == -1) return "could not be started";
    if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
    return "exited with status " + std::to_string(WEXITSTATUS(status));
}

fs::path scratch_folder(const std::string& peer_name) {
    return fs::temp_directory_path() /
           ("demefg-crosscode-" + peer_name + "-" + std::to_string(::getpid()));
}

} // namespace demefg::cases::crosscode
