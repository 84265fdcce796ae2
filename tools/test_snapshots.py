#!/usr/bin/python3
"""ctest `snapshots_and_pictures`: a tiny spar-ice run with --vtk-every, then
  1. every .vtm of scene.pvd parses, and every block's point and cell counts match its arrays
     (tools/render_snapshots.py's reader; also VTK's own reader when python3-vtk9 is installed);
  2. the hull block's area and volume equal the analytic ones of the floater file's (z, r) profile
     within 1 % (the N-gon's own error is 0.07 %), and its volume is unchanged by the pose;
  3. the piece ids: as many distinct ids as connected components of the intact-bond graph, found here
     independently (breadth-first search over the bonds block), and both ends of a bond share an id;
  4. the mooring block has one polyline per line, with tensions between the catenary's extremes;
  5. the render script writes three non-blank PNGs (pixel variance and coloured pixels above what an empty
     figure with axes has) and an MP4 that shows progress;
  6. the pictures say what their colours are: a legend with the sheet, the floes, the breaks, the mooring
     lines, the hull and the waterline;
  7. the hull hides what is behind it: in the top view the particles drawn beneath the opaque hull are
     exactly those under the deck (closer to the hull axis than the deck's radius, found here from the
     floater file's profile), the hull is painted over them, and in pixels a particle under the deck shows
     the deck's colour while one beside it shows its own (and shows through with --hull-opacity 0).

usage: tools/test_snapshots.py ICEBOND_BINARY [WORK_DIR]
"""
import collections
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import render_snapshots as rs  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def profile_area_volume(ini):
    """Area and volume of the solid of revolution of the floater file's `profile = z r, z r, ...`."""
    text = open(ini).read()
    m = re.search(r"^profile\s*=\s*(.+)$", text, re.M)
    st = [tuple(float(v) for v in p.split()) for p in m.group(1).split("#")[0].split(",")]
    area = np.pi * (st[0][1] ** 2 + st[-1][1] ** 2)
    volume = 0.0
    for (z0, a), (z1, b) in zip(st, st[1:]):
        area += np.pi * (a + b) * np.hypot(z1 - z0, b - a)
        volume += np.pi * (z1 - z0) * (a * a + a * b + b * b) / 3
    return area, volume


def mesh_area_volume(piece):
    p = piece["points"]
    area = volume = 0.0
    for idx in rs.polygons(piece):
        for k in range(1, len(idx) - 1):
            a, b, c = p[idx[0]], p[idx[k]], p[idx[k + 1]]
            area += 0.5 * np.linalg.norm(np.cross(b - a, c - a))
            volume += np.dot(a, np.cross(b, c)) / 6
    return area, volume


def components(n, edges):
    adj = [[] for _ in range(n)]
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    seen = np.zeros(n, bool)
    count = 0
    for s in range(n):
        if seen[s]:
            continue
        count += 1
        seen[s] = True
        queue = collections.deque([s])
        while queue:
            u = queue.popleft()
            for w in adj[u]:
                if not seen[w]:
                    seen[w] = True
                    queue.append(w)
    return count


def profile_stations(ini):
    text = open(ini).read()
    m = re.search(r"^profile\s*=\s*(.+)$", text, re.M)
    return [tuple(float(v) for v in p.split()) for p in m.group(1).split("#")[0].split(",")]


