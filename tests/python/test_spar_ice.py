# A tiny spar-ice (ice on the hull, bonds breaking from the first steps): the run's arrays, the
# byte-identity with the CLI, and resume of an interrupted run, bitwise the uninterrupted one (as
# tests/scenes/test_checkpoint.cpp checks for the CLI).
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import icebond
from conftest import SPAR, SPAR_CLI, run_cli, same_files, silent

WHOLE = 0.3  # [s] simulated by the uninterrupted run


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    out = tmp_path_factory.mktemp("spar") / "whole"
    return icebond.run("spar-ice", out, threads=1, progress=silent, duration=WHOLE, **SPAR)


def text(run, name):
    return (run.dir / name).read_bytes()


def test_spar_ice_arrays(whole):
    ts, bonds = whole.timeseries, whole.broken_bonds
    assert whole.complete is True and whole.summary["simulated_s"] == WHOLE
    np.testing.assert_allclose(ts["time_s"], np.arange(31) * 0.01, atol=1e-12)
    assert {"ice_Fx_N", "surge_m", "tension_line01_N", "broken_bonds"} <= set(ts)
    assert len(bonds) > 0 and len(bonds) == ts["broken_bonds"][-1] == whole.summary["broken_bonds"]
    assert bonds.dtype.names == ("time_s", "particle_i", "particle_j", "x_m", "y_m", "z_m", "mode", "sigma_Pa",
                                 "tau_Pa")
    assert bonds["particle_i"].dtype == np.int64 and set(bonds["mode"]) <= {"tension", "shear", "mixed"}
    assert np.all(np.diff(bonds["time_s"]) >= 0)
    assert whole.scene["domain_width"] == 8 and whole.scene["dt"] == 5e-5


def test_spar_ice_is_byte_identical_with_the_cli(whole, tmp_path):
    run_cli("run", "spar-ice", "--out", tmp_path / "cli", "-q", "--threads", "1", "--set", *SPAR_CLI,
            f"duration={WHOLE}")
    # scene.ini names no folder; every file, the broken-bond log included, equal
    assert len(same_files(whole.dir, tmp_path / "cli")) == 4


def test_resume_of_a_run_stopped_by_its_duration_is_bitwise_the_whole_run(whole, tmp_path):
    split = icebond.run("spar-ice", tmp_path / "split", threads=1, checkpoint_every=0.05, progress=silent,
                        duration=0.15, **SPAR)
    assert split.checkpoint is not None and split.timeseries["broken_bonds"][-1] > 0  # mid-breaking
    assert split.resume(duration=WHOLE, progress=silent) is split
    assert split.exit_code == 0 and split.complete and split.summary["simulated_s"] == WHOLE
    assert split.scene["duration"] == WHOLE  # scene.ini rewritten with the new duration
    assert text(split, "timeseries.csv") == text(whole, "timeseries.csv")
    assert text(split, "broken_bonds.csv") == text(whole, "broken_bonds.csv")


def test_ctrl_c_in_process_writes_a_checkpoint_and_raises_keyboard_interrupt(whole, tmp_path):
    # SIGINT while the scene is being built (the callback sees the build's log line): the run stops at
    # step 0 with a checkpoint, as the CLI's; Python's handler is back afterwards
    def interrupt(line):
        if "ice particles" in line:
            os.kill(os.getpid(), signal.SIGINT)

    handler = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        icebond.run("spar-ice", tmp_path / "cut", threads=1, progress=interrupt, duration=WHOLE, **SPAR)
    assert signal.getsignal(signal.SIGINT) is handler
    cut = icebond.open_run(tmp_path / "cut")
    assert cut.checkpoint is not None and cut.complete is False
    cut.resume(progress=silent)
    assert cut.complete and text(cut, "timeseries.csv") == text(whole, "timeseries.csv")
    assert text(cut, "broken_bonds.csv") == text(whole, "broken_bonds.csv")


def test_a_callback_that_raises_stops_the_run_with_a_checkpoint(tmp_path):
    def fail(line):
        if "ice particles" in line:
            raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        icebond.run("spar-ice", tmp_path / "r", threads=1, progress=fail, duration=10, **SPAR)
    r = icebond.open_run(tmp_path / "r")
    assert r.checkpoint is not None and r.complete is False and r.summary["simulated_s"] == 0


def test_sigterm_checkpoints_then_ends_the_process_as_the_clis_exit(tmp_path):
    # Python's SIGTERM disposition is the default one: after the checkpoint it ends the process
    out = tmp_path / "term"
    script = f"import icebond; icebond.run('spar-ice', {str(out)!r}, threads=1, progress=lambda l: None, " \
             f"duration=100, **{SPAR!r}); print('not reached')"
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    csv = out / "timeseries.csv"
    deadline = time.monotonic() + 60
    while not (csv.exists() and csv.read_text().count("\n") >= 3) and time.monotonic() < deadline:
        time.sleep(0.01)
    child.send_signal(signal.SIGTERM)
    assert child.communicate(timeout=60)[0] == "" and child.returncode == -signal.SIGTERM
    r = icebond.open_run(out)
    assert r.checkpoint is not None and r.complete is False


def test_ctrl_c_mid_run_from_outside_then_resume(whole, tmp_path):
    # a real Ctrl-C: SIGINT to a Python process running a long spar-ice, once it has written rows
    out = tmp_path / "long"
    script = textwrap.dedent(f"""
        import icebond
        try:
            icebond.run("spar-ice", {str(out)!r}, threads=1, progress=lambda line: None, duration=100, **{SPAR!r})
        except KeyboardInterrupt:
            print("interrupted")
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    csv = out / "timeseries.csv"
    deadline = time.monotonic() + 60
    while not (csv.exists() and csv.read_text().count("\n") >= 4) and time.monotonic() < deadline:
        time.sleep(0.01)
    child.send_signal(signal.SIGINT)
    assert child.communicate(timeout=60)[0].strip() == "interrupted" and child.returncode == 0
    r = icebond.open_run(out)
    stopped = r.timeseries["time_s"][-1]
    assert r.complete is False and r.checkpoint is not None and 0.02 <= stopped <= WHOLE - 0.03
    # resumed to a sample time before the whole run's end: the whole run's first rows, byte for byte
    end = round(float(stopped) + 0.03, 2)
    r.resume(duration=end, progress=silent)
    rows = text(r, "timeseries.csv").decode().splitlines(keepends=True)
    assert len(rows) == 1 + round(end / 0.01) + 1
    assert "".join(rows) == "".join(text(whole, "timeseries.csv").decode().splitlines(keepends=True)[: len(rows)])
    bonds = text(r, "broken_bonds.csv").decode().splitlines(keepends=True)
    assert "".join(bonds) == "".join(text(whole, "broken_bonds.csv").decode().splitlines(keepends=True)[: len(bonds)])


def test_a_python_driven_loop_gives_the_clis_files(whole, tmp_path):
    # icebond.Scene: the time loop in Python, one step(n) per output sample, as runSteppedScene steps
    sc = icebond.Scene("spar-ice", tmp_path / "loop", threads=1, progress=silent, duration=WHOLE, **SPAR)
    assert sc.total_steps == 6000 and sc.steps_per_sample == 200 and sc.time == 0
    times = []
    while not sc.done:
        sc.step(sc.steps_per_sample)
        sc.record()
        times.append(sc.time)
    with pytest.raises(ValueError, match="go past the scene's 6000"):
        sc.step(1)
    r = sc.finish()
    np.testing.assert_allclose(times, r.timeseries["time_s"][1:])
    assert len(same_files(whole.dir, r.dir)) == 4  # timeseries, broken bonds, summary, scene.ini
