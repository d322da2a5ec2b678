#!/usr/bin/python3
"""Decodes a `candump -L` log with firmware/chromocap.dbc (python3-canmatrix, an independent
DBC implementation) and checks every signal of every pose against the poses the sender
published (JSON lines, pose_json.h).
Usage: decode_can.py DBC LOG EXPECTED.jsonl FD(0|1) [LOG EXPECTED.jsonl FD ...]
(one Python start for all logs: importing canmatrix is slow in the emulated VM)"""
import json
import sys
from collections import defaultdict

import canmatrix
import canmatrix.formats

FINGERS = ["Thumb", "Index", "Middle", "Ring", "Little"]
JOINTS = ["BaseFlex", "BaseAbd", "MidFlex", "DistFlex"]
TIPS = {"Wrist": 0, "ThumbTip": 4, "IndexTip": 8, "MiddleTip": 12, "RingTip": 16, "LittleTip": 20}


def expected(msg, sig, p, alive):
    found = p["found"]
    q = p["dofs"] if found else [0.0] * 26
    if sig == "Found":
        return 1 if found else 0
    if sig == "Hand":
        return p.get("hand", 0)
    if sig == "Confidence":
        return p["confidence"] if found else 0
    if sig == "AliveCounter":
        return alive
    if sig == "Dropped":
        return 0
    if sig == "Frame":
        return p["frame"] & 0xFFFFFFFF
    if sig == "TimestampMs":
        return (p["timestampNs"] // 1000000) & 0xFFFFFFFF
    for a, axis in enumerate("XYZ"):
        if sig == "Pos" + axis:
            return q[a]
        if sig == "Rot" + axis:
            return q[3 + a]
        for name, j in TIPS.items():
            if sig == name + axis:
                return p["joints3"][j][a] if found else 0
    for f, fname in enumerate(FINGERS):
        for j, jname in enumerate(JOINTS):
            if sig == jname and msg in ("CHROMOCAP_" + fname, "CHROMOCAP_R_" + fname) or sig == fname + "_" + jname:
                return q[6 + 4 * f + j]
    raise KeyError(msg + "." + sig)


def main():
    db = canmatrix.formats.loadp_flat(sys.argv[1])
    args = sys.argv[2:]
    if not args or len(args) % 3:
        sys.exit(__doc__)
    for k in range(0, len(args), 3):
        check(db, args[k], args[k + 1], args[k + 2] == "1")


def check(db, log, exp_path, fd):
    poses = [json.loads(l) for l in open(exp_path)]
    by_alive = defaultdict(dict)  # alive counter -> message name -> decoded signals
    frames = 0
    for line in open(log):
        parts = line.split()
        if len(parts) < 3:
            continue
        ident, _, data = parts[2].partition("#")
        if data.startswith("#"):
            data = data[2:]  # CAN FD: '##<flags nibble><data>'
        frame = db.frame_by_id(canmatrix.ArbitrationId(int(ident, 16)))
        if frame is None:
            sys.exit("unknown CAN ID " + ident)
        raw = bytearray.fromhex(data)
        if len(raw) != frame.size or bool(frame.is_fd) != (len(raw) > 8):
            sys.exit("%s: %d bytes, DBC says %d (fd=%s)" % (frame.name, len(raw), frame.size, frame.is_fd))
        decoded = {k: float(v.phys_value) for k, v in frame.decode(raw).items()}
        by_alive[int(decoded["AliveCounter"])][frame.name] = (frame, decoded)
        frames += 1
    per_pose = 2 if fd else 8
    if frames != per_pose * len(poses):
        sys.exit("received %d frames, expected %d" % (frames, per_pose * len(poses)))
    checked = 0
    for i, p in enumerate(poses):
        msgs = by_alive[i % 256]
        if len(msgs) != per_pose:
            sys.exit("pose %d: %d messages" % (i, len(msgs)))
        for name, (frame, decoded) in msgs.items():
            for s in frame.signals:
                want = expected(name, s.name, p, i % 256)
                got = decoded[s.name]
                # Half a step, plus the float's own precision: a value a few ULPs from a
                # rounding boundary may land on either side (the JSON reference is printed
                # with 8 digits; arm64's compiler contracts a*b+c into one rounding).
                if abs(got - want) > float(s.factor) / 2 + 1e-9 + 1e-6 * abs(want):
                    sys.exit("pose %d %s.%s: decoded %s, sent %s" % (i, name, s.name, got, want))
                checked += 1
    print("decode_can: %s: %d poses, %d frames, %d signals match the DBC decoding" % (log, len(poses), frames, checked))


main()
