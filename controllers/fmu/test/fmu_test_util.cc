#include "controllers/fmu/test/fmu_test_util.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

namespace awdsim::fmu::test {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

namespace {

// this process's folder for test files, removed when the process ends
struct ProcessFolder {
  std::filesystem::path path = std::filesystem::path(::testing::TempDir()) /
                               ("awdsim_fmu_test_" + std::to_string(::getpid()));
  ~ProcessFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

std::string TestFolder(const std::string& name) {
  static const ProcessFolder process;
  const std::filesystem::path dir = process.path / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void WriteZip(const std::string& path, const std::vector<ZipEntry>& entries) {
  int error = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  ASSERT_NE(zip, nullptr) << "zip_open " << path << ": " << error;
  // libzip reads the buffers at zip_close: keep them alive until then
  std::vector<std::string> contents;
  contents.reserve(entries.size());
  for (const ZipEntry& e : entries) {
    contents.push_back(e.from_file.empty() ? e.content : ReadFile(e.from_file));
    zip_source_t* src = zip_source_buffer(zip, contents.back().data(), contents.back().size(), 0);
    ASSERT_NE(src, nullptr);
    ASSERT_GE(zip_file_add(zip, e.name.c_str(), src, ZIP_FL_OVERWRITE), 0) << zip_strerror(zip);
  }
  ASSERT_EQ(zip_close(zip), 0);
}

std::string MakeFmu(const std::string& folder, const std::string& name, const std::string& xml,
                    const std::string& so_path, const std::string& identifier,
                    const std::string& platform) {
  const std::string path = folder + "/" + name + ".fmu";
  WriteZip(path, {{"modelDescription.xml", xml, ""},
                  {"binaries/" + platform + "/" + identifier + ".so", "", so_path}});
  return path;
}

}  // namespace awdsim::fmu::test
