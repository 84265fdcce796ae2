#!/usr/bin/python3
"""Render IceBond's multiblock snapshots (--vtk-every N) to PNG, headless, in the paper's three views
(Jang & Kim 2021, Fig. 6: side, front, top), and optionally into an MP4 movie.

usage: tools/render_snapshots.py RUN_DIR [--snapshots last|all|K,K,...] [--views side,front,top]
                                 [--combined] [--out DIR] [--movie FILE.mp4] [--fps N] [--dpi N]
                                 [--hull-opacity A]

Reads RUN_DIR/scene.pvd and the .vtm blocks it lists (particles, hull, mooring, breaks) with its own
reader of IceBond's binary VTK XML (numpy only). Draws with matplotlib (Agg) as orthographic
projections: each particle is a disc of its radius, coloured by its piece (the connected component over
intact bonds; the largest piece, the unbroken sheet, in pale ice blue, the broken floes in distinct
colours), painted far to near; the hull is shaded (its faces turned to the viewer, painted far to near),
opaque in the top view (the deck hides the ice under it, as it does physically) and translucent in the
side and front views (--hull-opacity sets one opacity for all views). Particles and breaks that the hull
hides (a hull face lies between them and the viewer) are drawn beneath the hull, the others over it. The
waterline z = 0 is drawn in the side and front views and the hull's waterline in the top view (dashed:
it lies under the deck); mooring lines in grey; bonds broken since the previous snapshot as red dots.
A legend below the views says what each colour is.

Why matplotlib and not VTK's offscreen renderer: Debian's python3-vtk9 is built for X11 (GLX) without
OSMesa or EGL, so without a display it cannot open a render window; matplotlib's Agg needs none and
comes with the plotting tools IceBond already uses (docs/visualisation.md).

PNGs: OUT/snapshot_KKKKKK_<view>.png, or with --combined OUT/snapshot_KKKKKK_views.png (OUT defaults to
RUN_DIR/pictures). --movie renders every chosen
snapshot as one frame with the three views and encodes it with Debian's ffmpeg (H.264, yuv420p);
progress goes to stderr.
"""
import argparse
import base64
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

_TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32, "Int64": np.int64, "UInt8": np.uint8,
          "UInt32": np.uint32, "UInt64": np.uint64}


