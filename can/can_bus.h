#pragma once
/// @file
/// CanBus: the car's CAN bus as the coupling's ECU sees it (thesis ch. 1.2, 3.1, 6.2): every
/// period (10 ms) the senders (ABS, engine ECU) encode the car's true signals into the frames of
/// a DBC file, quantised exactly as the DBC says; the ECU receives each frame delay_samples
/// periods later ("the bus has some time delay", up to 4 samples, ch. 3.1 and 6.2) and holds the
/// last decoded values between frames.
///
///   frame n (t_n = n·period):   bytes_n = encode(truth(t_n))
///   ECU view for t in [t_n, t_n+1):   decode(bytes_(n − delay))
///
/// Before t = 0 the bus is taken to have carried the values of t = 0 (the car starts in steady
/// state), so the first delay periods deliver those. A true value outside a signal's range is
/// clamped to it and counted (clamped_encodings). Reads: BusValues in SI units; writes: the
/// ECU's BusValues and, if asked, a record of every frame sent (for the ASC log). Step()
/// allocates nothing: the frame pipeline and the record are sized at construction.
///
/// The DBC must hold the signals of BusSignal by name (kBusSignalNames) with units the bus can
/// convert (CheckBusDbc); everything else in the file is left unsent.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "can/dbc.h"
#include "can/signal_codec.h"

namespace awdsim {

/// The bus signals the ECU reads, in SI units: speeds m/s (wheel speeds are circumferential
/// speeds at the ABS's coded rolling radius), torque Nm, pedal as a fraction [0, 1], oil
/// temperature degC, flags 0 or 1.
enum class BusSignal : std::size_t {
  kWheelSpeedFL,
  kWheelSpeedFR,
  kWheelSpeedRL,
  kWheelSpeedRR,
  kVehicleSpeed,
  kEngineTorque,
  kAccelerator,
  kBrakeLight,
  kAbsActive,
  kEspActive,
  kOilTemperature,
  kCount
};
inline constexpr std::size_t kBusSignalCount = static_cast<std::size_t>(BusSignal::kCount);

/// The DBC signal name of each BusSignal, in enum order.
inline constexpr std::array<std::string_view, kBusSignalCount> kBusSignalNames = {
    "WheelSpeed_FL", "WheelSpeed_FR", "WheelSpeed_RL",    "WheelSpeed_RR",
    "VehicleSpeed",  "EngineTorque",  "AcceleratorPedal", "BrakeLight",
    "ABS_Active",    "ESP_Active",    "OilTemperature"};

/// One value per BusSignal, indexed by the enum.
using BusValues = std::array<double, kBusSignalCount>;

inline double& At(BusValues& v, BusSignal s) { return v[static_cast<std::size_t>(s)]; }
inline double At(const BusValues& v, BusSignal s) { return v[static_cast<std::size_t>(s)]; }

/// Refuses a DBC that lacks a signal of BusSignal, has one in two messages, or gives one a unit
/// the bus cannot convert (speeds km/h or m/s, torque Nm, pedal % or "", temperature degC;
/// flags any). Throws InputError naming the DBC file and the signal's line.
void CheckBusDbc(const DbcFile& dbc);

/// LoadDbcFile + CheckBusDbc (the scenario loader's check of can.dbc_file). Throws InputError.
void CheckBusDbcFile(const std::string& path);

/// One frame on the bus, as a logger sees it.
struct CanFrame {
  double time_s{0.0};
  std::uint32_t id{0};
  bool extended{false};
  int dlc{8};
  FrameData data{};
};

class CanBus {
 public:
  /// dbc: checked with CheckBusDbc (throws InputError). Frames every period_steps macro steps of
  /// step_s (>= 1), delivered delay_samples (>= 0) periods later. record_steps > 0: record every
  /// frame sent in macro steps [0, record_steps] (frames() for the ASC log); 0: record none.
  CanBus(const DbcFile& dbc, long period_steps, int delay_samples, double step_s,
         long record_steps);

  /// Macro step k (t = k·step_s, called for k = 0, 1, 2, ...): at a frame instant, encodes
  /// `truth` and delivers the frames sent delay_samples periods ago. Allocates nothing.
  void Step(long k, const BusValues& truth);

  /// What the ECU holds now (decoded, delayed), SI units.
  const BusValues& received() const { return received_; }
  /// The quantisation step (one LSB) of a signal, in SI units.
  double Resolution(BusSignal s) const;
  /// How many times a true value had to be clamped to its signal's range, per signal.
  const std::array<long, kBusSignalCount>& clamped_encodings() const { return clamped_; }
  /// Every frame sent so far, in time order (empty unless record_steps > 0).
  const std::vector<CanFrame>& frames() const { return log_; }
  long period_steps() const { return period_steps_; }
  int delay_samples() const { return delay_; }

 private:
  struct Route {
    std::size_t message{0};  // index into messages_
    SignalCodec codec;
    double si_to_dbc{1.0};  // DBC unit per SI unit
    bool flag{false};
  };
  struct Message {
    std::uint32_t id{0};
    bool extended{false};
    int dlc{8};
  };

  void Encode(std::size_t slot, const BusValues& truth);

  long period_steps_;
  int delay_;
  double step_s_;
  long record_steps_;
  std::vector<Message> messages_;  // those carrying a bus signal, by ascending id
  std::vector<Route> routes_;      // one per BusSignal, in enum order
  // frames_[slot · messages + m]: the pipeline of delay + 1 periods
  std::vector<FrameData> frames_;
  BusValues received_{};
  std::array<long, kBusSignalCount> clamped_{};
  std::vector<CanFrame> log_;
};

}  // namespace awdsim
