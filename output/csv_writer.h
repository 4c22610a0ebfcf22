#pragma once
/// @file
/// CsvWriter: a header line of column names, then rows of doubles, into a text buffer that can
/// be taken as a string (for RunOutputDir) or streamed to a FILE* in chunks.
///
/// Format (RFC 4180, '\n' line ends): names are quoted only if they contain ',', '"', '\r'
/// or '\n' (a '"' doubled); numbers are the shortest text that parses back to the identical
/// double (std::to_chars without a format: the standard fixes the exact characters, so the
/// file reproduces the doubles exactly and is byte-deterministic), e.g. `0.1`, `1e-300`,
/// `-0`, `5e-324`; NaN of either sign is written `nan`, infinities `inf` and `-inf` (all of
/// which std::from_chars, strtod, numpy and pandas read back).
///
/// Cost: one std::to_chars per number and no allocation per row once Reserve(rows) has been
/// called for at least the rows added since the last Take()/FlushTo().

#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace awdsim {

class CsvWriter {
 public:
  /// Most characters one number can take: "-2.2250738585072014e-308".
  static constexpr std::size_t kMaxNumberChars = 24;

  /// Writes the header line. At least one column; names may be any text.
  explicit CsvWriter(std::vector<std::string> columns);

  /// Reserves buffer space for `rows` more rows of worst-case width (kMaxNumberChars + 1
  /// bytes per number), so AddRow does not allocate for them.
  void Reserve(std::size_t rows);

  /// Appends one row; values.size() must equal the number of columns (aborts otherwise).
  void AddRow(std::span<const double> values);

  /// Everything written and not yet taken or flushed (initially the header line).
  const std::string& str() const { return buffer_; }

  /// Moves the buffered text out and leaves the buffer empty (its capacity goes with it).
  std::string Take();

  /// Writes the buffered text to `file` and empties the buffer, keeping its capacity. Throws
  /// OutputError (with strerror) if the stream does not take every byte.
  void FlushTo(std::FILE* file);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }  ///< rows added so far

 private:
  std::vector<std::string> columns_;
  std::string buffer_;
  std::vector<char> row_;  // one row at its worst-case width
  std::size_t rows_{0};
};

}  // namespace awdsim