def _decode(element, header_type):
    """A binary inline DataArray: base64(header) then base64(values), encoded separately (VTK's writer)."""
    text = "".join(element.text.split())
    header_bytes = 8 if header_type == "UInt64" else 4
    header_chars = 4 * ((header_bytes + 2) // 3)
    nbytes = int(np.frombuffer(base64.b64decode(text[:header_chars])[:header_bytes],
                               dtype=np.uint64 if header_bytes == 8 else np.uint32)[0])
    raw = base64.b64decode(text[header_chars:])
    if len(raw) != nbytes:
        raise ValueError(f"DataArray '{element.get('Name')}': {len(raw)} bytes, header says {nbytes}")
    values = np.frombuffer(raw, dtype=_TYPES[element.get("type")])
    comps = int(element.get("NumberOfComponents", "1"))
    return values.reshape(-1, comps) if comps > 1 else values


def read_piece(path):
    """One .vtu or .vtp file: dict with points, cell arrays (connectivity/offsets per kind), point_data,
    cell_data, and the counts the file declares. Raises ValueError when a count does not match."""
    root = ET.parse(path).getroot()
    if root.get("byte_order", "LittleEndian") != "LittleEndian":
        raise ValueError(f"{path}: big-endian files are not read")
    header_type = root.get("header_type", "UInt32")
    grid = root[0]
    piece = grid.find("Piece")
    out = {"type": root.get("type"), "points": None, "cells": {}, "point_data": {}, "cell_data": {}}
    npts = int(piece.get("NumberOfPoints"))
    out["points"] = _decode(piece.find("Points/DataArray"), header_type).reshape(-1, 3).astype(float)
    if len(out["points"]) != npts:
        raise ValueError(f"{path}: {len(out['points'])} points, NumberOfPoints = {npts}")
    kinds = ["Cells"] if out["type"] == "UnstructuredGrid" else ["Verts", "Lines", "Strips", "Polys"]
    ncells = 0
    for kind in kinds:
        node = piece.find(kind)
        declared = int(piece.get("NumberOfCells" if kind == "Cells" else "NumberOf" + kind, "0"))
        if node is None:
            if declared:
                raise ValueError(f"{path}: {declared} {kind} declared, none stored")
            continue
        arrays = {a.get("Name"): _decode(a, header_type) for a in node.findall("DataArray")}
        offsets = arrays.get("offsets", np.zeros(0, dtype=np.int64))
        if len(offsets) != declared:
            raise ValueError(f"{path}: {kind}: {len(offsets)} offsets, {declared} cells declared")
        conn = arrays.get("connectivity", np.zeros(0, dtype=np.int64))
        if len(offsets) and offsets[-1] != len(conn):
            raise ValueError(f"{path}: {kind}: last offset {offsets[-1]}, connectivity {len(conn)}")
        if len(conn) and (conn.min() < 0 or conn.max() >= npts):
            raise ValueError(f"{path}: {kind}: connectivity outside the {npts} points")
        out["cells"][kind] = arrays
        ncells += declared
    for tag, key, count in (("PointData", "point_data", npts), ("CellData", "cell_data", ncells)):
        node = piece.find(tag)
        for a in (node.findall("DataArray") if node is not None else []):
            values = _decode(a, header_type)
            if len(values) != count:
                raise ValueError(f"{path}: {tag} '{a.get('Name')}' has {len(values)} tuples for {count}")
            out[key][a.get("Name")] = values
    out["n_points"], out["n_cells"] = npts, ncells
    return out


def read_multiblock(path):
    """A .vtm: {block name: piece} (files relative to the .vtm)."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    return {d.get("name"): read_piece(os.path.join(base, d.get("file"))) for d in root.iter("DataSet")}


def read_collection(path):
    """A .pvd: [(time, absolute file)]."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file"))) for d in root.iter("DataSet")]


def cells(piece, kind):
    """The cells of one kind ("Polys", "Lines", "Verts") as a list of point-index arrays."""
    arrays = piece["cells"].get(kind)
    if arrays is None:
        return []
    conn, ends = arrays["connectivity"], arrays["offsets"]
    starts = np.concatenate(([0], ends[:-1]))
    return [conn[s:e] for s, e in zip(starts, ends)]


def polygons(piece):
    return cells(piece, "Polys")


def polylines(piece):
    return cells(piece, "Lines")


# view: (horizontal axis, vertical axis, depth axis, depth sign: +1 = the viewer looks along +depth)
VIEWS = {
    "side": (0, 2, 1, +1),   # from -y: x to the right (the drift), z up
    "front": (1, 2, 0, +1),  # from upstream (-x), looking downstream: y to the right... mirrored below
    "top": (0, 1, 2, -1),    # from above: x to the right, y up
}
LABELS = {0: "x [m]", 1: "y [m]", 2: "z [m]"}


# the colours, shared by the pictures and their legend
SHEET_RGBA = (0.80, 0.90, 0.97, 1.0)
HULL_RGB = (0.62, 0.48, 0.34)
WATER_RGB = (0.1, 0.3, 0.8)
MOORING_RGB = (0.35, 0.35, 0.35)
BREAK_RGB = (0.85, 0.1, 0.1)
# the default hull opacity per view: the top view looks down on the deck, which hides the ice under it;
# in the side and front views a translucent hull shows the ice behind it
HULL_OPACITY = {"side": 0.4, "front": 0.4, "top": 1.0}


def piece_colours(piece_ids):
    """The largest piece pale ice blue, the others from a qualitative map by id."""
    import matplotlib
    ids = np.asarray(piece_ids, dtype=np.int64)
    colours = np.empty((len(ids), 4))
    if len(ids) == 0:
        return colours
    uniq, counts = np.unique(ids, return_counts=True)
    largest = uniq[np.argmax(counts)]
    cmap = matplotlib.colormaps["tab20"]
    # a fixed hash of the id, so a floe keeps its colour from frame to frame
    colours[:] = cmap(((ids * 2654435761) % 2**32 % 20) / 19.0)
    colours[ids == largest] = SHEET_RGBA
    return colours


