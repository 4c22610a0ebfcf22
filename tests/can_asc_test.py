"""A car run's can.asc read back by python-can (Debian python3-can): frame count, ids, timing,
and the vehicle speed decoded by hand with the factor and offset of can/awdsim.dbc against the
run's own timeseries.csv.

usage: can_asc_test.py AWDSIM_EXE SOURCE_DIR OUT_DIR
Exit 77 (CTest: skipped) only if python-can is not installed.
"""
import csv
import os
import re
import shutil
import subprocess
import sys

try:
    import can
except ImportError:
    print("SKIP: python3-can is not installed (apt-get install python3-can; "
          "scripts/install-deps.sh installs it)")
    sys.exit(77)

DURATION_S = 1.0
PERIOD_S = 0.01
DELAY = 2
IDS = [0x1A0, 0x280, 0x288, 0x4A0]  # the shipped DBC's messages, in arbitration order


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def dbc_signal(dbc_text, name):
    """start bit, length, byte order, sign, factor, offset of one SG_ line."""
    m = re.search(r"SG_ " + name + r" : (\d+)\|(\d+)@([01])([+-]) \(([^,]+),([^)]+)\)", dbc_text)
    if not m:
        fail("no signal %s in the DBC" % name)
    return (int(m.group(1)), int(m.group(2)), m.group(3), m.group(4), float(m.group(5)),
            float(m.group(6)))


def main():
    exe, src, out = sys.argv[1:4]
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, "run", os.path.join(src, "scenarios/vehicle/launch_tarmac_2nd_30kmh.yaml"),
           "--out", out, "--set", "duration_s=%g" % DURATION_S, "--set", "can.asc_log=true",
           "--set", "can.delay_samples=%d" % DELAY]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)

    frames = list(can.ASCReader(os.path.join(out, "can.asc")))
    periods = int(round(DURATION_S / PERIOD_S)) + 1  # frames at t = 0, 0.01, ..., 1 s
    if len(frames) != periods * len(IDS):
        fail("%d frames, expected %d" % (len(frames), periods * len(IDS)))
    for i, f in enumerate(frames):
        n = i // len(IDS)
        if f.arbitration_id != IDS[i % len(IDS)] or f.is_extended_id or f.dlc != 8:
            fail("frame %d: id %X dlc %d" % (i, f.arbitration_id, f.dlc))
        if abs(f.timestamp - n * PERIOD_S) > 1e-9 or f.channel != 0:  # channel 1 reads as 0
            fail("frame %d: time %r channel %r" % (i, f.timestamp, f.channel))

    # VehicleSpeed, decoded by hand: Intel unsigned, physical = offset + factor * raw
    with open(os.path.join(src, "can/awdsim.dbc"), encoding="ascii") as f:
        start, length, order, sign, factor, offset = dbc_signal(f.read(), "VehicleSpeed")
    if (start, length, order, sign) != (0, 16, "1", "+"):
        fail("the test decodes VehicleSpeed as 0|16@1+, the DBC says %s" % (start,))
    decoded_kmh = [offset + factor * int.from_bytes(f.data[0:2], "little")
                   for f in frames if f.arbitration_id == 0x1A0]

    with open(os.path.join(out, "timeseries.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    steps_per_period = int(round(PERIOD_S / 0.001))
    for n, kmh in enumerate(decoded_kmh):
        row = rows[n * steps_per_period]
        truth_kmh = float(row["vehicle_speed_m_s"]) * 3.6
        # the DBC's quantisation: within half an LSB (plus the CSV's printing, 1e-9)
        if abs(kmh - truth_kmh) > 0.5 * factor + 1e-9:
            fail("frame %d: decoded %.4f km/h, true %.6f km/h" % (n, kmh, truth_kmh))
        # and the ECU saw that frame DELAY periods later
        if n + DELAY < periods:
            seen_kmh = float(rows[(n + DELAY) * steps_per_period]["bus_vehicle_speed_m_s"]) * 3.6
            if abs(seen_kmh - kmh) > 1e-9:
                fail("frame %d: ECU saw %.6f km/h %d periods later, frame says %.6f"
                     % (n, seen_kmh, DELAY, kmh))
    if decoded_kmh[-1] - decoded_kmh[0] < 1.0:
        fail("the launch should gain over 1 km/h in %g s" % DURATION_S)
    print("OK: %d frames, VehicleSpeed %.2f -> %.2f km/h" % (len(frames), decoded_kmh[0],
                                                           decoded_kmh[-1]))


if __name__ == "__main__":
    main()