def check_legend_and_occlusion(blocks):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # 6. the legend, in the combined figure and in each single view
    for views, combined in ((["side", "front", "top"], True), (["side"], False), (["top"], False)):
        fig = rs.snapshot_figure(blocks, 0.1, views, combined)
        legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
        labels = [t.get_text() for lg in legends for t in lg.get_texts()]
        wanted = {"sheet": "unbroken sheet", "floes": "floes", "breaks": "bonds broken", "lines": "mooring lines",
                  "hull": "hull", "waterline": "waterline"}
        missing = [k for k, w in wanted.items() if not any(w in lab for lab in labels)]
        check(len(legends) == 1 and not missing,
              f"{'combined' if combined else views[0]} figure: one legend, naming {sorted(wanted)} "
              f"(labels {labels}; missing {missing})")
        plt.close(fig)

    # 7a. the top view's z-order against the geometry: hidden = under the deck
    stations = profile_stations(os.path.join(HERE, "..", "floaters", "arctic_spar", "arctic_spar.ini"))
    hull_pts, parts = blocks["hull"]["points"], blocks["particles"]
    axis_xy = 0.5 * (hull_pts[:, :2].min(axis=0) + hull_pts[:, :2].max(axis=0))
    z_top = hull_pts[:, 2].max()
    # the largest radius of the hull above each particle (the profile's stations, placed at the hull's pose
    # by its top; the deck is above the whole sheet, so this is the deck's radius for every particle)
    z_offset = z_top - stations[-1][0]
    pz = parts["points"][:, 2]
    r_above = np.array([max(r for z, r in stations if z + z_offset >= zp) for zp in pz])
    rho = np.hypot(*(parts["points"][:, :2] - axis_xy).T)
    fig, ax = plt.subplots(figsize=(8, 8))
    drawn_hidden = rs.draw_view(ax, blocks, "top")
    arts = {a.get_gid(): a for a in ax.get_children() if a.get_gid()}
    # the 96-gon lies between the inscribed and the circumscribed circle of the profile's radius
    clear_in = rho < r_above * np.cos(np.pi / 96) - 1e-3
    clear_out = rho > r_above + 1e-3
    under = int(clear_in.sum())
    check(under > 0, f"the tiny run has {under} of its {len(rho)} particles under the deck "
          f"({int(clear_out.sum())} beside it)")
    hidden_coll, visible_coll = arts.get("particles_hidden"), arts.get("particles_visible")
    wrong = int((drawn_hidden & clear_out).sum() + (~drawn_hidden & clear_in).sum())
    n_coll = len(hidden_coll.get_offsets()) if hidden_coll is not None else 0
    check(n_coll == int(drawn_hidden.sum()) and wrong == 0,
          f"top view: the {n_coll} particles drawn beneath the hull are those under the deck ({wrong} wrong)")
    hull_z = min(a.get_zorder() for g, a in arts.items() if g.startswith("hull"))
    check(hidden_coll is not None and hidden_coll.get_zorder() < hull_z
          and (visible_coll is None or visible_coll.get_zorder() > hull_z),
          "top view: the hull is painted over the hidden particles and under the visible ones")
    hull_alpha = max(float(a.get_array()[..., 3].max()) for g, a in arts.items() if g.startswith("hull"))
    check(hull_alpha > 0.99, f"top view: the hull is opaque (alpha {hull_alpha:.2f})")
    plt.close(fig)

    # 7b. in pixels: one particle under the deck, one beside it
    r_deck = stations[-1][1]
    z_ice = 0.0
    fake = {
        "hull": blocks["hull"],
        "particles": {"points": np.array([[axis_xy[0], axis_xy[1], z_ice],
                                          [axis_xy[0] - r_deck - 6.0, axis_xy[1], z_ice]]),
                      "point_data": {"radius_m": np.array([3.0, 3.0]), "piece_id": np.array([0, 0])}},
    }
    for opacity, under_shows in ((None, "deck"), (0.0, "ice")):
        fig, ax = plt.subplots(figsize=(6, 6), dpi=80)
        rs.draw_view(ax, fake, "top", hull_opacity=opacity)
        fig.canvas.draw()
        img = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(float) / 255.0
        colour = []
        for x, y in fake["particles"]["points"][:, :2]:
            px, py = ax.transData.transform((x, y))
            colour.append(img[int(round(img.shape[0] - py)), int(round(px))])
        plt.close(fig)
        sheet = np.array(rs.SHEET_RGBA[:3])
        deck_like = colour[0][0] > colour[0][2] + 0.15  # brown: red well above blue; the ice is blue-white
        under_ok = deck_like if under_shows == "deck" else np.abs(colour[0] - sheet).max() < 0.05
        beside_ok = np.abs(colour[1] - sheet).max() < 0.05
        check(under_ok and beside_ok,
              f"top view, hull opacity {'default' if opacity is None else opacity}: the particle under the deck "
              f"shows {'the deck' if under_shows == 'deck' else 'through'} (RGB {np.round(colour[0], 2)}), the one "
              f"beside it its own colour (RGB {np.round(colour[1], 2)})")


