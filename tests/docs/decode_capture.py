#!/usr/bin/env python3
"""Decodes a candump -L capture of a skid-fw + skid-plant run with docs/skid.dbc through canmatrix (an
independent DBC library) and checks it against the firmware's control CSV:
  - every frame on the bus is a message of the DBC, with the DBC's length (except the readiness marker);
  - every node's periodic heartbeat is on the bus (not only its boot-up);
  - the rated torque is the value the drives answered for 0x6076 (SDO upload, from the DBC's SDO signals);
  - the run starts at the first SYNC after which the four DriveFeedback statuswords show operation
    enabled; for each CSV row i (one row per cycle), the LocalizationPose / LocalizationTwist after SYNC
    k0 + i decode to the CSV's measured X, Y, theta (modulo 2 pi), vx, vy, omega, and the TorqueTargets
    frame after it (percent of the rated torque) to the CSV's torque commands; the last row is the final
    state, which sends no targets (the frame after it is the stop's first braking step), so its torques
    are not compared.
usage: decode_capture.py DBC CAPTURE CONTROL_CSV [MARKER_ID_HEX]"""
import csv
import math
import re
import sys

import canmatrix
import canmatrix.formats


def fail(msg):
    print("decode_capture: FAIL: " + msg)
    sys.exit(1)


def main():
    dbc, capture, control_csv = sys.argv[1:4]
    marker = int(sys.argv[4], 16) if len(sys.argv) > 4 else None
    db = canmatrix.formats.loadp_flat(dbc)
    line_re = re.compile(r"^\(\d+\.\d+\) \S+ ([0-9A-F]{3})#([0-9A-F]*)$")
    frames = []
    for line in open(capture):
        m = line_re.match(line.strip())
        if not m:
            fail("unexpected capture line: " + line.strip())
        cob, data = int(m.group(1), 16), bytes.fromhex(m.group(2))
        if cob != marker:
            frames.append((cob, data))
    if not frames:
        fail("empty capture")

    unknown = {}
    decoded = []
    for cob, data in frames:
        msg = db.frame_by_id(canmatrix.ArbitrationId(cob))
        if msg is None:
            unknown[cob] = unknown.get(cob, 0) + 1
            continue
        if cob != 0x080 and len(data) != msg.size:
            fail("%s (0x%03X): %d bytes on the bus, %d in the DBC" % (msg.name, cob, len(data), msg.size))
        values = {name: s.phys_value for name, s in msg.decode(data).items()}
        decoded.append((cob, msg.name, values))
    if unknown:
        fail("frames the DBC does not know: " + ", ".join("0x%03X (%d)" % kv for kv in sorted(unknown.items())))
    names = {name for _, name, _ in decoded}
    print("decode_capture: %d frames, all %d identifiers in the DBC: %s" % (len(decoded), len(names), " ".join(sorted(names))))

    # Every node's heartbeat producer (0x1017 = 100 ms) is heard, not only its boot-up (state 0).
    for node in (1, 2, 3, 4, 16):
        beats = [v for _, name, v in decoded if name == "Heartbeat%d" % node and int(v["NmtState%d" % node]) != 0]
        if not beats:
            fail("no heartbeat (other than the boot-up) from node %d" % node)

    rated = {}
    for cob, name, v in decoded:
        if name.startswith("SdoResponse") and int(v[[k for k in v if k.startswith("SdoIndex")][0]]) == 0x6076:
            node = cob - 0x580
            rated[node] = float(v["SdoData%d" % node]) * 1e-3  # mN m
    if sorted(rated) != [1, 2, 3, 4]:
        fail("0x6076 answers found for nodes %s" % sorted(rated))

    # Frames after each SYNC, up to the next one.
    cycles = []
    for cob, name, v in decoded:
        if name == "SYNC":
            cycles.append({})
        elif cycles:
            cycles[-1][name] = v
    k0 = None
    for k, c in enumerate(cycles):
        sws = [c.get("DriveFeedback%d" % w, {}).get("Statusword%d" % w) for w in range(1, 5)]
        if all(sw is not None and (int(sw) & 0x6F) == 0x27 for sw in sws):
            k0 = k
            break
    if k0 is None:
        fail("no SYNC with all four drives in operation enabled")

    rows = list(csv.DictReader(open(control_csv)))
    if len(rows) < 2:
        fail("control CSV has %d rows" % len(rows))
    worst = 0.0
    for i, row in enumerate(rows):
        c = cycles[k0 + i]
        pose, twist, tgt = c.get("LocalizationPose"), c.get("LocalizationTwist"), c.get("TorqueTargets")
        if pose is None or twist is None or tgt is None:
            fail("cycle %d: localization or target frame missing" % i)
        pairs = [("X_m", float(pose["X"])), ("Y_m", float(pose["Y"])), ("vx_mps", float(twist["Vx"])),
                 ("vy_mps", float(twist["Vy"])), ("omega_radps", float(twist["Omega"]))]
        for w in range(1, 5):
            if i == len(rows) - 1:
                break  # the final state: no targets of its own
            pairs.append(("torque_cmd_%d_nm" % w, float(tgt["TargetTorque%d" % w]) * 1e-2 * rated[w]))
        for key, from_bus in pairs:
            d = abs(float(row[key]) - from_bus)
            worst = max(worst, d)
            if d > 1e-6 * max(1.0, abs(from_bus)):
                fail("cycle %d: %s is %s in the CSV, %.9g from the DBC" % (i, key, row[key], from_bus))
        dth = math.remainder(float(row["theta_rad"]) - float(twist["Theta"]), 2 * math.pi)
        if abs(dth) > 1e-6:
            fail("cycle %d: theta_rad %s vs %.9g (mod 2 pi)" % (i, row["theta_rad"], float(twist["Theta"])))
    print("decode_capture: %d cycles from SYNC %d: CSV and DBC agree (largest difference %.3g)" % (len(rows), k0 + 1, worst))
    print("decode_capture: OK")


if __name__ == "__main__":
    main()
