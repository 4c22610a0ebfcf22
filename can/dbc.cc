#include "can/dbc.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "can/signal_codec.h"
#include "common/input_error.h"

#ifndef AWDSIM_DEFAULT_DBC_FILE
#error "AWDSIM_DEFAULT_DBC_FILE must name the shipped DBC (can/CMakeLists.txt)"
#endif

namespace awdsim {
namespace {

enum class Tok { kIdent, kNumber, kString, kPunct, kEnd };

struct Token {
  Tok type{Tok::kEnd};
  std::string text;
  int line{0};
};

// the DBC keywords the NS_ block may list (they name the file's optional sections)
const std::set<std::string, std::less<>>& NewSymbols() {
  static const std::set<std::string, std::less<>> symbols = {"NS_DESC_",     "CM_",
                                                             "BA_DEF_",      "BA_",
                                                             "VAL_",         "CAT_DEF_",
                                                             "CAT_",         "FILTER",
                                                             "BA_DEF_DEF_",  "EV_DATA_",
                                                             "ENVVAR_DATA_", "SGTYPE_",
                                                             "SGTYPE_VAL_",  "BA_DEF_SGTYPE_",
                                                             "BA_SGTYPE_",   "SIG_TYPE_REF_",
                                                             "VAL_TABLE_",   "SIG_GROUP_",
                                                             "SIG_VALTYPE_", "SIGTYPE_VALTYPE_",
                                                             "BO_TX_BU_",    "BA_DEF_REL_",
                                                             "BA_REL_",      "BA_DEF_DEF_REL_",
                                                             "BU_SG_REL_",   "BU_EV_REL_",
                                                             "BU_BO_REL_",   "SG_MUL_VAL_"};
  return symbols;
}

// the name Vector uses for "no node"
constexpr std::string_view kNoNode = "Vector__XXX";

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Token Next() {
    SkipSpace();
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      t.type = Tok::kIdent;
      t.text = text_.substr(start, pos_ - start);
      return t;
    }
    const bool minus_number =
        c == '-' && pos_ + 1 < text_.size() &&
        (std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])) || text_[pos_ + 1] == '.');
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || minus_number) {
      const std::size_t start = pos_;
      if (c == '-') ++pos_;
      auto digits = [this] {
        while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      };
      digits();
      if (pos_ < text_.size() && text_[pos_] == '.') {
        ++pos_;
        digits();
      }
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        ++pos_;
        if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
        digits();
      }
      t.type = Tok::kNumber;
      t.text = text_.substr(start, pos_ - start);
      return t;
    }
    if (c == '"') {
      ++pos_;
      t.type = Tok::kString;
      while (true) {
        if (pos_ >= text_.size())
          Fail(t.line,
               "a string that starts here is not closed by '\"' before the end of the file");
        const char ch = text_[pos_++];
        if (ch == '"') break;
        if (ch == '\\' && pos_ < text_.size()) {
          t.text += text_[pos_++];
          continue;
        }
        if (ch == '\n') ++line_;
        t.text += ch;
      }
      return t;
    }
    ++pos_;
    t.type = Tok::kPunct;
    t.text = std::string(1, c);
    return t;
  }

  [[noreturn]] void Fail(int line, const std::string& problem) const {
    throw InputError(InputLocation{file_, line, 0, ""}, problem);
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        // a // comment to the end of the line (accepted by Vector's tools)
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t pos_{0};
  int line_{1};
};