def hull_faces(hull, view):
    """The hull's faces turned to the viewer, painted far to near: (2-D polygons in the view's axes, 3-D
    vertices, shades, each face's farthest depth towards the viewer). Far to near matters where the hull
    overlaps itself (the deck over the cone)."""
    h, v, d, sign = VIEWS[view]
    mirror = -1.0 if view == "front" else 1.0
    p = hull["points"]
    viewer = np.zeros(3)
    viewer[d] = -sign  # direction towards the viewer
    light = viewer + np.array([0.3, -0.3, 0.6])
    light /= np.linalg.norm(light)
    faces, solid, shades, nearness, farthest = [], [], [], [], []
    for idx in polygons(hull):
        q = p[idx]
        n = np.cross(q[1] - q[0], q[2] - q[0])
        nn = np.linalg.norm(n)
        if nn == 0 or np.dot(n, viewer) <= 0:
            continue
        faces.append(np.c_[mirror * q[:, h], q[:, v]])
        solid.append(q)
        shades.append(0.45 + 0.55 * max(0.0, float(np.dot(n / nn, light))))
        nearness.append(float(np.mean(-sign * q[:, d])))
        farthest.append(float(np.min(-sign * q[:, d])))
    order = np.argsort(nearness, kind="stable")  # far first
    return ([faces[i] for i in order], [solid[i] for i in order], np.array(shades)[order],
            np.array(farthest)[order])


def hidden_by_hull(points, solid_faces, view, chunk=4096):
    """For each point, whether a hull face lies between it and the viewer (orthographic projection): the
    point's projection falls inside the projected face and the face is nearer there. Faces are fanned into
    triangles; edge-on ones are skipped (a closed surface has a face turned to the viewer in front)."""
    h, v, d, sign = VIEWS[view]
    pts = np.asarray(points, dtype=float)
    hidden = np.zeros(len(pts), dtype=bool)
    if not len(pts) or not solid_faces:
        return hidden
    tris = []
    for q in solid_faces:
        for k in range(1, len(q) - 1):
            tris.append((q[0], q[k], q[k + 1]))
    t = np.array(tris)                              # (T, 3 vertices, 3 coordinates)
    a, b, c = t[:, 0], t[:, 1], t[:, 2]
    e1 = np.c_[b[:, h] - a[:, h], b[:, v] - a[:, v]]
    e2 = np.c_[c[:, h] - a[:, h], c[:, v] - a[:, v]]
    den = e1[:, 0] * e2[:, 1] - e2[:, 0] * e1[:, 1]
    keep = np.abs(den) > 1e-12 * (np.abs(e1).max(axis=1) * np.abs(e2).max(axis=1) + 1e-300)
    if not keep.any():
        return hidden
    a, e1, e2, den = a[keep], e1[keep], e2[keep], den[keep]
    na = -sign * a[:, d]
    dn1 = -sign * (b[keep][:, d] - a[:, d])
    dn2 = -sign * (c[keep][:, d] - a[:, d])
    # only points inside the projected hull's bounding box can be hidden
    lo = t[keep].reshape(-1, 3).min(axis=0)
    hi = t[keep].reshape(-1, 3).max(axis=0)
    cand = np.nonzero((pts[:, h] >= lo[h]) & (pts[:, h] <= hi[h]) & (pts[:, v] >= lo[v]) & (pts[:, v] <= hi[v]))[0]
    for s in range(0, len(cand), chunk):
        idx = cand[s:s + chunk]
        px = pts[idx, h][:, None] - a[None, :, h]
        py = pts[idx, v][:, None] - a[None, :, v]
        l1 = (px * e2[None, :, 1] - e2[None, :, 0] * py) / den[None, :]
        l2 = (e1[None, :, 0] * py - px * e1[None, :, 1]) / den[None, :]
        inside = (l1 >= 0) & (l2 >= 0) & (l1 + l2 <= 1)
        near_face = na[None, :] + l1 * dn1[None, :] + l2 * dn2[None, :]
        hidden[idx] = np.any(inside & (near_face > (-sign * pts[idx, d])[:, None]), axis=1)
    return hidden


