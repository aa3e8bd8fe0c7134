#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_pose_datagram (tests/fuzz/corpus/pose_datagram/): pose
datagrams in both encodings, written from the byte layout README.md documents (not by DockSight's
encoder, so the replay also checks that the decoder reads the documented layout), and near
misses the decoder must refuse. Run it again after a format change:

    tests/fuzz/make_pose_datagram_corpus.py
"""
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "pose_datagram")
STATES = {"Initializing": 1, "Acquiring": 2, "Tracking": 3, "Lost": 4}
SOURCES = {"none": 0, "solver": 1, "filter": 2}
POSE = ["x_m", "y_m", "z_m", "range_m", "bearing_deg", "elevation_deg", "roll_deg", "pitch_deg", "yaw_deg"]


def tracking():
    pose = dict(x_m=7.41, y_m=0.32, z_m=-0.11, roll_deg=5.4, pitch_deg=-1.2, yaw_deg=179.5)
    pose["range_m"] = math.sqrt(pose["x_m"] ** 2 + pose["y_m"] ** 2 + pose["z_m"] ** 2)
    pose["bearing_deg"] = math.degrees(math.atan2(pose["y_m"], pose["x_m"]))
    pose["elevation_deg"] = math.degrees(math.asin(pose["z_m"] / pose["range_m"]))
    covariance = [0.0] * 36
    for i in range(6):
        covariance[i * 6 + i] = 1e-4 if i < 3 else 3e-4
    covariance[5] = covariance[30] = 1e-5
    return dict(version=1, frame_timestamp_ns=1734400000123456789, send_time_ns=1734400000125456789,
                frame_sequence=1234, state="Tracking", single_frame=False, pose_valid=True, homing_only=False,
                pose_source="filter", n_leds=5, identity_confidence=0.93, ambiguous=False,
                covariance=covariance, **pose)


def no_pose():
    return dict(version=1, frame_timestamp_ns=100000000, send_time_ns=1734400000000000000, frame_sequence=1,
                state="Acquiring", single_frame=False, pose_valid=False, homing_only=False, pose_source="none",
                n_leds=0, identity_confidence=None, ambiguous=False, covariance=None,
                **{name: None for name in POSE})


def homing():
    d = no_pose()
    d.update(state="Tracking", homing_only=True, pose_source="solver", n_leds=1, identity_confidence=0.6,
             bearing_deg=-3.5, elevation_deg=1.25, ambiguous=True)
    return d


def nan_if_none(value):
    return float("nan") if value is None else float(value)


def binary(d):
    flags = (1 if d["pose_valid"] else 0) | (2 if d["homing_only"] else 0) | (4 if d["single_frame"] else 0) | \
            (8 if d["ambiguous"] else 0)
    head = b"DSPD" + struct.pack("<HHqqQBBBBI", d["version"], 408, d["frame_timestamp_ns"], d["send_time_ns"],
                                 d["frame_sequence"], STATES[d["state"]], SOURCES[d["pose_source"]], flags, 0, d["n_leds"])
    body = struct.pack("<9d", *[nan_if_none(d[name]) for name in POSE])
    body += struct.pack("<d", nan_if_none(d["identity_confidence"]))
    covariance = d["covariance"] or [None] * 36
    body += struct.pack("<36d", *[nan_if_none(v) for v in covariance])
    data = head + body
    assert len(data) == 408
    return data


def json_form(d):
    return json.dumps(dict(format="docksight-pose", **d), separators=(",", ":")).encode()


def write(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, d in (("tracking", tracking()), ("no-pose", no_pose()), ("homing", homing())):
        write(name + ".bin", binary(d))
        write(name + ".json", json_form(d))
    good = binary(tracking())
    write("refused-magic.bin", b"DSPX" + good[4:])
    write("refused-version.bin", good[:4] + struct.pack("<H", 2) + good[6:])
    write("refused-short.bin", good[:200])
    write("refused-long.bin", good + b"\0\0\0\0")
    write("refused-declared-size.bin", good[:6] + struct.pack("<H", 400) + good[8:])
    write("refused-state.bin", good[:32] + b"\x09" + good[33:])
    d = tracking()
    d["version"] = 7
    write("refused-version.json", json_form(d))
    d = tracking()
    del d["frame_sequence"]
    write("refused-missing-field.json", json_form(d))
    write("refused-malformed.json", json_form(tracking())[:-9])
    d = tracking()
    d["covariance"] = d["covariance"][:35]
    write("refused-covariance.json", json_form(d))


if __name__ == "__main__":
    main()
