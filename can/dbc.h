#pragma once
/// @file
/// A strict reader for the subset of the Vector DBC format awdsim uses: VERSION, NS_, BS_, BU_,
/// BO_ (standard 11-bit and extended 29-bit ids, DLC 0–8) with their SG_ signals (no
/// multiplexing), CM_ comments (global, BU_, BO_, SG_), and integer message attributes
/// (BA_DEF_ BO_ ... INT, BA_DEF_DEF_, BA_ ... BO_), of which GenMsgCycleTime is kept. Anything
/// else (VAL_, SIG_VALTYPE_, multiplexed signals, float signals) is refused: an InputError
/// naming `file:line` and what was expected, never a silent skip.
///
/// A signal line reads
///     SG_ <name> : <start bit>|<length>@<byte order><sign> (<factor>,<offset>) [<min>|<max>]
///         "<unit>" <receiver>[,<receiver>...]
/// with byte order 1 = Intel (little endian; start bit = the LSB) and 0 = Motorola (big endian;
/// start bit = the MSB in the DBC's sawtooth numbering, bit 7 of byte 0 is bit 7, bit 0 of byte 1
/// is bit 8), sign + unsigned, - two's complement. The physical value is offset + factor·raw.

#include <cstdint>
#include <string>
#include <vector>

namespace awdsim {

enum class ByteOrder { kIntel, kMotorola };

struct DbcSignal {
  std::string name;
  int start_bit{0};  ///< DBC start bit, [0, 63]
  int length{1};     ///< bits, [1, 64]
  ByteOrder byte_order{ByteOrder::kIntel};
  bool is_signed{false};  ///< two's complement raw value
  double factor{1.0};     ///< physical per raw LSB, != 0
  double offset{0.0};     ///< physical at raw 0
  double minimum{0.0};    ///< physical range [minimum, maximum]; [0|0] means "the raw range"
  double maximum{0.0};
  std::string unit;
  std::vector<std::string> receivers;
  std::string comment;
  int line{0};  ///< line of the SG_ in the file
};

struct DbcMessage {
  std::uint32_t id{0};  ///< CAN identifier (without the DBC's extended-id flag bit 31)
  bool extended{false};
  std::string name;
  int dlc{8};  ///< data bytes, [0, 8]
  std::string sender;
  std::vector<DbcSignal> signals;
  std::string comment;
  int cycle_time_ms{0};  ///< GenMsgCycleTime (attribute or its default), 0 if none
  int line{0};           ///< line of the BO_ in the file
};

struct DbcFile {
  std::string path;  ///< as given (messages name it)
  std::string version;
  std::vector<std::string> nodes;
  std::vector<DbcMessage> messages;  ///< in file order
  std::string comment;

  /// The message with this name, or nullptr.
  const DbcMessage* FindMessage(const std::string& name) const;
};

/// Parses DBC text; `file_label` names it in error messages. Throws InputError (file:line).
DbcFile ParseDbc(const std::string& text, const std::string& file_label);

/// Reads and parses the file at `path`. Throws InputError (cannot open, or a parse error).
DbcFile LoadDbcFile(const std::string& path);

/// The DBC shipped in the repository, can/awdsim.dbc (absolute path).
std::string DefaultDbcFile();

}  // namespace awdsim