def main():
    icebond = sys.argv[1]
    work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="icebond_snapshots_")
    run = os.path.join(work, "run")
    shutil.rmtree(run, ignore_errors=True)
    # a small sheet pushed fast into the cone so that it breaks within 0.1 s; lumped-mass lines
    cmd = [icebond, "run", "spar-ice", "--out", run, "--threads", "1", "-q", "--vtk-every", "2", "--set",
           "domain-width=8", "upstream-length=3", "ice-speed=2", "mooring=lumped-mass", "output-interval=0.01",
           "ice-gap=0.02", "initial-sheet=upstream", "dt=5e-5", "duration=0.1"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("spar-ice failed:\n" + r.stdout + r.stderr)

    series = rs.read_collection(os.path.join(run, "scene.pvd"))
    check(len(series) == 6, f"scene.pvd lists {len(series)} snapshots (rows 0..10 every 2nd: 6)")
    try:
        import vtk  # python3-vtk9, optional: an independent reader
    except ImportError:
        vtk = None
        print("note: python3-vtk9 not installed: VTK's own reader is not tried")
    area_ref, volume_ref = profile_area_volume(os.path.join(HERE, "..", "floaters", "arctic_spar", "arctic_spar.ini"))
    broken_total = 0
    for k, (t, vtm) in enumerate(series):
        try:
            blocks = rs.read_multiblock(vtm)
        except ValueError as e:
            check(False, f"snapshot {k}: {e}")
            continue
        check(set(blocks) == {"particles", "bonds", "breaks", "hull", "mooring"}, f"snapshot {k}: blocks {sorted(blocks)}")
        parts, bonds = blocks["particles"], blocks["bonds"]
        check(parts["n_cells"] == parts["n_points"] > 100, f"snapshot {k}: {parts['n_points']} particles, one vertex each")
        check(bonds["n_points"] == parts["n_points"] and np.allclose(bonds["points"], parts["points"]),
              f"snapshot {k}: the bonds block's points are the particles")
        check(len(bonds["cell_data"]["sigma_over_sigma_c"]) == bonds["n_cells"] > 0,
              f"snapshot {k}: {bonds['n_cells']} bonds with sigma/sigma_c")
        # 2. the hull
        area, volume = mesh_area_volume(blocks["hull"])
        check(abs(area / area_ref - 1) < 0.01 and abs(volume / volume_ref - 1) < 0.01,
              f"snapshot {k}: hull area {area:.1f} m^2 (analytic {area_ref:.1f}), volume {volume:.1f} m^3 "
              f"(analytic {volume_ref:.1f})")
        # 3. pieces vs the intact-bond graph
        edges = [tuple(c) for c in rs.polylines(bonds)]
        ncomp = components(parts["n_points"], edges)
        pid = parts["point_data"]["piece_id"]
        check(len(np.unique(pid)) == ncomp, f"snapshot {k}: {len(np.unique(pid))} piece ids, {ncomp} components")
        e = np.array(edges)
        check(np.all(pid[e[:, 0]] == pid[e[:, 1]]), f"snapshot {k}: both ends of every bond in one piece")
        intact = np.bincount(e.ravel(), minlength=parts["n_points"])
        check(np.array_equal(intact, parts["point_data"]["intact_bonds"].astype(int)),
              f"snapshot {k}: intact_bonds equals the bond lines per particle")
        broken_total += blocks["breaks"]["n_points"]
        # 4. mooring
        moor = blocks["mooring"]
        lines = rs.polylines(moor)
        ten = moor["point_data"]["tension_N"]
        check(len(lines) == 14 and ten.min() > 0 and ten.max() < 5e6,
              f"snapshot {k}: {len(lines)} mooring lines, tension {ten.min():.3g}..{ten.max():.3g} N")
        if vtk is not None:
            reader = vtk.vtkXMLMultiBlockDataReader()
            reader.SetFileName(vtm)
            reader.Update()
            mb = reader.GetOutput()
            counts = {mb.GetMetaData(i).Get(vtk.vtkCompositeDataSet.NAME()):
                      (mb.GetBlock(i).GetNumberOfPoints(), mb.GetBlock(i).GetNumberOfCells())
                      for i in range(mb.GetNumberOfBlocks())}
            ours = {name: (b["n_points"], b["n_cells"]) for name, b in blocks.items()}
            check(counts == ours, f"snapshot {k}: VTK's reader sees the same counts")
    summary = dict(l.strip().split("=", 1) for l in open(os.path.join(run, "summary.ini")) if "=" in l and l[0] != "#")
    check(broken_total == int(float(summary["broken_bonds"])) and broken_total > 0,
          f"the breaks blocks hold {broken_total} breaks, summary.ini {summary['broken_bonds']}")
    pieces_last = len(np.unique(rs.read_multiblock(series[-1][1])["particles"]["point_data"]["piece_id"]))
    check(pieces_last > 1, f"the last snapshot has {pieces_last} pieces (the sheet broke)")

    # 5. pictures
    pics = os.path.join(work, "pictures")
    r = subprocess.run([sys.executable, os.path.join(HERE, "render_snapshots.py"), run, "--out", pics, "--dpi", "60"],
                       capture_output=True, text=True)
    check(r.returncode == 0, "render_snapshots.py exits 0" + ("" if r.returncode == 0 else ":\n" + r.stderr))
    import matplotlib.image as mpimg
    for view in ("side", "front", "top"):
        png = os.path.join(pics, f"snapshot_{len(series) - 1:06d}_{view}.png")
        if not os.path.isfile(png):
            check(False, f"{png} written")
            continue
        # an empty figure with its axes and labels has variance 0.004 and no coloured pixel
        img = mpimg.imread(png)[:, :, :3]
        coloured = float(((img.max(axis=2) - img.min(axis=2)) > 0.08).mean())
        check(img.var() > 0.01 and coloured > 0.02,
              f"{view} view is not blank (pixel variance {img.var():.4f} > 0.01, coloured pixels {coloured:.3f} > 0.02)")
    if shutil.which("ffmpeg"):
        movie = os.path.join(work, "run.mp4")
        r = subprocess.run([sys.executable, os.path.join(HERE, "render_snapshots.py"), run, "--movie", movie,
                            "--dpi", "40", "--fps", "2"], capture_output=True, text=True)
        ok = r.returncode == 0 and os.path.isfile(movie) and os.path.getsize(movie) > 1000
        check(ok, "the MP4 is written" + ("" if ok else ":\n" + r.stderr))
        if ok:
            with open(movie, "rb") as f:
                check(f.read(12)[4:8] == b"ftyp", "the MP4 starts with its ftyp box")
            check(r.stderr.count("[render] frame") == len(series), "the movie shows progress, one line per frame")
    else:
        check(False, "ffmpeg is installed (scripts/deps.sh installs it)")
    # 6. and 7. the legend and the deck's occlusion, on the last snapshot, in process
    check_legend_and_occlusion(rs.read_multiblock(series[-1][1]))
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
