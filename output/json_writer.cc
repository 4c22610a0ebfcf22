#include "output/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace awdsim {
namespace {

// programming errors abort in every build type
void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "awdsim JsonWriter: misuse: %s\n", what);
  std::abort();
}

constexpr std::size_t kIndent = 2;
constexpr std::size_t kMaxNumberChars = 24;  // "-2.2250738585072014e-308"

}  // namespace

void JsonWriter::NewlineIndent(std::size_t depth) {
  out_.push_back('\n');
  out_.append(depth * kIndent, ' ');
}

void JsonWriter::BeforeValue() {
  Require(!root_done_, "only one top-level value");
  if (stack_.empty()) return;
  Frame& top = stack_.back();
  if (top.is_object) {
    Require(expecting_value_after_key_, "a value inside an object needs a Key first");
    expecting_value_after_key_ = false;
    return;  // on the key's line, after ": "
  }
  if (top.count > 0) out_.push_back(',');
  NewlineIndent(stack_.size());
  ++top.count;
}

void JsonWriter::AfterValue() {
  if (stack_.empty()) {
    root_done_ = true;
    out_.push_back('\n');
  }
}

void JsonWriter::BeginObject() {
  BeforeValue();
  out_.push_back('{');
  stack_.push_back({true, 0});
}

void JsonWriter::BeginArray() {
  BeforeValue();
  out_.push_back('[');
  stack_.push_back({false, 0});
}

void JsonWriter::Close(bool is_object) {
  Require(!stack_.empty() && stack_.back().is_object == is_object,
          is_object ? "EndObject without an open object" : "EndArray without an open array");
  Require(!expecting_value_after_key_, "a Key without its value");
  const bool had_members = stack_.back().count > 0;
  stack_.pop_back();
  if (had_members) NewlineIndent(stack_.size());
  out_.push_back(is_object ? '}' : ']');
  AfterValue();
}

void JsonWriter::EndObject() { Close(true); }
void JsonWriter::EndArray() { Close(false); }

void JsonWriter::Key(std::string_view key) {
  Require(!stack_.empty() && stack_.back().is_object, "Key outside an object");
  Require(!expecting_value_after_key_, "two Keys in a row");
  Frame& top = stack_.back();
  if (top.count > 0) out_.push_back(',');
  NewlineIndent(stack_.size());
  ++top.count;
  AppendEscaped(key);
  out_.append(": ");
  expecting_value_after_key_ = true;
}

void JsonWriter::String(std::string_view value) {
  BeforeValue();
  AppendEscaped(value);
  AfterValue();
}

void JsonWriter::Number(double value) {
  BeforeValue();
  if (std::isfinite(value)) {
    char buf[kMaxNumberChars];
    out_.append(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
  } else {
    out_.append("null");  // JSON has no NaN or infinity
  }
  AfterValue();
}

void JsonWriter::Integer(std::int64_t value) {
  BeforeValue();
  char buf[24];  // "-9223372036854775808" is 20
  out_.append(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
  AfterValue();
}

void JsonWriter::Bool(bool value) {
  BeforeValue();
  out_.append(value ? "true" : "false");
  AfterValue();
}

void JsonWriter::Null() {
  BeforeValue();
  out_.append("null");
  AfterValue();
}

const std::string& JsonWriter::str() const {
  Require(root_done_, "str() before the document is complete");
  return out_;
}

void JsonWriter::AppendEscaped(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out_.push_back('"');
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out_.append("\\\"");
        break;
      case '\\':
        out_.append("\\\\");
        break;
      case '\b':
        out_.append("\\b");
        break;
      case '\f':
        out_.append("\\f");
        break;
      case '\n':
        out_.append("\\n");
        break;
      case '\r':
        out_.append("\\r");
        break;
      case '\t':
        out_.append("\\t");
        break;
      default:
        if (u < 0x20) {
          const char esc[6] = {'\\', 'u', '0', '0', kHex[u >> 4], kHex[u & 0xF]};
          out_.append(esc, sizeof esc);
        } else {
          out_.push_back(c);
        }
    }
  }
  out_.push_back('"');
}

}  // namespace awdsim
