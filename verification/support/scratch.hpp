// Scratch files for tests that write: a fresh, empty folder per test under the system's
// temporary directory (named by the process id, so parallel test programs do not meet), and
// a whole file read back as text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace demefg::verification {

inline std::filesystem::path scratch_folder(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path p =
        fs::temp_directory_path() / ("demefg_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace demefg::verification
