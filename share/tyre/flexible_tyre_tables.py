#!/usr/bin/python3
"""The flexible tyre's documented tables (share/doc/model.md section 11), printed from the tools.
Documented, not fitted: nothing here feeds back into the model.

Usage: flexible_tyre_tables.py switch-jump|parking-torque [--bin DIR] [--data DIR]

switch-jump: for every tractor x soil x preset, the rigid wheel's peak pressure sigma_max, the
inflation pressure of the switch p_i* = sigma_max - p_c, and the contact just above the switch
(the rigid wheel) and just below it (the flat patch at p_g = sigma_max (1 - 1e-9)): patch length,
sinkage and the torque terms M_sh + M_bu + M_roll (the hub's friction torque straight ahead,
before cos delta). A switch at p_i* <= 0 cannot be reached: that tyre stays rigid at every
inflation pressure. On a rigid surface there is no switch (the flexible tyre always flattens).

parking-torque: on asphalt, for both tractors, one wheel under half the front-axle load (the
extended preset's W), p_i from 0.8 to 2.4 bar and p_g = p_i + p_c:
  * ours, from soil-sinkage --soil asphalt --model extended --inflation-bar p_i: the shear torque
    about the contact centre (--wheel rolling) and with the rolling term M_roll = d*R_c added,
    and the shear torque of the locked wheel about the kingpin's ground point (--wheel locked);
  * Gough's form (mu/3) W^1.5 / sqrt(p_g);
  * the uniform circular patch of the same area, (2/3) mu W a, a = sqrt(W/(pi p_g));
  * the hydraulic-steering catalogues' sizing rule T = W_axle f sqrt(B^2/8 + E^2), f = 0.7 (the
    rule's upper value), B the tyre width, E the kingpin offset at the ground d = e + r tan(delta),
    halved for one of the axle's two kingpins.

Each prints one Markdown table (N m); share/doc/model.md section 11 holds their output and a test
(cli.flexible_tyre_pipeline) checks that they agree.
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def soil_sinkage(options, args):
    env = {"PATH": "/usr/bin:/bin", "LC_ALL": "C", "DUTYCYCLE_DATA_DIR": options.data}
    proc = subprocess.run([os.path.join(options.bin, "soil-sinkage")] + args, capture_output=True, env=env)
    if proc.returncode != 0:
        sys.exit("flexible_tyre_tables.py: soil-sinkage %s: %s" % (" ".join(args), proc.stderr.decode().strip()))
    return json.loads(proc.stdout)


def friction(report):
    t = report["torque"]
    return t["shear_Nm"] + t["bulldozing_Nm"] + t["rolling_Nm"]


def switch_jump(options):
    print("| tractor | soil | preset | sigma_max bar | p_i* bar | L rigid -> flat m | z rigid -> flat cm | M rigid -> flat N m | jump |")
    print("|---|---|---|---|---|---|---|---|---|")
    for tractor in ("t4-75-4rm", "t6-180"):
        with open(os.path.join(options.data, "tractors", tractor + ".json")) as f:
            catalog = json.load(f)
        p_c = catalog["tyre"]["carcass_stiffness_pressure_Pa"]
        for soil in ("standard-sandy-loam", "fertile-loam", "moist-heavy-clay"):
            for preset in ("paper", "extended"):
                common = ["--soil", soil, "--tractor", tractor, "--model", preset]
                rigid = soil_sinkage(options, common)
                sigma_max = rigid["rigid_peak_pressure_Pa"]
                p_switch = sigma_max - p_c
                name = catalog["name"].replace("New Holland ", "")
                head = "| %s | %s | %s | %.3f | %.3f |" % (name, soil, preset, sigma_max / 1e5, p_switch / 1e5)
                if p_switch <= 0:
                    print(head + " %.3f | %.2f | %.0f | never flat |" % (
                        rigid["contact_length_m"], 100 * rigid["sinkage_m"], friction(rigid)))
                    continue
                p_i = (sigma_max * (1 - 1e-9) - p_c) / 1e5
                flat = soil_sinkage(options, common + ["--inflation-bar", repr(p_i)])
                assert flat["tyre_mode"] == "flexible"
                print(head + " %.3f -> %.3f | %.2f -> %.2f | %.0f -> %.0f | %+.0f %% |" % (
                    rigid["contact_length_m"], flat["contact_length_m"], 100 * rigid["sinkage_m"],
                    100 * flat["sinkage_m"], friction(rigid), friction(flat),
                    100 * (friction(flat) / friction(rigid) - 1)))


def parking_torque(options):
    with open(os.path.join(options.data, "soils", "asphalt.json")) as f:
        mu = json.load(f)["friction_coefficient"]
    print("| tractor | p_i bar | L_f m | ours: centre | ours: centre + M_roll | ours: locked | Gough | circle | rule f = 0.7, per wheel |")
    print("|---|---|---|---|---|---|---|---|---|")
    for tractor in ("t4-75-4rm", "t6-180"):
        with open(os.path.join(options.data, "tractors", tractor + ".json")) as f:
            catalog = json.load(f)
        p_c = catalog["tyre"]["carcass_stiffness_pressure_Pa"]
        b = catalog["tyre"]["width_m"]
        r = catalog["tyre"]["radius_m"]
        E = catalog["kingpin_offset_m"] + r * math.tan(math.radians(catalog["kingpin_angle_deg"]))
        W_axle = catalog["front_axle_load_N"]
        rule = W_axle * 0.7 * math.sqrt(b * b / 8 + E * E) / 2
        for tenths in range(8, 25, 4):
            p_i = tenths / 10
            common = ["--soil", "asphalt", "--tractor", tractor, "--model", "extended", "--inflation-bar", "%.1f" % p_i]
            rolling = soil_sinkage(options, common)
            locked = soil_sinkage(options, common + ["--wheel", "locked"])
            W = rolling["wheel_load_N"]
            p_g = rolling["ground_pressure_Pa"]
            gough = mu / 3 * W ** 1.5 / math.sqrt(p_g)
            circle = 2 / 3 * mu * W * math.sqrt(W / (math.pi * p_g))
            t = rolling["torque"]
            print("| %s | %.1f | %.3f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |" % (
                catalog["name"].replace("New Holland ", ""), p_i, rolling["contact_length_m"], t["shear_Nm"],
                t["shear_Nm"] + t["rolling_Nm"], locked["torque"]["shear_Nm"], gough, circle, rule))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("table", choices=["switch-jump", "parking-torque"])
    parser.add_argument("--bin", default=os.path.join(ROOT, "build", "apps"))
    parser.add_argument("--data", default=ROOT)
    options = parser.parse_args()
    (switch_jump if options.table == "switch-jump" else parking_torque)(options)


if __name__ == "__main__":
    main()
