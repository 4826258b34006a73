// Yade driver: see yade_driver.hpp.
#include "cases/crosscode/yade_driver.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace demefg::cases::crosscode {

namespace fs = std::filesystem;

namespace {

constexpr const char* version_banner = "Yade version: ";

/// The version after the banner of `yade --version`, to the end of its line, trimmed; empty if
/// the banner is not there.
std::string version_from_banner(const std::string& text) {
    const auto at = text.find(version_banner);
    if (at == std::string::npos) return {};
    const auto begin = at + std::string(version_banner).size();
    std::string version = text.substr(begin, text.find('\n', begin) - begin);
    while (!version.empty() && (version.back() == ' ' || version.back() == '\r'))
        version.pop_back();
    return version;
}

/// The batch: each script file is compiled and run in Yade's namespace after O.reset(), inside
/// a try, and its result (or its exception) written to its result file under a temporary name
/// then renamed, so a result file is never half written.
constexpr const char* batch_prologue = R"(# demefg: a batch of scripts, each in a fresh scene.
import os
def demefg_run(script_path, result_path):
    try:
        O.reset()
        result = {}
        namespace = dict(globals())
        namespace['result'] = result
        with open(script_path) as script:
            exec(compile(script.read(), script_path, 'exec'), namespace)
        line = 'demefg-result' + ''.join(' %s %r' % (name, float(value))
                                          for name, value in sorted(result.items()))
    except Exception as error:
        message = (str(error).strip().splitlines() or [''])[0]
        line = 'demefg-error %s: %s' % (type(error).__name__, message)
    with open(result_path + '.part', 'w') as out:
        out.write(line + '\n')
    os.replace(result_path + '.part', result_path)
)";

/// The last line of a text that is not blank, or empty.
std::string last_line(const std::string& text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    return last;
}

} // namespace

std::optional<PeerProgram> find_yade() {
    return find_peer("Yade", {"yade"}, [](const fs::path& executable) {
        return version_from_banner(
            command_output(shell_quoted(executable.string()) + " --version < /dev/null"));
    });
}

std::vector<PeerResult> run_yade_scripts(const PeerProgram& yade,
                                         const std::vector<YadeScript>& scripts,
                                         const fs::path& scratch) {
    if (scratch.string().find_first_of(" \t\"'\\") != std::string::npos)
        throw std::runtime_error("crosscode scratch folder " + scratch.string() +
                                 ": the batch's Python file names may not hold spaces, quotes "
                                 "or backslashes");
    std::vector<PeerResult> results(scripts.size());
    std::size_t next = 0;
    for (int process = 0; next < scripts.size(); ++process) {
        const fs::path dir = scratch / ("process_" + std::to_string(process));
        fs::remove_all(dir);
        fs::create_directories(dir);
        const auto script_path = [&](std::size_t j) {
            return dir / ("script_" + std::to_string(j) + ".py");
        };
        const auto result_path = [&](std::size_t j) {
            return dir / ("result_" + std::to_string(j) + ".txt");
        };
        std::ofstream batch(dir / "batch.py");
        batch << batch_prologue;
        for (std::size_t j = next; j < scripts.size(); ++j) {
            std::ofstream script(script_path(j));
            script << "# script " << j << ": " << scripts[j].label << "\n" << scripts[j].python;
            script.close();
            if (!script) throw std::runtime_error("cannot write " + script_path(j).string());
            batch << "demefg_run('" << script_path(j).string() << "', '" << result_path(j).string()
                  << "')\n";
        }
        batch.close();
        if (!batch) throw std::runtime_error("cannot write " + (dir / "batch.py").string());
        const std::string command = "cd " + shell_quoted(dir.string()) + " && " +
                                    shell_quoted(yade.executable.string()) + " -n -x -j1 " +
                                    shell_quoted((dir / "batch.py").string()) + " > " +
                                    shell_quoted((dir / "output").string()) + " 2>&1 < /dev/null";
        const int status = std::system(command.c_str());
        std::size_t j = next;
        for (; j < scripts.size() && fs::exists(result_path(j)); ++j)
            results[j] = parse_peer_result(read_text(result_path(j)), yade.name);
        if (j == scripts.size()) break;
        // Script j ended the process: say how, and go on with the next script.
        const std::string output = last_line(read_text(dir / "output"));
        results[j].failure = yade.executable.filename().string() + " " + exit_description(status) +
                             " without writing the script's result" +
                             (output.empty() ? std::string() : " (last output: " + output + ")");
        next = j + 1;
    }
    return results;
}

} // namespace demefg::cases::crosscode