def _hull_layer(faces, rgb, xlim, ylim, pixels=900):
    """The hull's faces drawn opaque off screen in the given order, returned as an RGBA image whose alpha is
    the coverage: shown with one opacity, the translucent hull has no darker seams where its triangles
    overlap."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import PolyCollection
    from matplotlib.figure import Figure
    w = pixels
    hgt = max(50, int(pixels * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])))
    fig = Figure(figsize=(w / 100, hgt / 100), dpi=100)
    canvas = FigureCanvasAgg(fig)
    fig.patch.set_alpha(0.0)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    ax.patch.set_alpha(0.0)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.add_collection(PolyCollection(faces, facecolors=rgb, edgecolors=rgb, linewidths=0.6))
    canvas.draw()
    return np.asarray(canvas.buffer_rgba()).astype(float) / 255.0


# z-orders: mooring lines, hidden particles, hidden breaks, the hull, visible particles, the hull faces
# nearer than all ice, the hull's waterline, visible breaks
Z_MOORING, Z_HIDDEN, Z_HIDDEN_BREAKS, Z_HULL, Z_VISIBLE, Z_HULL_OVER, Z_HULL_WATERLINE, Z_BREAKS = \
    1, 2, 2.5, 3, 4, 4.5, 5, 6


def _chain(segs, tol=1e-6):
    """Two-point segments joined end to end into polylines (so that a dash pattern runs along the curve)."""
    left = [np.asarray(s, dtype=float) for s in segs]
    out = []
    while left:
        line = list(left.pop())
        grown = True
        while grown and left:
            grown = False
            for i, s in enumerate(left):
                if np.allclose(s[0], line[-1], atol=tol):
                    line.append(s[1])
                elif np.allclose(s[1], line[-1], atol=tol):
                    line.append(s[0])
                elif np.allclose(s[1], line[0], atol=tol):
                    line.insert(0, s[0])
                elif np.allclose(s[0], line[0], atol=tol):
                    line.insert(0, s[1])
                else:
                    continue
                left.pop(i)
                grown = True
                break
        out.append(np.array(line))
    return out


def draw_view(ax, blocks, view, extent=None, show_breaks=True, hull_opacity=None):
    """One view into ax; extent (lo, hi) defaults to view_extent(blocks, view); hull_opacity defaults to
    HULL_OPACITY[view]. Returns which particles the hull hides (a bool per particle)."""
    from matplotlib.collections import EllipseCollection, LineCollection
    h, v, d, sign = VIEWS[view]
    mirror = -1.0 if view == "front" else 1.0  # the front view looks along +x: +y appears to the left
    if hull_opacity is None:
        hull_opacity = HULL_OPACITY[view]
    parts = blocks.get("particles")
    hull = blocks.get("hull")
    if parts is not None and not len(parts["points"]):
        parts = None
    if hull is not None and not len(hull["points"]):
        hull = None

    # the limits first: the hull layer is rasterised to them
    lo, hi = extent if extent is not None else view_extent(blocks, view)
    hx = sorted((mirror * lo[h], mirror * hi[h]))
    pad = 0.03 * max(hi[h] - lo[h], hi[v] - lo[v])
    xlim, ylim = (hx[0] - pad, hx[1] + pad), (lo[v] - pad, hi[v] + pad)

    faces, solid, shades, farthest = hull_faces(hull, view) if hull is not None else ([], [], np.zeros(0), np.zeros(0))
    # faces wholly nearer the viewer than every particle (the deck seen from above) are painted over the
    # visible particles too, so that the deck's edge also hides the parts of discs that reach under it
    over = np.zeros(len(faces), dtype=bool)
    if parts is not None and len(faces):
        over = farthest > float(np.max(-sign * parts["points"][:, d] + parts["point_data"]["radius_m"]))

    hidden = np.zeros(0, dtype=bool)
    if parts is not None:
        pid = parts["point_data"].get("piece_id")
        colours = piece_colours(pid) if pid is not None else np.tile(SHEET_RGBA, (len(parts["points"]), 1))
        # outlines only where a particle is several pixels wide (else they drown its colour)
        axes_px = ax.figure.get_figwidth() * ax.figure.dpi * ax.get_position().width
        pixels = 2 * float(np.median(parts["point_data"]["radius_m"])) * axes_px / (xlim[1] - xlim[0])

        def particles_layer(mask, zorder):
            if not mask.any():
                return
            x = parts["points"][mask]
            order = np.argsort(-sign * x[:, d])  # far first
            x = x[order]
            r = parts["point_data"]["radius_m"][mask][order]
            ec = EllipseCollection(2 * r, 2 * r, np.zeros(len(r)), units="xy",
                                   offsets=np.c_[mirror * x[:, h], x[:, v]], offset_transform=ax.transData,
                                   facecolors=colours[mask][order], edgecolors=(0.25, 0.35, 0.45, 0.6),
                                   linewidths=0.2 if pixels > 6 else 0.0, zorder=zorder)
            ec.set_gid("particles_hidden" if zorder == Z_HIDDEN else "particles_visible")
            ax.add_collection(ec)

        hidden = hidden_by_hull(parts["points"], solid, view)
        particles_layer(hidden, Z_HIDDEN)
        particles_layer(~hidden, Z_VISIBLE)

    if hull is not None:
        rgb = np.c_[HULL_RGB[0] * shades, HULL_RGB[1] * shades, HULL_RGB[2] * shades]
        for layer, zorder, gid in ((~over, Z_HULL, "hull"), (over, Z_HULL_OVER, "hull_over_ice")):
            if not layer.any():
                continue
            img = _hull_layer([f for f, keep in zip(faces, layer) if keep], rgb[layer], xlim, ylim)
            img[..., 3] *= hull_opacity
            im = ax.imshow(img, extent=(xlim[0], xlim[1], ylim[0], ylim[1]), origin="upper", interpolation="bilinear",
                           zorder=zorder)
            im.set_gid(gid)
        # the hull's waterline: where its faces cross z = 0
        p = hull["points"]
        segs = []
        for idx in polygons(hull):
            q = p[idx]
            z = q[:, 2]
            cut = []
            for a in range(len(q)):
                b = (a + 1) % len(q)
                if (z[a] < 0) != (z[b] < 0):
                    t = z[a] / (z[a] - z[b])
                    cut.append(q[a] + t * (q[b] - q[a]))
            if len(cut) == 2:
                segs.append([(mirror * cut[0][h], cut[0][v]), (mirror * cut[1][h], cut[1][v])])
        if segs and view == "top":
            # under the deck: drawn over it as a dashed (hidden) line, for reference
            ax.add_collection(LineCollection(_chain(segs), colors=WATER_RGB, linewidths=1.0, linestyles=(0, (4, 3)),
                                             zorder=Z_HULL_WATERLINE))

    if view != "top":
        ax.axhline(0.0, color=WATER_RGB, linewidth=0.8, zorder=1.5)

    moor = blocks.get("mooring")
    if moor is not None:
        lines = [np.c_[mirror * moor["points"][i][:, h], moor["points"][i][:, v]] for i in polylines(moor)]
        ax.add_collection(LineCollection(lines, colors=MOORING_RGB, linewidths=0.8, zorder=Z_MOORING))

    br = blocks.get("breaks")
    if show_breaks and br is not None and len(br["points"]):
        q = br["points"]
        gone = hidden_by_hull(q, solid, view)
        for mask, z in ((gone, Z_HIDDEN_BREAKS), (~gone, Z_BREAKS)):
            if mask.any():
                ax.plot(mirror * q[mask, h], q[mask, v], ".", color=BREAK_RGB, markersize=1.5, zorder=z)

    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel(("-" if mirror < 0 else "") + LABELS[h])
    ax.set_ylabel(LABELS[v])
    ax.set_title(view)
    return hidden


def legend_entries(views, hull_opacity=None):
    """(handles, labels) saying what each colour is, for a figure showing the given views."""
    import matplotlib
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    cmap = matplotlib.colormaps["tab20"]
    floes = tuple(Patch(facecolor=cmap(k / 19.0), edgecolor="none") for k in (2, 6, 12, 16))
    opacities = sorted({HULL_OPACITY[v] if hull_opacity is None else hull_opacity for v in views})
    hull_label = "hull" + (" (translucent in the side and front views)" if len(opacities) > 1
                           else " (translucent)" if opacities[0] < 1 else "")
    entries = [
        (Patch(facecolor=SHEET_RGBA, edgecolor=(0.25, 0.35, 0.45, 0.6), linewidth=0.5),
         "unbroken sheet (the largest bonded piece)"),
        (floes, "floes broken off (one colour each)"),
        (Line2D([], [], ls="none", marker="o", markersize=3, color=BREAK_RGB), "bonds broken since the last snapshot"),
        (Line2D([], [], color=MOORING_RGB, lw=1.0), "mooring lines"),
        (Patch(facecolor=HULL_RGB, alpha=max(0.4, opacities[-1]), edgecolor="none"), hull_label),
    ]
    if any(v != "top" for v in views):
        entries.append((Line2D([], [], color=WATER_RGB, lw=1.0), "waterline z = 0"))
    if "top" in views:
        entries.append((Line2D([], [], color=WATER_RGB, lw=1.0, ls=(0, (4, 3))), "hull waterline (top view: under the deck)"))
    return [e[0] for e in entries], [e[1] for e in entries]


def add_legend(owner, views, ncol, hull_opacity=None):
    """The legend below the views (outside them, so that it covers no ice): owner is the figure (below all
    its views) or one axes (below its x label)."""
    from matplotlib.axes import Axes
    from matplotlib.legend_handler import HandlerTuple
    handles, labels = legend_entries(views, hull_opacity)
    where = dict(loc="upper center", bbox_to_anchor=(0.5, -0.09)) if isinstance(owner, Axes) else dict(loc="lower center")
    return owner.legend(handles, labels, ncol=ncol, fontsize=8, frameon=False,
                        handler_map={tuple: HandlerTuple(ndivide=None, pad=0)}, **where)


def snapshot_figure(blocks, time, views, combined, hull_opacity=None):
    """The figure of one snapshot: the three views side by side (combined), or the one view in views."""
    import matplotlib.pyplot as plt
    if combined:
        fig, axes = plt.subplots(1, 3, figsize=(18, 6.2), gridspec_kw={"width_ratios": [1.6, 1.0, 1.6]})
        shown = ["side", "front", "top"]
        for ax, view in zip(axes, shown):
            draw_view(ax, blocks, view, hull_opacity=hull_opacity)
        fig.suptitle(f"t = {time:.3f} s")
        add_legend(fig, shown, ncol=4, hull_opacity=hull_opacity)
        fig.tight_layout(rect=(0, 0.09, 1, 1))
        return fig
    (view,) = views
    fig, ax = plt.subplots(figsize=(9, 8) if view == "top" else (12, 5.2))
    draw_view(ax, blocks, view, hull_opacity=hull_opacity)
    ax.set_title(f"{view} view, t = {time:.3f} s")
    add_legend(ax, [view], ncol=3, hull_opacity=hull_opacity)
    fig.tight_layout()
    return fig


def view_extent(blocks, view):
    """Side and front views: the ice and the hull from the keel up to the deck, not the whole water depth."""
    parts, hull = blocks.get("particles"), blocks.get("hull")
    pts = [b["points"] for b in (parts, hull) if b is not None and len(b["points"])]
    allp = np.vstack(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    if view != "top" and parts is not None and len(parts["points"]):
        # near the ice: from a few ice thicknesses below it to the top of the hull
        ice = parts["points"]
        lo = lo.copy()
        lo[2] = max(lo[2], ice[:, 2].min() - 0.3 * (ice[:, 0].max() - ice[:, 0].min()))
    return lo, hi


def render(run_dir, indices, views, out_dir, dpi, movie=None, fps=4, combined=False, hull_opacity=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    series = read_collection(os.path.join(run_dir, "scene.pvd"))
    if not series:
        sys.exit(f"{run_dir}/scene.pvd lists no snapshots (run with --vtk-every N)")
    if indices == "last":
        chosen = [len(series) - 1]
    elif indices == "all":
        chosen = list(range(len(series)))
    else:
        chosen = [int(k) for k in indices.split(",")]
        bad = [k for k in chosen if not 0 <= k < len(series)]
        if bad:
            sys.exit(f"--snapshots {indices}: {bad} outside 0..{len(series) - 1} (the run has {len(series)} snapshots)")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    frames_dir = tempfile.mkdtemp(prefix="icebond_frames_") if movie else None
    for n, k in enumerate(chosen):
        time, vtm = series[k]
        blocks = read_multiblock(vtm)
        if movie or combined:
            fig = snapshot_figure(blocks, time, ["side", "front", "top"], True, hull_opacity)
            png = os.path.join(frames_dir, f"frame_{n:06d}.png") if movie else os.path.join(out_dir, f"snapshot_{k:06d}_views.png")
            fig.savefig(png, dpi=dpi)
            plt.close(fig)
            if movie:
                print(f"[render] frame {n + 1}/{len(chosen)} (snapshot {k}, t = {time:.3f} s)", file=sys.stderr, flush=True)
            else:
                written.append(png)
                print(f"[render] {png}", file=sys.stderr, flush=True)
            continue
        for view in views:
            fig = snapshot_figure(blocks, time, [view], False, hull_opacity)
            png = os.path.join(out_dir, f"snapshot_{k:06d}_{view}.png")
            fig.savefig(png, dpi=dpi)
            plt.close(fig)
            written.append(png)
            print(f"[render] {png}", file=sys.stderr, flush=True)
    if movie:
        ffmpeg = shutil.which("ffmpeg")
        if not ffmpeg:
            sys.exit("--movie needs Debian's ffmpeg (apt-get install ffmpeg)")
        cmd = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(fps), "-i", os.path.join(frames_dir, "frame_%06d.png"),
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", movie]
        print(f"[render] encoding {len(chosen)} frames into {movie}", file=sys.stderr, flush=True)
        subprocess.run(cmd, check=True)
        shutil.rmtree(frames_dir)
        written.append(movie)
    return written


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--snapshots", default="last", help="last (default), all, or indices K,K,... of scene.pvd")
    ap.add_argument("--views", default="side,front,top")
    ap.add_argument("--out", default=None, help="folder for the PNGs (default RUN_DIR/pictures)")
    ap.add_argument("--movie", default=None, help="MP4 file: one frame per chosen snapshot, the three views")
    ap.add_argument("--fps", type=int, default=4)
    ap.add_argument("--combined", action="store_true", help="one PNG per snapshot with the three views side by side")
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--hull-opacity", type=float, default=None,
                    help="one hull opacity in [0, 1] for every view (default: 1 in the top view, 0.4 in the others)")
    a = ap.parse_args()
    views = a.views.split(",")
    bad = [v for v in views if v not in VIEWS]
    if bad:
        sys.exit(f"--views: unknown {bad}; choose from {sorted(VIEWS)}")
    if a.fps < 1 or a.dpi < 20:
        sys.exit("--fps must be >= 1 and --dpi >= 20")
    if a.hull_opacity is not None and not 0.0 <= a.hull_opacity <= 1.0:
        sys.exit(f"--hull-opacity {a.hull_opacity}: must be in [0, 1]")
    if not os.path.isfile(os.path.join(a.run_dir, "scene.pvd")):
        sys.exit(f"{a.run_dir}: no scene.pvd (a spar-ice run with --vtk-every N writes one)")
    render(a.run_dir, "all" if a.movie and a.snapshots == "last" else a.snapshots, views,
           a.out or os.path.join(a.run_dir, "pictures"), a.dpi, a.movie, a.fps, a.combined, a.hull_opacity)


if __name__ == "__main__":
    main()
