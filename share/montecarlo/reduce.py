#!/usr/bin/python3
"""Reduces Monte Carlo contacts to p5/p50/p95 bands of the force table.

For every sample (a row of soil-sinkage's filter output: the torque terms of the paper preset)
and every rod position of the axle-kin sweep, the resisting force per direction of motion is
    F(u, s) = sum over both hubs of M(gamma, s) * dgamma/du,
    M(gamma, s) = cos(delta) * (s * (shear_Nm + bulldozing_Nm) + lift_amplitude_Nm * sin(gamma/2))
(share/doc/model.md sections 4 and 6, the formula soil-sinkage's JSON states in model.hub_torque), with
s = +1 for the rod moving toward +u (resisting force F) and s = -1 toward -u (resisting -F).
Output CSV: u_mm and, per direction, p5, p50 and p95 of the resisting force in N.
"""
import argparse
import csv
import json
import math
import sys


def percentile(sorted_values, q):
    """Linear interpolation between closest ranks (numpy's default)."""
    position = q * (len(sorted_values) - 1)
    low = math.floor(position)
    high = min(low + 1, len(sorted_values) - 1)
    return sorted_values[low] + (position - low) * (sorted_values[high] - sorted_values[low])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--contacts", required=True)
    parser.add_argument("--axle", required=True)
    parser.add_argument("--tractor", required=True)
    options = parser.parse_args()
    delta = math.radians(json.load(open(options.tractor))["kingpin_angle_deg"])
    with open(options.contacts) as f:
        # The torque terms are what the bands need; tyre_mode and the flexible tyre's columns
        # (text, or empty for the rigid tyre) are not.
        terms = ("shear_Nm", "bulldozing_Nm", "lift_amplitude_Nm")
        contacts = [{k: float(row[k]) for k in terms} for row in csv.DictReader(f)]
    with open(options.axle) as f:
        axle = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    if not contacts or not axle:
        sys.exit("reduce.py: no samples")
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["u_mm", "pos_p5_N", "pos_p50_N", "pos_p95_N", "neg_p5_N", "neg_p50_N", "neg_p95_N"])
    for point in axle:
        gammas = (math.radians(point["gamma_R_deg"]), math.radians(point["gamma_L_deg"]))
        slopes = (point["dgamma_R_du_rad_per_m"], point["dgamma_L_du_rad_per_m"])
        bands = []
        for s in (1.0, -1.0):
            forces = []
            for c in contacts:
                friction = c["shear_Nm"] + c["bulldozing_Nm"]
                F = sum(math.cos(delta) * (s * friction + c["lift_amplitude_Nm"] * math.sin(g / 2)) * k
                        for g, k in zip(gammas, slopes))
                forces.append(s * F)
            forces.sort()
            bands += [percentile(forces, q) for q in (0.05, 0.50, 0.95)]
        out.writerow(["%.6f" % (point["u_m"] * 1000)] + ["%.3f" % b for b in bands])


if __name__ == "__main__":
    main()
