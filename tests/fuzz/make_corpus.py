#!/usr/bin/env python3
"""Writes the seed corpus of the frame fuzz targets (tests/fuzz/corpus/<target>/): frames of the protocol of
docs/can-protocol.md as the fuzz records of tests/fuzz/fuzz_input.hpp, [op][id LE32][dlc][8 data bytes].
The parser targets' seeds are the repository's scenario files and a robot file (copied by this script too).
    tests/fuzz/make_corpus.py            (from the repository root; rewrites the generated seeds)
"""
import os
import shutil
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")
DRIVES = [1, 2, 3, 4]
LOC = 16


def rec(cob, data=b"", op=0):
    """One record: op (top three bits: the target's operation), standard id, the DLC and 8 data bytes."""
    data = bytes(data)
    return bytes([op << 5]) + struct.pack("<I", cob) + bytes([len(data)]) + data.ljust(8, b"\0")


def step(op=5):
    """A record whose op is not a frame for the node (control_node: 5 = one lock-step step)."""
    return bytes([op << 5]) + b"\0" * 13


def sync(counter):
    return rec(0x080, [counter])


def feedback(node, statusword=0x0237, torque_permille=0, velocity_mradps=0):
    return rec(0x180 + node, struct.pack("<Hhi", statusword, torque_permille, velocity_mradps))


def position(node, pos_1e4rad):
    return rec(0x280 + node, struct.pack("<i", pos_1e4rad))


def pose(x_1e4m, y_1e4m):
    return rec(0x190, struct.pack("<ii", x_1e4m, y_1e4m))


def twist(theta_bam, vx_mmps, vy_mmps, omega_mradps):
    return rec(0x290, struct.pack("<hhhh", theta_bam, vx_mmps, vy_mmps, omega_mradps))


def cycle(k):
    """The frames of one control cycle: SYNC, the drives' TPDO1, one position, the localization's two TPDOs."""
    out = sync(k % 240 + 1)
    out += b"".join(feedback(n, 0x0237, 120 * n, 2500) for n in DRIVES)
    out += position(DRIVES[k % 4], 1000 * k)
    out += pose(5000 * k, 300 * k) + twist(1800, 500, 0, -2200)
    return out


def sdo_upload_response(node, index, sub, value, size):
    cmd = 0x43 | ((4 - size) << 2)
    return rec(0x580 + node, struct.pack("<BHBI", cmd, index, sub, value))


def sdo_download_response(node, index, sub):
    return rec(0x580 + node, struct.pack("<BHBI", 0x60, index, sub, 0))


def sdo_abort(node, index, sub, code, to_server=False):
    return rec((0x600 if to_server else 0x580) + node, struct.pack("<BHBI", 0x80, index, sub, code))


def sdo_request(node, index, sub, value=None, size=4, op=0):
    if value is None:
        return rec(0x600 + node, struct.pack("<BHBI", 0x40, index, sub, 0), op)
    cmd = 0x23 | ((4 - size) << 2)
    return rec(0x600 + node, struct.pack("<BHBI", cmd, index, sub, value), op)


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def frames():
    boot = b"".join(rec(0x700 + n, [0]) for n in DRIVES + [LOC])
    heartbeats = b"".join(rec(0x700 + n, [0x05]) for n in DRIVES + [LOC])
    emcy = rec(0x081, struct.pack("<HB5s", 0x8130, 0x11, b"\1\2\3\4\5")) + rec(0x082, struct.pack("<HB5s", 0, 0, b""))
    nmt = rec(0x000, [0x01, 0]) + rec(0x000, [0x02, 3]) + rec(0x000, [0x82, 0]) + rec(0x000, [0x81, 16])
    targets = rec(0x200, struct.pack("<hhhh", 1000, -1000, 3333, -3333)) + rec(0x201, struct.pack("<H", 0x000F))
    sdo = (sdo_upload_response(1, 0x6076, 0, 30000, 4) + sdo_download_response(2, 0x6072, 0) +
           sdo_abort(3, 0x1019, 0, 0x06090030) + sdo_request(4, 0x6060, 0, 10, 1) + sdo_request(4, 0x6041, 0))
    return {
        "boot-up-and-heartbeats": boot + heartbeats,
        "run-cycles": b"".join(cycle(k) for k in range(6)),
        "emcy-and-nmt": emcy + nmt,
        "targets-and-controlwords": targets,
        "sdo-frames": sdo,
        # the localization's no-fix pose (X = Y = 0x80000000), and each coordinate alone at that value
        "pose-no-fix": pose(-2**31, -2**31) + pose(-2**31, 300) + pose(5000, -2**31) + cycle(1),
    }


def main():
    seeds = frames()
    for name, data in seeds.items():
        write("canopen_decoders", name, data)
        write("emulated_drives", name, data + bytes([7 << 5]) + b"\x80" + b"\0" * 12)
    # control_node: the node is running when the input starts; frames to it (op 0), steps (op 5), time (op 6).
    run = b"".join(cycle(k) + step() for k in range(4))
    write("control_node", "run-cycles-with-steps", run)
    write("control_node", "late-emcy", step() * 3 + rec(0x081, struct.pack("<HB5s", 0x8130, 0x11, b"")) + step() * 3)
    write("control_node", "heartbeat-state-change", step() * 2 + rec(0x702, [0x7F]) + step() * 2)
    write("control_node", "time-jump", step() + bytes([6 << 5]) + struct.pack("<I", 400000) + b"\0" * 9 + step())
    write("control_node", "torn-feedback", sync(1) + feedback(1) + feedback(2) + step() + step())
    # sdo: op 0 frames to the server (node 4), op 2 starts a transfer, op 3 advances time, op 4+ to the client.
    server = (sdo_request(4, 0x1017, 0, 100, 2) + sdo_request(4, 0x6076, 0) + sdo_request(4, 0x6041, 0, 5, 2) +
              sdo_request(4, 0x1400, 1, 0x80000204, 4) + sdo_request(4, 0x1600, 0, 0, 1) + sdo_abort(4, 0x6072, 0, 0x05040000, True))
    write("sdo", "server-requests", server)
    start_read = bytes([2 << 5]) + b"\0" * 5 + bytes([4, 0x76, 0x60, 0, 1 | (4 << 1), 0, 0, 0])
    start_write = bytes([2 << 5]) + b"\0" * 5 + bytes([4, 0x72, 0x60, 0, 0 | (2 << 1), 0xE8, 0x03, 0])
    write("sdo", "client-read-6076", start_read + bytes([4 << 5]) + sdo_upload_response(4, 0x6076, 0, 30000, 4)[1:])
    write("sdo", "client-write-abort", start_write + bytes([4 << 5]) + sdo_abort(4, 0x6072, 0, 0x06090031)[1:])
    write("sdo", "client-timeout", start_read + bytes([3 << 5]) + struct.pack("<I", 150000) + b"\0" * 9)
    # Parsers: the repository's scenarios and a robot file.
    for f in sorted(os.listdir(os.path.join(ROOT, "scenarios"))):
        if f.endswith(".yaml"):
            shutil.copy(os.path.join(ROOT, "scenarios", f), os.path.join(CORPUS, "scenario_parser", f))
    sim = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "host", "sim_host", "apps", "skid-sim")
    os.makedirs(os.path.join(CORPUS, "robot_file_parser"), exist_ok=True)
    for name in ("paper-poly", "example-yard-loop"):
        subprocess.run([sim, "robot-config", os.path.join(ROOT, "scenarios", name + ".yaml"), "--out",
                        os.path.join(CORPUS, "robot_file_parser", name + ".robot.yaml")], check=True)


if __name__ == "__main__":
    main()
