#pragma once
/// @file
/// The frames of a run as a Vector ASC log (the text format of CANalyzer, which the thesis used
/// to watch the coupling's bus, ch. 6.2), readable by python-can's can.ASCReader:
///
///     date Thu Jan 1 12:00:00.000 am 1970
///     base hex  timestamps absolute
///     internal events logged
///     // version 7.0.0
///     Begin Triggerblock Thu Jan 1 12:00:00.000 am 1970
///        0.000000 Start of measurement
///        0.010000 1  1A0             Rx   d 8 00 11 22 33 44 55 66 77
///     End TriggerBlock
///
/// Channel 1, identifiers in hex (extended ones with a trailing x), timestamps in seconds of
/// simulated time. The date is the Unix epoch: a simulation has no wall-clock start, and the
/// file must be the same bit for bit for the same run.

#include <string>
#include <vector>

#include "can/can_bus.h"

namespace awdsim {

std::string AscLog(const std::vector<CanFrame>& frames);

}  // namespace awdsim
