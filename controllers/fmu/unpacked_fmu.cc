#include "controllers/fmu/unpacked_fmu.h"

#include <zip.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <system_error>
#include <vector>

#include "controllers/fmu/fmu_error.h"

namespace awdsim::fmu {
namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

std::string ZipMessage(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string message = zip_error_strerror(&error);
  zip_error_fini(&error);
  return message;
}

// a relative name of plain components: no root, no "..", no empty name
bool SafeEntryName(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return false;
  for (const auto& part : std::filesystem::path(name)) {
    if (part == "..") return false;
  }
  return true;
}

std::filesystem::path MakeTempDir() {
  const char* tmpdir = std::getenv("TMPDIR");
  const std::filesystem::path base = tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp";
  std::string pattern = (base / "awdsim-fmu-XXXXXX").string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (mkdtemp(buf.data()) == nullptr) {
    const std::error_code ec(errno, std::generic_category());
    throw std::filesystem::filesystem_error("cannot create a temporary folder for the FMU", pattern,
                                            ec);
  }
  return std::filesystem::path(buf.data());
}

}  // namespace

UnpackedFmu::UnpackedFmu(const std::string& fmu_path) : fmu_path_(fmu_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(fmu_path_, ec)) {
    Refuse(fmu_path_, kFmuKey, "no such FMU file");
  }
  try {
    root_ = MakeTempDir();
  } catch (const std::filesystem::filesystem_error& e) {
    throw SimulationError(fmu_path_ + ": " + e.what());
  }
  try {
    Extract();
  } catch (const std::filesystem::filesystem_error& e) {
    // the machine's fault (disk full, permissions), not the FMU's
    std::filesystem::remove_all(root_, ec);
    throw SimulationError(fmu_path_ + ": " + e.what());
  } catch (...) {
    std::filesystem::remove_all(root_, ec);
    throw;
  }
}

UnpackedFmu::~UnpackedFmu() {
  std::error_code ec;  // best effort: a folder that cannot be removed is left behind
  std::filesystem::remove_all(root_, ec);
}

void UnpackedFmu::Extract() {
  int code = 0;
  std::unique_ptr<zip_t, ZipCloser> zip(zip_open(fmu_path_.c_str(), ZIP_RDONLY, &code));
  if (!zip) {
    Refuse(fmu_path_, kFmuKey,
           "not a readable FMU: an FMU is a zip archive, and libzip says: " + ZipMessage(code));
  }
  const zip_int64_t n = zip_get_num_entries(zip.get(), 0);
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < n; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    zip_stat_t st;
    if (zip_stat_index(zip.get(), index, 0, &st) != 0 || (st.valid & ZIP_STAT_NAME) == 0) {
      Refuse(fmu_path_, kFmuKey,
             "damaged zip archive: entry " + std::to_string(i) + ": " + zip_strerror(zip.get()));
    }
    const std::string name = st.name;
    if (!SafeEntryName(name)) {
      Refuse(fmu_path_, kFmuKey,
             "zip entry '" + name + "' has a name outside the archive (absolute or with '..')");
    }
    const std::filesystem::path target = root_ / name;
    if (name.back() == '/') {
      std::filesystem::create_directories(target);
      continue;
    }
    std::filesystem::create_directories(target.parent_path());
    std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(zip.get(), index, 0));
    if (!in) {
      Refuse(fmu_path_, kFmuKey,
             "damaged zip archive: cannot open entry '" + name + "': " + zip_strerror(zip.get()));
    }
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::filesystem::filesystem_error("cannot write the unpacked FMU", target,
                                              std::error_code(errno, std::generic_category()));
    }
    for (;;) {
      const zip_int64_t got = zip_fread(in.get(), buffer.data(), buffer.size());
      if (got < 0) {
        Refuse(fmu_path_, kFmuKey,
               "damaged zip archive: entry '" + name + "': " + zip_file_strerror(in.get()));
      }
      if (got == 0) break;
      out.write(buffer.data(), static_cast<std::streamsize>(got));
    }
    if (!out.flush()) {
      throw std::filesystem::filesystem_error("cannot write the unpacked FMU", target,
                                              std::error_code(errno, std::generic_category()));
    }
  }
}

}  // namespace awdsim::fmu
