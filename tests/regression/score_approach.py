#!/usr/bin/env python3
"""Scores a closed-loop approach (docksight-cli process ... --out R --truth-out T) the way a
docking controller sees it: when the first 6-DOF pose came, how often a pose follows, how
often every visible LED is used, and how often a pose is wrong.

    tests/regression/score_approach.py results.csv truth.csv [--json]
"""
import csv
import json
import math
import sys


def rows(path):
    with open(path, newline="") as f:
        return {int(float(r["frame"])): r for r in csv.DictReader(f)}


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    results, truth = rows(argv[1]), rows(argv[2])
    led_ids = [k[: -len("_visible")] for k in next(iter(truth.values())).keys() if k.endswith("_visible")]
    frames = sorted(f for f in results if f in truth)
    first = None
    after = valid_after = 0
    four_visible = four_used = 0
    valid = wrong = 0
    for f in frames:
        r, t = results[f], truth[f]
        six_dof = r["pose_valid"] == "1" and r.get("homing_only", "0") != "1"
        visible = sum(t[f"{led}_visible"] == "1" for led in led_ids)
        true_position = [number(t["x_m"]), number(t["y_m"]), number(t["z_m"])]
        true_range = math.sqrt(sum(v * v for v in true_position))
        if six_dof and first is None:
            first = (f, true_range)
        if first is not None:
            after += 1
            valid_after += six_dof
        if visible >= 4 and first is not None:
            four_visible += 1
            four_used += six_dof and int(float(r["n_leds"])) >= 4
        if six_dof:
            valid += 1
            error = math.sqrt(sum((number(r[k]) - v) ** 2 for k, v in zip(("x_m", "y_m", "z_m"), true_position)))
            wrong += error > 0.05 * true_range
    figures = {
        "frames": len(frames),
        "first_pose_frame": first[0] if first else None,
        "first_pose_range_m": round(first[1], 2) if first else None,
        "coverage_after_first_pose": round(valid_after / after, 4) if after else 0.0,
        "frames_4plus_visible_after_first": four_visible,
        "share_4plus_used": round(four_used / four_visible, 4) if four_visible else None,
        "valid_poses": valid,
        "share_wrong_over_5pct": round(wrong / valid, 4) if valid else None,
    }
    if "--json" in argv:
        print(json.dumps(figures))
    else:
        print(" ".join(f"{k}={v}" for k, v in figures.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
