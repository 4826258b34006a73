// The run half of the parameter fuzz (the parse half is parameter_fuzz.cpp), generated from
// the registry so that a new case gets it without a line of test: every case is run by the
// demefg program, kernel and oracle, with each parameter at its extreme accepted values (the
// smallest and largest of the catalogue's probes the declared range accepts: range edges,
// one ulp inside, +-1e+-30, +-1e+-300), each choice, and pairs of extremes, each under a
// time limit, and every ending must keep the contract of README's exit-status table:
//   0  answered: result.json holds only finite numbers, no null;
//   2  refused before running: one line on stderr naming a parameter, nothing written;
//   3  the run failed after starting: a message on stderr, no result.json;
// and a run still going at the time limit must have said so on stderr (a progress line),
// since any run longer than 2 s prints progress.
#define BOOST_TEST_MODULE run_fuzz
#include <boost/test/unit_test.hpp>

#include "cases/framework/case_registry.hpp"
#include "verification/support/fuzz_catalogue.hpp"
#include "verification/support/scratch.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace demefg::cases;
using demefg::verification::probes;

namespace {

// Long enough for any run below the default caps that prints no progress (the slowest
// accepted run without a progress line is an oracle run of about a second); a run still
// going then must have printed progress, which starts after DEMEFG_PROGRESS_AFTER = 1 s.
constexpr double time_limit_seconds = 20.0;

struct Ending {
    int status = -1; ///< exit status; -1: killed at the time limit
    std::string stderr_text;
    bool wrote_output = false, wrote_result = false;
    nlohmann::json result;
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// demefg ARGS... --out DIR, without a shell (no quoting of hostile values), under the limit.
Ending run_demefg(const std::vector<std::string>& args, const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "out", err = dir / "stderr";
    std::vector<std::string> argv_text = {DEMEFG_BINARY};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    argv_text.push_back("--out");
    argv_text.push_back(out.string());
    std::vector<char*> argv;
    for (std::string& a : argv_text)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t child = ::fork();
    if (child == 0) {
        const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(fd, 2);
        ::dup2(null, 1);
        ::execv(argv[0], argv.data()); // DEMEFG_PROGRESS_AFTER set by the parent, before threads
        ::_exit(127);
    }
    Ending e;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        int raw = 0;
        if (::waitpid(child, &raw, WNOHANG) == child) {
            e.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -2;
            break;
        }
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            time_limit_seconds) {
            ::kill(child, SIGKILL);
            ::waitpid(child, &raw, 0);
            e.status = -1;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    e.stderr_text = read_text(err);
    e.wrote_output = fs::exists(out);
    e.wrote_result = fs::exists(out / "result.json");
    if (e.wrote_result && e.status == 0)
        e.result = nlohmann::json::parse(read_text(out / "result.json"));
    fs::remove_all(dir);
    return e;
}

std::size_t lines(const std::string& s) {
    return std::size_t(std::count(s.begin(), s.end(), '\n'));
}

// Every number in the outputs finite, none null (JSON cannot hold nan or inf; a null would
// be a non-finite value or an output that does not apply).
bool outputs_finite(const nlohmann::json& j, std::string& bad) {
    if (!j.contains("outputs")) {
        bad = "no outputs";
        return false;
    }
    for (const auto& [name, value] : j["outputs"].items())
        if (!value.is_number() || !std::isfinite(value.get<double>())) {
            bad = name + " = " + value.dump();
            return false;
        }
    return true;
}

struct Tally {
    std::map<int, std::size_t> by_status;
    std::size_t runs = 0;
};

void check_contract(const std::string& what, const Ending& e, const std::vector<std::string>& names,
                    Tally& tally) {
    ++tally.runs;
    ++tally.by_status[e.status];
    BOOST_TEST_CONTEXT(what << " -> status " << e.status << ": " << e.stderr_text) {
        switch (e.status) {
        case 0: {
            BOOST_TEST(e.wrote_result);
            std::string bad;
            BOOST_TEST(outputs_finite(e.result, bad), bad);
            break;
        }
        case 2: {
            BOOST_TEST(!e.wrote_output);
            // One line on stderr, naming a parameter (the one set, one a derived quantity
            // comes from, or a cap).
            BOOST_TEST(lines(e.stderr_text) == 1u);
            bool names_one = false;
            for (const std::string& n : names)
                names_one = names_one || e.stderr_text.find(n) != std::string::npos;
            BOOST_TEST(names_one, "no parameter named");
            break;
        }
        case 3:
            BOOST_TEST_MESSAGE("run failed (exit 3): " << what << ": " << e.stderr_text);
            BOOST_TEST(!e.wrote_result);
            BOOST_TEST(!e.stderr_text.empty());
            break;
        case -1: // still running at the limit: it must have said how far it was
            BOOST_TEST(e.stderr_text.find("demefg: ") != std::string::npos,
                       "no progress line within " << time_limit_seconds << " s");
            break;
        default:
            BOOST_TEST(false, "exit status outside the contract");
        }
    }
}

bool accepted(const Parameters& base, const std::string& name, const std::string& value) {
    Parameters p = base;
    try {
        p.set(name, value);
    } catch (const UsageError&) {
        return false;
    }
    return true;
}

// The extreme accepted values of one parameter: the smallest and the largest accepted probe,
// and the accepted probe nearest zero (the smallest magnitude), as text.
std::vector<std::string> extremes(const Parameters& base, const ParameterSpec& s) {
    if (s.is_choice) return s.choices;
    std::vector<double> ok;
    for (double x : probes(s.range))
        if (x == 0.0 || std::abs(x) >= DBL_MIN)
            if (accepted(base, s.name, format_number(x))) ok.push_back(x);
    if (ok.empty()) return {};
    std::sort(ok.begin(), ok.end());
    const double smallest_magnitude = *std::min_element(
        ok.begin(), ok.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    std::vector<std::string> out;
    for (double x : {ok.front(), ok.back(), smallest_magnitude}) {
        const std::string t = format_number(x);
        if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    }
    return out;
}

// Cases whose default scene runs for minutes (packing: 6,000 grains settling over 1.7e6
// steps) are fuzzed on a small scene: these settings are added to every setting that does not
// set the same parameter itself, so each run ends within the limit and is checked in full.
const std::map<std::string, std::vector<std::string>> small_scene = {
    {"packing", {"particles=60", "box_width=0.01", "duration=5e-4"}},
};

std::vector<std::string> names_of(const Parameters& p) {
    std::vector<std::string> n = {"--set", "--out"};
    for (const ParameterSpec& s : p.specs())
        n.push_back(s.name);
    return n;
}

} // namespace

BOOST_AUTO_TEST_CASE(
    every_case_run_at_the_extremes_keeps_the_exit_status_contract,
    *boost::unit_test::description(
        "every registered case, kernel and oracle, run by the demefg program with each "
        "parameter at its extreme accepted values (smallest, largest and smallest-magnitude "
        "accepted probe of the catalogue) and each choice, and with pairs of extremes (each "
        "parameter's largest with the next one's smallest, and with the one half-way down "
        "the list): exit 0 with only finite outputs, or 2 with one line naming a parameter "
        "and nothing written, or 3 with a message and no result.json; a run still going "
        "after 20 s has printed progress.")) {
    const fs::path base_dir = demefg::verification::scratch_folder("run_fuzz");
    ::setenv("DEMEFG_PROGRESS_AFTER", "1", 1); // inherited by every run
    struct Run {
        std::string what;
        std::vector<std::string> args, names;
    };
    std::vector<Run> runs;
    for (const CaseInfo& c : all_cases()) {
        const Parameters base = c.parameters();
        const std::vector<std::string> names = names_of(base);
        std::vector<std::pair<std::string, std::vector<std::string>>> values;
        for (const ParameterSpec& s : base.specs())
            values.emplace_back(s.name, extremes(base, s));
        // A parameter that applies only under a choice (nitsche_factor with
        // enforcement=nitsche) is run with that choice made, so it is exercised, not refused.
        const auto enabled = [&](std::vector<std::string> setting) {
            std::vector<std::string> out;
            for (const std::string& nv : setting) {
                const std::string name = nv.substr(0, nv.find('='));
                const ParameterSpec& spec =
                    *std::find_if(base.specs().begin(), base.specs().end(),
                                  [&](const ParameterSpec& x) { return x.name == name; });
                if (!spec.only_with.empty()) {
                    const std::string e = spec.only_with + "=" + spec.only_values.front();
                    if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
                }
            }
            out.insert(out.end(), setting.begin(), setting.end());
            if (const auto small = small_scene.find(c.name); small != small_scene.end())
                for (const std::string& nv : small->second) {
                    const std::string name = nv.substr(0, nv.find('='));
                    const bool set_here =
                        std::any_of(setting.begin(), setting.end(), [&](const std::string& x) {
                            return x.substr(0, x.find('=')) == name;
                        });
                    if (!set_here) out.insert(out.begin(), nv);
                }
            return out;
        };
        std::vector<std::vector<std::string>> settings; // each: NAME=VALUE...
        for (const auto& [name, vs] : values)
            for (const std::string& v : vs)
                settings.push_back(enabled({name + "=" + v}));
        const std::size_t n = values.size();
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j : {(i + 1) % n, (i + n / 2) % n}) {
                if (j == i || values[i].second.empty() || values[j].second.empty()) continue;
                const auto& [a, va] = values[i];
                const auto& [b, vb] = values[j];
                settings.push_back(enabled({a + "=" + va[1 % va.size()], b + "=" + vb.front()}));
            }
        for (const auto& setting : settings)
            for (const char* command : {"run", "oracle"}) {
                std::vector<std::string> args = {command, c.name};
                std::string what = std::string(command) + " " + c.name;
                for (const std::string& s : setting) {
                    args.push_back("--set");
                    args.push_back(s);
                    what += " --set " + s;
                }
                runs.push_back({what, args, names});
            }
    }
    // The runs are independent processes: two workers take them in turn (the machine's two
    // cores), each in its own folder; the endings are checked afterwards in catalogue order,
    // so the log is the same for any interleaving.
    std::vector<Ending> endings(runs.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < runs.size(); i = next++)
            endings[i] = run_demefg(runs[i].args, base_dir / ("run" + std::to_string(i)));
    };
    std::thread second(worker);
    worker();
    second.join();
    Tally tally;
    for (std::size_t i = 0; i < runs.size(); ++i)
        check_contract(runs[i].what, endings[i], runs[i].names, tally);
    std::ostringstream counts;
    for (const auto& [status, count] : tally.by_status)
        counts << " status " << status << ": " << count << ";";
    BOOST_TEST_MESSAGE(tally.runs << " runs;" << counts.str());
    BOOST_TEST(tally.runs > 200u);
    fs::remove_all(base_dir);
}
