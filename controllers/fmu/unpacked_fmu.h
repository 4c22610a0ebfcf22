#pragma once
/// @file
/// UnpackedFmu: an FMU (a zip archive) extracted into a private temporary folder that lives
/// as long as the object. The folder is created with mkdtemp under $TMPDIR (or /tmp), so it is
/// unique per instance across threads and processes, and removed with everything in it by
/// the destructor. Entries whose names would leave the folder (absolute, `..`) are refused.
/// A folder that cannot be created or written (disk full, $TMPDIR not writable) is a
/// SimulationError: the machine's fault, not the FMU's.

#include <filesystem>
#include <string>

namespace awdsim::fmu {

class UnpackedFmu {
 public:
  /// Extracts fmu_path. Throws InputError at `controller.fmu` if the file is missing, is not a
  /// zip archive or is damaged (the libzip message is quoted).
  explicit UnpackedFmu(const std::string& fmu_path);
  ~UnpackedFmu();
  UnpackedFmu(const UnpackedFmu&) = delete;
  UnpackedFmu& operator=(const UnpackedFmu&) = delete;

  const std::string& fmu_path() const { return fmu_path_; }
  /// The folder the archive was extracted into (absolute).
  const std::filesystem::path& root() const { return root_; }

 private:
  void Extract();

  std::string fmu_path_;
  std::filesystem::path root_;
};

}  // namespace awdsim::fmu
