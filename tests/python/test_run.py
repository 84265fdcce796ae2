# icebond.run and icebond.open_run on small runs of several scenes; the output files byte-identical
# with the CLI's for the same scene and parameters.
import numpy as np
import pytest

import icebond
from conftest import run_cli, same_files, silent


def test_scenes_and_their_parameters_are_listed():
    names = [s["name"] for s in icebond.scenes()]
    for n in ("impact", "granular-bed", "mooring-static", "spar-ice", "free-decay"):
        assert n in names
    spar = {p["key"]: p for p in icebond.parameters("spar-ice")}
    assert spar["ice-thickness"]["unit"] == "m" and spar["ice-thickness"]["name"] == "ice_thickness"
    assert spar["mooring"]["choices"] and spar["mooring"]["default"] in spar["mooring"]["choices"]
    radius = next(p for p in icebond.parameters("impact") if p["key"] == "radius")
    assert radius["default"] == "0.38" and radius["range"] == "(0, inf)" and radius["description"]
    # help(icebond.run) lists every scene's every key, as `icebond run SCENE --help` does
    for s in names:
        for p in icebond.parameters(s):
            assert p["key"] in icebond.run.__doc__
    assert "[0.002, 1]" in icebond.run.__doc__  # a range, as the CLI prints it


def test_impact_run_reads_as_arrays_and_open_run_gives_the_same(workdir):
    r = icebond.run("impact", "imp", threads=1, speed=2.0, progress=silent)
    assert r.exit_code == 0 and r.scene_name == "impact"
    header = (workdir / "imp" / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert list(r.timeseries) == header
    assert all(isinstance(v, np.ndarray) and len(v) == len(r.timeseries["time_s"]) for v in r.timeseries.values())
    assert r.summary["contact_duration_s"] > 0 and 0 < r.summary["restitution_measured"] < 1
    assert r.scene["speed"] == 2.0 and r.scene["mode"] == "sphere-sphere" and r.scene["radius"] == 0.38
    o = icebond.open_run(workdir / "imp")
    assert o.scene == r.scene and o.summary == r.summary and o.exit_code is None
    for k in r.timeseries:
        np.testing.assert_array_equal(o.timeseries[k], r.timeseries[k])
    assert len(o.broken_bonds) == 0 and o.broken_bonds.dtype.names[0] == "time_s"


def test_scene_dict_repeats_the_run(workdir):
    r = icebond.run("impact", "a", threads=1, mode="sphere-plane", tangential_speed=0.5, progress=silent)
    again = icebond.run(r.scene_name, "b", threads=1, progress=silent, **r.scene)
    assert (workdir / "a" / "timeseries.csv").read_bytes() == (workdir / "b" / "timeseries.csv").read_bytes()
    assert again.summary == r.summary


def test_granular_bed_with_snapshots(workdir):
    r = icebond.run("granular-bed", "bed", threads=1, vtk_every=1, progress=silent, particles=300, duration=0.01,
                    output_interval=0.005)
    np.testing.assert_allclose(r.timeseries["time_s"], [0, 0.005, 0.01])
    assert {"particles.pvd", "particles_000002.vtu"} <= set(r.files)


def test_mooring_static_csvs_with_text_columns(workdir):
    r = icebond.run("mooring-static", "ms", settle=0, progress=silent)
    k = r.csv("stiffness_6x6.csv")
    assert k["state"][0] == "rest" and k["row"][0] == "surge" and k["surge"][0] > 0  # [N/m]
    shape = r.csv("catenary_shape.csv")
    assert shape["tension_N"].dtype == np.float64 and len(shape["tension_N"]) > 10
    assert r.summary  # and open_run reads it back
    assert icebond.open_run("ms").summary == r.summary


def test_progress_goes_to_the_callback(workdir):
    lines = []
    icebond.run("impact", "imp", progress=lines.append)
    assert any(l.startswith("impact (sphere-sphere): contact") for l in lines)
    assert all("\n" not in l for l in lines)


def test_the_thread_count_of_a_run_does_not_outlive_it(workdir):
    before = icebond._icebond.thread_count()
    icebond.run("impact", "imp", threads=1, progress=silent)
    assert icebond._icebond.thread_count() == before


# the same scene and parameters from Python and from the CLI: every output file byte-identical
CASES = {
    "impact": (dict(threads=1), ["--threads", "1"]),
    "impact-plane": (dict(threads=1, mode="sphere-plane", tangential_speed=0.5, ice_restitution=0.5),
                     ["--threads", "1", "--set", "mode=sphere-plane", "tangential-speed=0.5", "ice-restitution=0.5"]),
    "granular-bed": (dict(threads=1, vtk_every=1, particles=300, duration=0.01, output_interval=0.005),
                     ["--threads", "1", "--vtk-every", "1", "--set", "particles=300", "duration=0.01",
                      "output-interval=0.005"]),
    "mooring-static": (dict(settle=0), ["--set", "settle=0"]),
    "free-decay": (dict(threads=1, duration=2, dof="heave"), ["--threads", "1", "--set", "duration=2", "dof=heave"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_outputs_are_byte_identical_with_the_cli(workdir, case):
    scene = case.replace("-plane", "")
    kwargs, args = CASES[case]
    code = icebond.run(scene, "py", progress=silent, **kwargs).exit_code
    cli = run_cli("run", scene, "--out", "cli", "-q", *args, check=False)
    assert cli.returncode == code, cli.stderr
    names = same_files(workdir / "py", workdir / "cli")
    assert "scene.ini" in [str(n) for n in names]
