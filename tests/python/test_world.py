# icebond.World: a world built and stepped from Python; the particle arrays as read-only views that
# follow the steps; break events since the last call; bodies, the ice wrench and a floater.
import threading

import numpy as np
import pytest

import icebond


def sheet_on_pile(speed=2.0):
    """A small bonded sheet 0.01 m from a static pile, driven onto it: breaks within 0.03 s."""
    w = icebond.World(water=True, current=(0.5, 0, 0), threads=1)
    pile = w.add_body("cylinder-z", (1.0, 5.0), kind="static", material="steel")
    info = w.add_ice_sheet(thickness=1.0, length_x=3.0, width_y=2.0, origin=(-4.0, -1.0))
    p = w.positions.copy()
    p[:, 0] += -1.0 - 0.01 - max(p[:, 0] + w.radii)
    w.set_positions(p)
    w.set_velocities((speed, 0.0, 0.0))
    w.set_time_step(w.stable_time_step())
    return w, pile, info


def test_views_are_read_only_and_follow_the_steps():
    w, _, info = sheet_on_pile()
    n = info["particles"]
    pos, vel, radii, ids = w.positions, w.velocities, w.radii, w.ids
    assert pos.shape == (n, 3) and vel.shape == (n, 3) and radii.shape == (n,) and ids.dtype == np.uint64
    np.testing.assert_array_equal(ids, np.arange(n))
    np.testing.assert_allclose(radii, info["diameter"] / 2)
    before, v_before = pos.copy(), vel.copy()
    w.step(50)
    # the same memory, new values: no copy was made
    assert np.shares_memory(pos, w.positions) and not np.array_equal(pos, before)
    assert not np.array_equal(vel, v_before)
    np.testing.assert_array_equal(pos, w.positions)
    for view in (pos, vel, radii, ids, w.angular_velocities):
        assert not view.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            view[0] = 0


def test_a_view_keeps_the_world_alive():
    w, _, _ = sheet_on_pile()
    pos = w.positions
    expected = pos.copy()
    del w
    np.testing.assert_array_equal(pos, expected)  # the World lives as the view's base


def test_growing_the_particle_arrays_is_refused_while_a_view_exists():
    w, _, _ = sheet_on_pile()
    pos = w.positions
    with pytest.raises(BufferError, match="view"):
        w.add_ice_sheet(thickness=1.0, length_x=2.0, width_y=2.0, origin=(-10.0, -1.0))
    del pos
    more = w.add_ice_sheet(thickness=1.0, length_x=2.0, width_y=2.0, origin=(-10.0, -1.0))
    assert w.particle_count == more["first_particle"] + more["particles"]


def test_break_events_since_the_last_call_and_the_intact_bonds():
    w, pile, info = sheet_on_pile()
    assert len(w.break_events()) == 0 and w.intact_bonds().shape == (info["bonds"], 2)
    w.step(700)
    first = w.break_events()
    assert len(first) == w.broken_count > 0
    assert first.dtype.names == ("time_s", "particle_i", "particle_j", "x_m", "y_m", "z_m", "mode", "sigma_Pa",
                                 "tau_Pa")
    assert np.all(first["time_s"] <= w.time) and set(first["mode"]) <= {"tension", "shear", "mixed"}
    assert len(w.break_events()) == 0  # nothing new since the last call
    w.step(300)
    later = w.break_events()
    assert len(first) + len(later) == w.broken_count
    if len(later):
        assert later["time_s"].min() >= first["time_s"].max()
    intact = w.intact_bonds()
    assert intact.shape == (w.intact_count, 2) == (info["bonds"] - w.broken_count, 2)
    broken = {(int(e["particle_i"]), int(e["particle_j"])) for e in np.concatenate([first, later])}
    assert not broken & {tuple(map(int, b)) for b in intact}  # (ids equal indices: nothing was removed)
    force, torque = w.ice_wrench(pile)
    assert force.shape == (3,) and torque.shape == (3,) and w.ice_contact_count(pile) >= 0


def test_step_releases_the_gil():
    w, _, _ = sheet_on_pile()
    t = threading.Thread(target=w.step, args=(1500,))
    ticks = 0
    t.start()
    while t.is_alive():
        ticks += 1
    t.join()
    assert w.step_count == 1500 and ticks > 1000  # this thread ran while the world stepped


