#!/usr/bin/env python3
"""A fixed vertical pile (a plain Bullet cylinder, not a floater) in a bonded level-ice sheet that
drifts onto it at 0.5 m/s; writes the ice force on the pile over time as CSV. The Python twin of
examples/pile_in_ice/main.cpp: the same world, built and stepped through icebond.World, gives the
same CSV.

    PYTHONPATH=build/python python3 examples/python/pile_in_ice.py pile.csv
"""
import math
import sys

import icebond


def main(csv_path="pile.csv"):
    speed, thickness, pile_radius, duration = 0.5, 1.0, 1.5, 0.3

    # the world: gravity, buoyancy and drag of the water, which drifts with the ice (material 0: ice)
    world = icebond.World(dt=1e-5, water=True, current=(speed, 0, 0))  # dt: replaced below

    # the pile: a static cylinder along z through the water line, in ice contact as steel
    pile = world.add_body("cylinder-z", (pile_radius, 10.0), kind="static", material="steel")

    # a 10 x 6 m sheet, 1 m thick in 3 bonded layers, upstream of the pile
    length_x, width_y = 10.0, 6.0
    sheet = world.add_ice_sheet(thickness=thickness, length_x=length_x, width_y=width_y,
                                origin=(-pile_radius - length_x, -0.5 * width_y))
    # the lattice's edge is ragged: move the sheet so that its foremost sphere is 0.02 m from the pile
    positions = world.positions.copy()
    front = max(positions[:, 0] + world.radii)
    positions[:, 0] += -pile_radius - 0.02 - front
    world.set_positions(positions)
    world.set_velocities((speed, 0.0, 0.0))
    world.set_time_step(world.stable_time_step())
    print(f"pile_in_ice: {sheet['particles']} particles, {sheet['bonds']} bonds, dt {world.time_step:g} s")

    # one world.step(n) call per CSV row: the steps run in C++
    steps = math.floor(duration / world.time_step + 0.5)
    every = 100
    peak = 0.0
    with open(csv_path, "w") as csv:
        csv.write("time_s,ice_Fx_N,ice_Fy_N,ice_Fz_N,contacts,broken_bonds\n")
        done = 0
        while done < steps:
            n = min(every - done % every, steps - done)
            world.step(n)
            done += n
            if done % every == 0:
                force, _ = world.ice_wrench(pile)
                peak = max(peak, force[0])
                csv.write(f"{world.time:g},{force[0]:g},{force[1]:g},{force[2]:g},"
                          f"{world.ice_contact_count(pile)},{world.broken_count}\n")
    print(f"pile_in_ice: {world.time:g} s simulated, peak sampled ice force {peak:g} N, "
          f"{world.broken_count} bonds broken; wrote {csv_path}")
    return 0 if peak > 0.0 else 1  # the ice reached the pile


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:2]))
