#!/usr/bin/env python3
"""Regenerates oblique_impacts.csv: LIGGGHTS' own result for the oblique impacts of IceBond's scene
`impact` (sphere-sphere and sphere-plane, its defaults, restitution-model=liggghts to compare).

usage: make_oblique_impacts.py [LIGGGHTS_BINARY] (default: liggghts, Debian's package `liggghts`)

Runs in.oblique_sphere_sphere and in.oblique_sphere_plane for each case below in a temporary folder
and writes, per case, sphere 1's velocity and spin at the end of the run (long after separation; with
no gravity they stay constant), in the signs of IceBond's summary.ini: tangential_velocity_after
along the tangential speed, spin_after positive when rolling with it (sphere-plane: omega_y;
sphere-sphere: -omega_z), restitution = separation over approach normal speed."""
import csv
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DT = 1e-5       # IceBond's impact default
STEPS = 3000    # 30 ms: approach (3.8 or 7.6 ms) and contact (< 8 ms), then free flight
CASES = [(mode, e, vt) for mode in ("sphere-sphere", "sphere-plane") for e in (0.5, 0.1) for vt in (0.2, 2.0)]


def run(binary, mode, e, vt, work):
    deck = os.path.join(HERE, "in.oblique_" + mode.replace("-", "_"))
    dump = os.path.join(work, "final.dump")
    cmd = [binary, "-in", deck, "-log", os.path.join(work, "log.liggghts"), "-screen", "none",
           "-var", "e", repr(e), "-var", "vt", repr(vt), "-var", "dt", repr(DT), "-var", "steps", str(STEPS),
           "-var", "out", dump]
    subprocess.run(cmd, check=True, cwd=work)
    with open(dump) as f:
        lines = f.read().splitlines()
    # the dump holds step 0 and the last step: read the last snapshot
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    atoms = {}
    for l in lines[start + 1:]:
        w = l.split()
        atoms[int(w[0])] = [float(x) for x in w[1:]]
    x, y, z, vx, vy, vz, wx, wy, wz = atoms[1]
    if mode == "sphere-plane":
        return vz / 1.0, vx, wy  # restitution: rebound over the 1 m/s approach
    vx2 = atoms[2][3]
    return (vx2 - vx) / 1.0, vy, -wz


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "liggghts"
    version = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "liggghts"], capture_output=True, text=True).stdout
    rows = []
    for mode, e, vt in CASES:
        with tempfile.TemporaryDirectory() as work:
            rest, vtan, spin = run(binary, mode, e, vt, work)
        rows.append((mode, e, 1.0, vt, DT, rest, vtan, spin))
        print("%-13s e %.1f vt %.1f: restitution %.6f, v_t after %.9f m/s, spin after %.9f rad/s" % (mode, e, vt, rest, vtan, spin))
    out = os.path.join(HERE, "oblique_impacts.csv")
    with open(out, "w", newline="") as f:
        f.write("# LIGGGHTS %s (Debian package liggghts), written by make_oblique_impacts.py\n" % (version or "?"))
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["mode", "restitution_input", "normal_speed_m_per_s", "tangential_speed_m_per_s", "dt_s",
                    "restitution_measured", "tangential_velocity_after_m_per_s", "spin_after_rad_per_s"])
        for r in rows:
            w.writerow([r[0], r[1], r[2], r[3], r[4]] + ["%.10g" % v for v in r[5:]])
    print("wrote", out)


if __name__ == "__main__":
    main()
