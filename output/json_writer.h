#pragma once
/// @file
/// JsonWriter: a minimal streaming builder for small JSON documents such as metrics.json.
///
/// Output is pretty-printed and deterministic: two-space indent, one member or element per
/// line, `"key": value`, empty containers as `{}` / `[]`, keys in insertion order (no
/// sorting, no duplicate check), a newline after the document. Strings are escaped per
/// RFC 8259: `"` and `\` and the control characters U+0000..U+001F (`\b \f \n \r \t`, the
/// rest as `\u00XX`); other bytes, UTF-8 included, pass through unchanged. Numbers are the
/// shortest text that parses back to the identical double (std::to_chars); NaN and ±inf,
/// which JSON cannot represent, are written `null`.
///
/// Misuse (a value in an object without a Key, a Key outside an object, closing the wrong
/// container, a second top-level value, str() before the document is complete) is a
/// programming error and aborts.
///
///   JsonWriter w;
///   w.BeginObject();
///   w.Key("rise_time_s"); w.Number(0.21);
///   w.Key("steps"); w.BeginArray(); w.Number(1); w.EndArray();
///   w.EndObject();
///   w.str();  // "{\n  \"rise_time_s\": 0.21,\n  \"steps\": [\n    1\n  ]\n}\n"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace awdsim {

class JsonWriter {
 public:
  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();

  /// The next member's key; only directly inside an object, and followed by one value.
  void Key(std::string_view key);

  void String(std::string_view value);
  void Number(double value);         ///< shortest round-trip; NaN/±inf as null
  void Integer(std::int64_t value);  ///< exact decimal integer (counters, indices)
  void Bool(bool value);
  /// Key followed by a value: the common case of an object member.
  void KeyNumber(std::string_view key, double value) {
    Key(key);
    Number(value);
  }
  void KeyInteger(std::string_view key, std::int64_t value) {
    Key(key);
    Integer(value);
  }
  void KeyString(std::string_view key, std::string_view value) {
    Key(key);
    String(value);
  }
  void Null();

  /// True once one complete top-level value has been written.
  bool complete() const { return root_done_; }

  /// The document; aborts unless complete().
  const std::string& str() const;

 private:
  struct Frame {
    bool is_object;
    std::size_t count;  // members or elements written so far
  };

  // separator, newline and indent before a value; checks the value is allowed here
  void BeforeValue();
  // after a scalar or a closed container: completes the document at depth 0
  void AfterValue();
  void NewlineIndent(std::size_t depth);
  void AppendEscaped(std::string_view s);
  void Close(bool is_object);

  std::string out_;
  std::vector<Frame> stack_;
  bool expecting_value_after_key_{false};
  bool root_done_{false};
};

}  // namespace awdsim
