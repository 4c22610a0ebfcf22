#pragma once
/// @file
/// Helpers for the FMU importer's tests: files of the built test FMU, and crafted FMUs
/// (zip archives written with libzip) with a modified modelDescription.xml or binary.

#include <string>
#include <utility>
#include <vector>

namespace awdsim::fmu::test {

/// The whole content of a file (fails the test if unreadable).
std::string ReadFile(const std::string& path);

/// `s` with the first occurrence of `from` replaced by `to` (fails the test if absent).
std::string Replace(std::string s, const std::string& from, const std::string& to);

/// A fresh folder for one test's files, under the test's temporary folder.
std::string TestFolder(const std::string& name);

/// One entry of a crafted archive: its name and either its content or a file to copy.
struct ZipEntry {
  std::string name;
  std::string content;
  std::string from_file;  ///< if not empty: copy this file's bytes
};

/// Writes a zip archive with these entries to path.
void WriteZip(const std::string& path, const std::vector<ZipEntry>& entries);

/// An FMU at `folder/name.fmu` with this modelDescription.xml and binary, packed as
/// binaries/<platform>/<identifier>.so. Returns its path.
std::string MakeFmu(const std::string& folder, const std::string& name, const std::string& xml,
                    const std::string& so_path, const std::string& identifier = "awdsim_pi",
                    const std::string& platform = "linux64");

}  // namespace awdsim::fmu::test
