#!/usr/bin/env python3
"""Raw against filtered pose error of docksight-cli process runs with a filter.

    scripts/compare_filter.py RESULTS.csv TRUTH.csv [RESULTS.csv TRUTH.csv ...]

Each results CSV is from `process ... --filter ID --out RESULTS.csv --truth-out TRUTH.csv`:
its meas_* columns are the solver's pose, its filt_* columns the filter's. For every run, and
for all runs pooled, prints the standard deviation (and the mean) of the error against the
truth of range (m and % of range), bearing and elevation, roll, pitch and yaw (deg), raw and
filtered, over the frames where both are valid, so both rows describe the same frames; and
how many poses the filter rejected, with how many of those were more than 0.5 m off the truth
(real outliers) and how many within it.
Only the standard library: it runs wherever the CLI does.
"""
import csv
import math
import sys

COMPONENTS = ["range_m", "range_pct", "bearing_deg", "elevation_deg", "roll_deg", "pitch_deg", "yaw_deg"]
OUTLIER_M = 0.5


def wrap_deg(angle):
    return (angle + 180.0) % 360.0 - 180.0


def spherical(x, y, z):
    rho = math.sqrt(x * x + y * y + z * z)
    return rho, math.degrees(math.atan2(y, x)), math.degrees(math.asin(max(-1.0, min(1.0, z / rho))))


def errors(pose, truth):
    rho, bearing, elevation = spherical(*pose[:3])
    t_rho, t_bearing, t_elevation = spherical(*truth[:3])
    return [rho - t_rho, 100.0 * (rho - t_rho) / t_rho, wrap_deg(bearing - t_bearing),
            elevation - t_elevation] + [wrap_deg(pose[3 + i] - truth[3 + i]) for i in range(3)]


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def pose_of(row, prefix):
    pose = [number(row[prefix + name]) for name in ("x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg")]
    return pose if all(math.isfinite(v) for v in pose) else None


def run(results_path, truth_path):
    with open(truth_path, newline="") as f:
        truth = {row["frame"]: [float(row[n]) for n in ("x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg")]
                 for row in csv.DictReader(f)}
    raw, filtered = [], []
    rejected = rejected_outliers = raw_valid = filt_valid = 0
    with open(results_path, newline="") as f:
        for row in csv.DictReader(f):
            if row["frame"] not in truth:
                continue
            t = truth[row["frame"]]
            measured = pose_of(row, "meas_")
            estimate = pose_of(row, "filt_") if row["filt_valid"] == "1" else None
            raw_valid += measured is not None
            filt_valid += estimate is not None
            if row["filt_rejected"] == "1":
                rejected += 1
                if measured and math.dist(measured[:3], t[:3]) > OUTLIER_M:
                    rejected_outliers += 1
            if measured and estimate:
                raw.append(errors(measured, t))
                filtered.append(errors(estimate, t))
    return {"raw": raw, "filtered": filtered, "rejected": rejected, "rejected_outliers": rejected_outliers,
            "raw_valid": raw_valid, "filt_valid": filt_valid}


def mean_sd(samples, c):
    values = [s[c] for s in samples]
    n = len(values)
    if n < 2:
        return math.nan, math.nan
    mean = sum(values) / n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def table(name, result):
    print(f"\n{name}: {len(result['raw'])} frames with both poses (raw valid {result['raw_valid']}, "
          f"filtered valid {result['filt_valid']}); rejected {result['rejected']} "
          f"({result['rejected_outliers']} more than {OUTLIER_M} m off the truth, "
          f"{result['rejected'] - result['rejected_outliers']} within it)")
    print(f"{'sd of error':<10}" + "".join(f"{c:>14}" for c in COMPONENTS))
    for label in ("raw", "filtered"):
        print(f"{label:<10}" + "".join(f"{mean_sd(result[label], c)[1]:>14.4f}" for c in range(len(COMPONENTS))))
    print(f"{'mean raw':<10}" + "".join(f"{mean_sd(result['raw'], c)[0]:>14.4f}" for c in range(len(COMPONENTS))))
    print(f"{'mean filt':<10}" + "".join(f"{mean_sd(result['filtered'], c)[0]:>14.4f}" for c in range(len(COMPONENTS))))


def main(arguments):
    if len(arguments) < 2 or len(arguments) % 2:
        print(__doc__, file=sys.stderr)
        return 2
    pooled = {"raw": [], "filtered": [], "rejected": 0, "rejected_outliers": 0, "raw_valid": 0, "filt_valid": 0}
    for i in range(0, len(arguments), 2):
        result = run(arguments[i], arguments[i + 1])
        table(arguments[i], result)
        for key in pooled:
            pooled[key] += result[key]
    if len(arguments) > 2:
        table("all runs", pooled)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
