// Writing so that an interruption never leaves a half-written result: files go to a
// temporary name and are renamed; a folder of many files (the report) is built in a staging
// folder beside it and swapped in whole at the end.
#pragma once

#include <string>

namespace demefg::cases {

/// Write `text` to `path` atomically (temporary file in the same directory, then rename).
void write_file_atomically(const std::string& path, const std::string& text);

/// A folder written as a whole. The constructor creates an empty staging folder
/// "<target>.incomplete" beside `target` (removing one an earlier interrupted run left);
/// commit() puts it in place of `target` in one atomic exchange (renameat2 RENAME_EXCHANGE),
/// then deletes the previous contents. Until commit() the previous `target`, if any, is
/// untouched: an interrupted run leaves the old folder whole and consistent, plus the
/// staging folder, which the next run removes. Destroyed uncommitted, the staging folder is
/// removed.
class StagedDirectory {
  public:
    explicit StagedDirectory(std::string target);
    ~StagedDirectory();
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;

    /// Where to write: the staging folder.
    const std::string& path() const { return staging_; }
    /// Swap the staging folder in as `target`.
    void commit();

  private:
    std::string target_, staging_;
    bool committed_ = false;
};

} // namespace demefg::cases
