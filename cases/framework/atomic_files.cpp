#include "cases/framework/atomic_files.hpp"

#include <cerrno>
#include <cstdio> // renameat2 (glibc >= 2.28, _GNU_SOURCE)
#include <cstring>
#include <fcntl.h> // AT_FDCWD
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace demefg::cases {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << text;
        if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
    }
    fs::rename(tmp, path);
}

StagedDirectory::StagedDirectory(std::string target)
    : target_(fs::path(std::move(target)).lexically_normal().string()) {
    if (!target_.empty() && target_.back() == '/') target_.pop_back();
    staging_ = target_ + ".incomplete";
    if (fs::exists(target_) && !fs::is_directory(target_))
        throw std::runtime_error(target_ + " exists and is not a folder");
    fs::remove_all(staging_);
    fs::create_directories(staging_);
}

StagedDirectory::~StagedDirectory() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
}

void StagedDirectory::commit() {
    if (!fs::exists(target_)) {
        fs::rename(staging_, target_);
    } else {
        // Both names stay valid throughout: the old contents are at staging_ afterwards.
        if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
            throw std::runtime_error("cannot put " + staging_ + " in place of " + target_ + ": " +
                                     std::strerror(errno));
        fs::remove_all(staging_);
    }
    committed_ = true;
}

} // namespace demefg::cases
