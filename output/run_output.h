#pragma once
/// @file
/// RunOutputDir: the files of one run (CSV logs, metrics.json, the resolved scenario), written
/// so that a failed run never leaves half-written or mixed results.
///
/// Nothing touches the disk before Commit(). Commit():
///   1. creates the target directory and its parents if needed;
///   2. writes every file to a temporary `.<name>.tmp-<pid>` in the target directory (same
///      filesystem, so the rename below is atomic) and fsyncs it;
///   3. checks that no final name is an existing directory;
///   4. renames each temporary over its final name (atomic per file: a reader sees the old
///      file or the new one, never a mix) and fsyncs the directory.
/// A failure in steps 1-3 removes every temporary and leaves the old files untouched, then
/// throws OutputError naming the path and strerror. Only a rename failing in step 4 after the
/// checks of step 3 (e.g. the filesystem going away) can leave some files replaced and others
/// old; the temporaries are removed then too. Files in the directory that this run does not
/// write are left alone.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "output/output_error.h"

namespace awdsim {

class RunOutputDir {
 public:
  /// The target directory; it need not exist yet. Touches nothing on disk.
  explicit RunOutputDir(std::filesystem::path dir);

  /// Queues `content` as `dir/filename`. The name is a plain file name: not empty, no '/',
  /// not starting with '.' (reserved for temporaries), not added before; aborts otherwise.
  void Add(std::string filename, std::string content);

  /// Writes all queued files as described above; throws OutputError on failure, after which
  /// the queued files are kept and Commit() may be retried. After a successful Commit() the
  /// object is spent: Add() and Commit() abort.
  void Commit();

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::string, std::string>> files_;  // (name, content), in Add order
  bool committed_{false};
};

}  // namespace awdsim