def test_bodies_and_bad_input():
    w = icebond.World()
    with pytest.raises(ValueError, match="not one of: cylinder-z, box, sphere"):
        w.add_body("cone", (1.0,))
    with pytest.raises(ValueError, match="takes size"):
        w.add_body("box", (1.0, 2.0))
    with pytest.raises(ValueError, match="a dynamic body needs mass > 0"):
        w.add_body("sphere", (1.0,), kind="dynamic")
    with pytest.raises(ValueError, match="unknown material field 'colour'"):
        w.add_body("sphere", (1.0,), material={"colour": 1.0})
    ball = w.add_body("sphere", (1.0,), kind="dynamic", mass=10.0, position=(0, 0, 5))
    with pytest.raises(ValueError, match="no body 7"):
        w.ice_wrench(7)
    with pytest.raises(ValueError, match="no floater"):
        w.hull_state()
    with pytest.raises(ValueError, match="no bonds"):
        w.stable_time_step()
    with pytest.raises(ValueError, match="must be >= 0"):
        w.step(-1)
    w.step(100)  # Bullet moves the dynamic body: it falls
    assert w.body_position(ball)[2] < 5.0 and w.positions.shape == (0, 3)


def test_a_floater_from_its_definition_file():
    w = icebond.World(dt=0.01)
    hull = w.add_floater("arctic-spar", mooring="catenary", initial_position=[2.0, 0, 0, 0, 0, 0])
    s = w.hull_state()
    assert s["position"][0] == 2.0 and s["position"].shape == (6,)
    tensions = w.line_tensions()
    w.step(20)
    s = w.hull_state()
    assert abs(s["time"] - 0.2) < 1e-9 and s["velocity"][0] < 0  # the mooring pulls it back
    tensions = w.line_tensions()
    assert len(tensions) > 0 and np.all(tensions > 0)
    force, _ = w.ice_wrench(hull)
    np.testing.assert_array_equal(force, 0)  # no ice


def test_a_feed_changes_the_particle_count_and_views_stay_valid():
    # a periodic strip drifting at 10 m/s, fed upstream and removed past x = -0.5 m
    w = icebond.World(water=True, current=(10.0, 0, 0), threads=1, periodic_y=True, box_lower=(-100, -1.5),
                      box_upper=(100, 1.5))
    s = w.add_ice_sheet(thickness=1.0, length_x=3.0, width_y=3.0, origin=(-4.0, -1.5))
    w.set_velocities((10.0, 0.0, 0.0))
    w.set_time_step(w.stable_time_step())
    w.add_feed(s["sheet"], speed=10.0, remove_beyond_x=-0.5)
    ids = w.ids
    n = len(ids)
    w.step(3000)
    assert w.fed_particles > 0 and w.removed_particles > 0 and w.particle_count != n
    assert len(ids) == n and not np.array_equal(ids, np.arange(n))  # the rows of the moment, renumbered
    np.testing.assert_array_equal(w.ids, np.sort(w.ids))  # survivors keep their order, new ids at the end


def test_growing_past_the_room_the_feed_was_given_is_refused_while_a_view_exists():
    w = icebond.World(water=True, current=(10.0, 0, 0), threads=1, periodic_y=True, box_lower=(-100, -1.5),
                      box_upper=(100, 1.5))
    s = w.add_ice_sheet(thickness=1.0, length_x=3.0, width_y=3.0, origin=(-4.0, -1.5))
    w.set_velocities((10.0, 0.0, 0.0))
    w.set_time_step(w.stable_time_step())
    w.add_feed(s["sheet"], speed=10.0)  # nothing removed: the sheet grows
    pos = w.positions
    with pytest.raises(BufferError, match="feed's next column"):
        w.step(100000)
    stopped = w.step_count
    assert 0 < stopped < 100000
    del pos
    w.step(2000)
    assert w.step_count == stopped + 2000


def test_ctrl_c_stops_a_long_step_between_chunks():
    import os
    import signal

    w, _, _ = sheet_on_pile()
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        w.step(10**8)
    timer.join()
    assert 0 < w.step_count < 10**8 and w.step_count % 1000 == 0