std::string Describe(const Token& t) {
  switch (t.type) {
    case Tok::kEnd:
      return "the end of the file";
    case Tok::kString:
      return "the string \"" + t.text.substr(0, 40) + "\"";
    case Tok::kNumber:
      return "the number " + t.text;
    case Tok::kIdent:
      return "'" + t.text + "'";
    case Tok::kPunct:
      break;
  }
  const unsigned char ch = static_cast<unsigned char>(t.text[0]);
  if (std::isprint(ch)) return "'" + t.text + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02x", ch);
  return buf;
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : lex_(text, file) {
    dbc_.path = file;
    Advance();
  }

  DbcFile Parse() {
    ParseHeader();
    while (tok_.type != Tok::kEnd) {
      if (tok_.type != Tok::kIdent) Fail("expected a DBC keyword, got " + Describe(tok_));
      const std::string kw = tok_.text;
      if (kw == "BO_") {
        ParseMessage();
      } else if (kw == "CM_") {
        ParseComment();
      } else if (kw == "BA_DEF_") {
        ParseAttributeDefinition();
      } else if (kw == "BA_DEF_DEF_") {
        ParseAttributeDefault();
      } else if (kw == "BA_") {
        ParseAttribute();
      } else if (kw == "SG_") {
        Fail("SG_ outside a message: a signal must follow its BO_ line");
      } else if (NewSymbols().count(kw) != 0 || kw == "BO_TX_BU_" || kw == "EV_" ||
                 kw == "VAL_TABLE_") {
        Fail("'" + kw +
             "' is not in the DBC subset awdsim reads (messages, signals, comments, integer "
             "message attributes)");
      } else {
        Fail("expected a DBC keyword (BO_, CM_, BA_DEF_, BA_DEF_DEF_, BA_), got " + Describe(tok_));
      }
    }
    Finish();
    return std::move(dbc_);
  }

 private:
  struct AttributeDef {
    long long min{0}, max{0};
    std::optional<long long> default_value;
    int line{0};
  };

  void Advance() { tok_ = lex_.Next(); }
  [[noreturn]] void Fail(const std::string& problem) const { lex_.Fail(tok_.line, problem); }
  [[noreturn]] void FailAt(int line, const std::string& problem) const { lex_.Fail(line, problem); }

  bool IsPunct(char c) const { return tok_.type == Tok::kPunct && tok_.text[0] == c; }
  bool IsIdent(std::string_view s) const { return tok_.type == Tok::kIdent && tok_.text == s; }

  void Expect(char c, const std::string& what) {
    if (!IsPunct(c))
      Fail("expected '" + std::string(1, c) + "' " + what + ", got " + Describe(tok_));
    Advance();
  }
  void ExpectKeyword(std::string_view kw, const std::string& what) {
    if (!IsIdent(kw)) Fail("expected " + std::string(kw) + " " + what + ", got " + Describe(tok_));
    Advance();
  }
  std::string Identifier(const std::string& what) {
    if (tok_.type != Tok::kIdent) Fail("expected " + what + ", got " + Describe(tok_));
    std::string s = tok_.text;
    Advance();
    return s;
  }
  std::string String(const std::string& what) {
    if (tok_.type != Tok::kString)
      Fail("expected " + what + " (a double-quoted string), got " + Describe(tok_));
    std::string s = tok_.text;
    Advance();
    return s;
  }
  double Number(const std::string& what) {
    if (tok_.type != Tok::kNumber) Fail("expected " + what + " (a number), got " + Describe(tok_));
    const std::string& t = tok_.text;
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
      Fail("expected " + what + ", got the malformed number " + t);
    Advance();
    return v;
  }
  long long Integer(const std::string& what, long long lo, long long hi) {
    if (tok_.type != Tok::kNumber)
      Fail("expected " + what + " (an integer), got " + Describe(tok_));
    const std::string& t = tok_.text;
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
      Fail("expected " + what + " (an integer), got " + t);
    if (v < lo || v > hi)
      Fail(what + " " + t + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
           "]");
    Advance();
    return v;
  }

  void ParseHeader() {
    if (IsIdent("VERSION")) {
      Advance();
      dbc_.version = String("the version text after VERSION");
    }
    if (IsIdent("NS_")) {
      Advance();
      Expect(':', "after NS_");
      while (tok_.type == Tok::kIdent && NewSymbols().count(tok_.text) != 0) Advance();
    }
    ExpectKeyword("BS_", "(the bus speed section, usually empty: 'BS_:')");
    Expect(':', "after BS_");
    if (tok_.type == Tok::kNumber) {  // the obsolete BS_: <baudrate> : <BTR1>, <BTR2>
      Number("the baud rate");
      Expect(':', "after the baud rate");
      Number("BTR1");
      Expect(',', "between BTR1 and BTR2");
      Number("BTR2");
    }
    const int nodes_line = tok_.line;
    ExpectKeyword("BU_", "(the node list: 'BU_: ECU1 ECU2')");
    Expect(':', "after BU_");
    while (tok_.type == Tok::kIdent && tok_.line == nodes_line) {
      if (std::find(dbc_.nodes.begin(), dbc_.nodes.end(), tok_.text) != dbc_.nodes.end())
        Fail("node '" + tok_.text + "' is listed twice in BU_");
      dbc_.nodes.push_back(tok_.text);
      Advance();
    }
  }

  void CheckNode(const std::string& name, int line, const std::string& role) const {
    if (name == kNoNode) return;
    if (std::find(dbc_.nodes.begin(), dbc_.nodes.end(), name) == dbc_.nodes.end())
      FailAt(line, role + " '" + name + "' is not a node of BU_");
  }

  void ParseMessage() {
    DbcMessage m;
    m.line = tok_.line;
    Advance();
    const long long raw_id = Integer("the message id", 0, 0xFFFFFFFFLL);
    constexpr long long kExtendedFlag = 0x80000000LL;
    m.extended = (raw_id & kExtendedFlag) != 0;
    const long long id = raw_id & ~kExtendedFlag;
    if (m.extended ? id > 0x1FFFFFFF : id > 0x7FF)
      FailAt(m.line, "message id " + std::to_string(raw_id) + " is out of range (" +
                         (m.extended ? "extended ids are 29 bits" : "standard ids are 11 bits") +
                         ")");
    m.id = static_cast<std::uint32_t>(id);
    m.name = Identifier("the message name after its id");
    Expect(':', "after the message name");
    m.dlc = static_cast<int>(Integer("the message length (DLC)", 0, 8));
    m.sender = Identifier("the sending node");
    CheckNode(m.sender, m.line, "sender");
    for (const DbcMessage& other : dbc_.messages) {
      if (other.id == m.id && other.extended == m.extended)
        FailAt(m.line, "message id " + std::to_string(raw_id) + " is already used by '" +
                           other.name + "' (line " + std::to_string(other.line) + ")");
      if (other.name == m.name)
        FailAt(m.line, "message name '" + m.name + "' is already used (line " +
                           std::to_string(other.line) + ")");
    }
    std::uint64_t used = 0;
    while (IsIdent("SG_")) {
      DbcSignal s = ParseSignal(m);
      std::uint64_t mask = 0;
      if (!SignalBitMask(s, m.dlc, &mask))
        FailAt(s.line, "signal '" + s.name + "' (start bit " + std::to_string(s.start_bit) + ", " +
                           std::to_string(s.length) + " bits) does not fit the " +
                           std::to_string(m.dlc) + " data bytes of message '" + m.name + "'");
      if ((mask & used) != 0)
        FailAt(s.line,
               "signal '" + s.name + "' overlaps another signal of message '" + m.name + "'");
      used |= mask;
      m.signals.push_back(std::move(s));
    }
    dbc_.messages.push_back(std::move(m));
  }

  DbcSignal ParseSignal(const DbcMessage& m) {
    DbcSignal s;
    s.line = tok_.line;
    Advance();
    s.name = Identifier("the signal name after SG_");
    if (tok_.type == Tok::kIdent)
      Fail("signal '" + s.name + "': multiplexed signals ('" + tok_.text +
           "') are not in the DBC subset awdsim reads");
    Expect(':', "after the signal name");
    s.start_bit = static_cast<int>(Integer("the start bit", 0, 63));
    Expect('|', "between start bit and length");
    s.length = static_cast<int>(Integer("the signal length in bits", 1, 64));
    if (s.length > kMaxSignalBits)
      FailAt(s.line, "signal '" + s.name + "' has " + std::to_string(s.length) +
                         " bits; awdsim reads signals of up to " + std::to_string(kMaxSignalBits) +
                         " bits");
    Expect('@', "between length and byte order");
    const long long order = Integer("the byte order (1 Intel, 0 Motorola)", 0, 1);
    s.byte_order = order == 1 ? ByteOrder::kIntel : ByteOrder::kMotorola;
    if (!IsPunct('+') && !IsPunct('-'))
      Fail("expected the sign '+' (unsigned) or '-' (signed) after the byte order, got " +
           Describe(tok_));
    s.is_signed = IsPunct('-');
    Advance();
    Expect('(', "before the factor");
    s.factor = Number("the factor");
    if (s.factor == 0.0) FailAt(s.line, "signal '" + s.name + "': the factor must not be 0");
    Expect(',', "between factor and offset");
    s.offset = Number("the offset");
    Expect(')', "after the offset");
    Expect('[', "before the minimum");
    s.minimum = Number("the minimum");
    Expect('|', "between minimum and maximum");
    s.maximum = Number("the maximum");
    Expect(']', "after the maximum");
    if (s.minimum > s.maximum) FailAt(s.line, "signal '" + s.name + "': minimum is above maximum");
    if (SignalCodec::RawRangeIsEmpty(s))
      FailAt(s.line, "signal '" + s.name + "': the range [min|max] holds no raw value of its " +
                         std::to_string(s.length) + " bits");
    s.unit = String("the unit");
    while (true) {
      s.receivers.push_back(Identifier("a receiving node (or Vector__XXX)"));
      CheckNode(s.receivers.back(), s.line, "receiver");
      if (!IsPunct(',')) break;
      Advance();
    }
    for (const DbcSignal& other : m.signals) {
      if (other.name == s.name)
        FailAt(s.line, "signal name '" + s.name + "' is already used in message '" + m.name +
                           "' (line " + std::to_string(other.line) + ")");
    }
    return s;
  }

  DbcMessage* MessageById(long long raw_id, int line) {
    const bool extended = (raw_id & 0x80000000LL) != 0;
    const auto id = static_cast<std::uint32_t>(raw_id & 0x7FFFFFFFLL);
    for (DbcMessage& m : dbc_.messages) {
      if (m.id == id && m.extended == extended) return &m;
    }
    FailAt(line, "no message with id " + std::to_string(raw_id));
  }

  void ParseComment() {
    const int line = tok_.line;
    Advance();
    if (tok_.type == Tok::kString) {
      dbc_.comment = String("the comment");
    } else if (IsIdent("BU_")) {
      Advance();
      const std::string node = Identifier("the node name");
      CheckNode(node, line, "comment on node");
      String("the comment");
    } else if (IsIdent("BO_")) {
      Advance();
      DbcMessage* m = MessageById(Integer("the message id", 0, 0xFFFFFFFFLL), line);
      m->comment = String("the comment");
    } else if (IsIdent("SG_")) {
      Advance();
      DbcMessage* m = MessageById(Integer("the message id", 0, 0xFFFFFFFFLL), line);
      const std::string name = Identifier("the signal name");
      auto it = std::find_if(m->signals.begin(), m->signals.end(),
                             [&name](const DbcSignal& s) { return s.name == name; });
      if (it == m->signals.end())
        FailAt(line, "message '" + m->name + "' has no signal '" + name + "'");
      it->comment = String("the comment");
    } else {
      Fail("expected a comment string, or BU_, BO_ or SG_ after CM_, got " + Describe(tok_));
    }
    Expect(';', "at the end of the comment");
  }

  void ParseAttributeDefinition() {
    const int line = tok_.line;
    Advance();
    if (!IsIdent("BO_"))
      Fail("awdsim reads message attributes only ('BA_DEF_ BO_ \"Name\" INT min max;'), got " +
           Describe(tok_));
    Advance();
    const std::string name = String("the attribute name");
    if (!IsIdent("INT"))
      Fail("attribute '" + name + "': awdsim reads INT attributes only, got " + Describe(tok_));
    Advance();
    AttributeDef def;
    def.line = line;
    def.min = Integer("the attribute minimum", -2147483648LL, 2147483647LL);
    def.max = Integer("the attribute maximum", -2147483648LL, 2147483647LL);
    if (def.min > def.max) FailAt(line, "attribute '" + name + "': minimum is above maximum");
    Expect(';', "at the end of BA_DEF_");
    if (!attributes_.emplace(name, def).second)
      FailAt(line, "attribute '" + name + "' is defined twice");
  }

  AttributeDef& DefinedAttribute(const std::string& name, int line) {
    auto it = attributes_.find(name);
    if (it == attributes_.end()) FailAt(line, "attribute '" + name + "' has no BA_DEF_ before it");
    return it->second;
  }

  long long AttributeValue(const std::string& name, const AttributeDef& def) {
    const long long v = Integer("the value of attribute '" + name + "'", def.min, def.max);
    return v;
  }

  void ParseAttributeDefault() {
    const int line = tok_.line;
    Advance();
    const std::string name = String("the attribute name");
    AttributeDef& def = DefinedAttribute(name, line);
    def.default_value = AttributeValue(name, def);
    Expect(';', "at the end of BA_DEF_DEF_");
  }

  void ParseAttribute() {
    const int line = tok_.line;
    Advance();
    const std::string name = String("the attribute name");
    const AttributeDef& def = DefinedAttribute(name, line);
    ExpectKeyword("BO_", "(awdsim reads message attributes only)");
    DbcMessage* m = MessageById(Integer("the message id", 0, 0xFFFFFFFFLL), line);
    const long long v = AttributeValue(name, def);
    Expect(';', "at the end of BA_");
    if (name == kCycleTime) {
      m->cycle_time_ms = static_cast<int>(v);
      cycle_time_set_.insert(m->name);
    }
  }

  void Finish() {
    auto it = attributes_.find(std::string(kCycleTime));
    if (it == attributes_.end() || !it->second.default_value) return;
    for (DbcMessage& m : dbc_.messages) {
      if (cycle_time_set_.count(m.name) == 0)
        m.cycle_time_ms = static_cast<int>(*it->second.default_value);
    }
  }

  static constexpr const char* kCycleTime = "GenMsgCycleTime";

  Lexer lex_;
  Token tok_;
  DbcFile dbc_;
  std::map<std::string, AttributeDef, std::less<>> attributes_;
  std::set<std::string> cycle_time_set_;
};

}  // namespace

const DbcMessage* DbcFile::FindMessage(const std::string& name) const {
  for (const DbcMessage& m : messages) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

DbcFile ParseDbc(const std::string& text, const std::string& file_label) {
  return Parser(text, file_label).Parse();
}

DbcFile LoadDbcFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(InputLocation{path, 0, 0, ""},
                     std::string("cannot open the DBC file: ") + std::strerror(err));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseDbc(text.str(), path);
}

std::string DefaultDbcFile() { return AWDSIM_DEFAULT_DBC_FILE; }

}  // namespace awdsim
