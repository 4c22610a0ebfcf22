#include "output/run_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace awdsim {
namespace {

namespace fs = std::filesystem;

// programming errors abort in every build type
void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "awdsim RunOutputDir: precondition violated: %s\n", what);
  std::abort();
}

[[noreturn]] void Fail(const std::string& what, const fs::path& path, int err) {
  throw OutputError(what + " '" + path.string() + "': " + std::strerror(err));
}

// writes content to path (created or truncated, mode 0644 before umask) and fsyncs it
void WriteDurably(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot create output file", path, errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      Fail("cannot write output file", path, err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: the file does not support fsync
    const int err = errno;
    ::close(fd);
    Fail("cannot sync output file", path, err);
  }
  if (::close(fd) != 0) Fail("cannot close output file", path, errno);
}

// makes the renames in dir durable; EINVAL means the filesystem cannot sync directories
void SyncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail("cannot open output directory", dir, errno);
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    Fail("cannot sync output directory", dir, err);
  }
  ::close(fd);
}

// the temporaries written so far; those not yet renamed are removed on scope exit
class Temporaries {
 public:
  Temporaries() = default;
  Temporaries(const Temporaries&) = delete;
  Temporaries& operator=(const Temporaries&) = delete;
  ~Temporaries() {
    for (const fs::path& p : paths_) {
      if (!p.empty()) ::unlink(p.c_str());
    }
  }
  void Track(fs::path p) { paths_.push_back(std::move(p)); }
  const fs::path& operator[](std::size_t i) const { return paths_[i]; }
  // the temporary has become the final file: nothing left to remove
  void Forget(std::size_t i) { paths_[i].clear(); }

 private:
  std::vector<fs::path> paths_;
};

}  // namespace

RunOutputDir::RunOutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {}

void RunOutputDir::Add(std::string filename, std::string content) {
  Require(!committed_, "Add after a successful Commit");
  Require(!filename.empty() && filename.front() != '.' && filename.find('/') == std::string::npos &&
              filename.find('\0') == std::string::npos,
          "plain file name (not empty, no '/', not starting with '.')");
  Require(std::none_of(files_.begin(), files_.end(),
                       [&](const auto& f) { return f.first == filename; }),
          "each file name added once");
  files_.emplace_back(std::move(filename), std::move(content));
}

void RunOutputDir::Commit() {
  Require(!committed_, "Commit after a successful Commit");

  // 1. the directory and its parents
  std::error_code ec;
  const fs::file_status status = fs::status(dir_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) Fail("output path is not a directory", dir_, ENOTDIR);
  } else {
    fs::create_directories(dir_, ec);
    if (ec) Fail("cannot create output directory", dir_, ec.value());
  }

  // 2. every file to its temporary, durably
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  Temporaries temps;
  for (const auto& [name, content] : files_) {
    fs::path tmp = dir_ / ("." + name + suffix);
    temps.Track(tmp);
    WriteDurably(tmp, content);
  }

  // 3. a final name that is a directory would make its rename fail half-way through
  for (const auto& [name, content] : files_) {
    const fs::path final_path = dir_ / name;
    if (fs::is_directory(fs::symlink_status(final_path, ec))) {
      Fail("cannot replace output file", final_path, EISDIR);
    }
  }

  // 4. rename each over its final name, then make the renames durable
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const fs::path final_path = dir_ / files_[i].first;
    if (::rename(temps[i].c_str(), final_path.c_str()) != 0) {
      Fail("cannot replace output file", final_path, errno);
    }
    temps.Forget(i);
  }
  SyncDirectory(dir_);
  committed_ = true;
}

}  // namespace awdsim
