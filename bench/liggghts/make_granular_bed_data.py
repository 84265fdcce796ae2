#!/usr/bin/env python3
"""Writes the LIGGGHTS data file of the granular-bed case with exactly the sphere positions that
IceBond's buildGranularBed() creates (scenes/granular_bed_scene.cpp): 3 hcp layers (ABA) of
D = 0.76 m spheres, per-row x rows per layer, bottom centres at z = R, periodic in x and y."""
import math
import sys

def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 30000
    out = sys.argv[2] if len(sys.argv) > 2 else "granular_bed.data"
    d, layers, rho = 0.76, 3, 900.0
    r = 0.5 * d
    per_layer = n / layers
    per_row = int(round(math.sqrt(per_layer)))
    rows = int(round(per_layer / per_row))
    if rows % 2:
        rows += 1
    row_spacing = d * math.sqrt(3.0) / 2.0
    layer_spacing = d * math.sqrt(2.0 / 3.0)
    lx, ly = per_row * d, rows * row_spacing
    atoms = []
    for layer in range(layers):
        b = layer % 2 == 1
        sx = 0.5 * d if b else 0.0
        sy = d * math.sqrt(3.0) / 6.0 if b else 0.0
        for row in range(rows):
            for k in range(per_row):
                x = (k + 0.25 + (0.5 if row % 2 else 0.0)) * d + sx
                y = (row + 0.25) * row_spacing + sy
                x -= lx * math.floor(x / lx)
                y -= ly * math.floor(y / ly)
                atoms.append((x, y, r + layer * layer_spacing))
    with open(out, "w") as f:
        f.write("IceBond granular-bed case (%d spheres)\n\n%d atoms\n1 atom types\n\n" % (len(atoms), len(atoms)))
        f.write("0 %.10f xlo xhi\n0 %.10f ylo yhi\n-0.5 6.0 zlo zhi\n\nAtoms\n\n" % (lx, ly))
        for i, (x, y, z) in enumerate(atoms, 1):
            f.write("%d 1 %.6f %.3f %.10f %.10f %.10f\n" % (i, d, rho, x, y, z))
    print("%d atoms, box %.6f x %.6f m -> %s" % (len(atoms), lx, ly, out))

if __name__ == "__main__":
    main()
