# Bad input raises ValueError (a bad parameter or option) or OSError (files, checkpoints) with the
# CLI's own message, and never ends the process.

import pytest

import icebond
from conftest import run_cli, silent

# (scene, Python keywords, the CLI's arguments, the exception, a part of the message)
CASES = {
    "out of range": ("impact", dict(radius=-0.1), ["--set", "radius=-0.1"], ValueError,
                     "parameter 'radius' = -0.1 m is out of range: allowed (0, inf)"),
    "unknown key": ("impact", dict(colour="blue"), ["--set", "colour=blue"], ValueError, "unknown parameter 'colour'"),
    "not a number": ("impact", dict(speed="fast"), ["--set", "speed=fast"], ValueError,
                     "'speed' = 'fast' is not a finite decimal number"),
    "beyond a double": ("impact", dict(speed="1e400"), ["--set", "speed=1e400"], ValueError,
                        "'speed' = '1e400' is out of the range of a double"),
    "infinite": ("impact", dict(speed=float("inf")), ["--set", "speed=inf"], ValueError,
                 "is not a finite decimal number"),
    "not a choice": ("impact", dict(mode="cube"), ["--set", "mode=cube"], ValueError, "not one of"),
    "not an integer": ("granular-bed", dict(particles=300.5), ["--set", "particles=300.5"], ValueError,
                       "'particles' = '300.5' is not an integer"),
    "unknown scene": ("no-such-scene", {}, [], ValueError, "unknown scene 'no-such-scene' (scenes: "),
    "dt too large for the contact": ("impact", dict(dt=5e-3), ["--set", "dt=5e-3"], ValueError,
                                     "'dt' = 0.005 s is too large for this contact"),
    "no step": ("granular-bed", dict(particles=300, duration=1e-5), ["--set", "particles=300", "duration=1e-5"],
                ValueError, "the run would take no step"),
    "too many steps": ("granular-bed", dict(duration=1e6), ["--set", "duration=1e6"], ValueError,
                       "would take 2e+10 steps; allowed at most 1e+09"),
    "below the calibration's beam": ("spar-ice", dict(ice_thickness=0.01), ["--set", "ice-thickness=0.01"],
                                     ValueError, "'ice-thickness' = 0.01 m is out of range"),
    "negative vtk-every": ("impact", dict(vtk_every=-1), ["--vtk-every", "-1"], ValueError,
                           "parameter 'vtk-every' = -1 must be >= 0"),
    "negative threads": ("impact", dict(threads=-2), ["--threads", "-2"], ValueError,
                         "parameter 'threads' = -2 must be >= 0"),
    "checkpoint of a plain scene": ("mooring-static", dict(checkpoint_every=1.0), ["--checkpoint-every", "1"], ValueError,
                                    "scene 'mooring-static' cannot be checkpointed (--checkpoint-every)"),
    "config is a directory": ("impact", dict(config="/tmp"), ["--config", "/tmp"], ValueError, "is a directory"),
    "mooring below the seabed": ("mooring-static", dict(fairlead_z=-400), ["--set", "fairlead-z=-400"], ValueError,
                                 "parameter 'fairlead-z' = -400"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_raises_with_the_clis_message(workdir, case):
    scene, kwargs, args, error, part = CASES[case]
    with pytest.raises(error) as e:
        icebond.run(scene, "out", progress=silent, **kwargs)
    assert part in str(e.value)
    cli = run_cli("run", scene, "--out", "cli", "-q", *args, check=False)
    assert cli.returncode == 2 and f"icebond: error: {e.value}\n" in cli.stderr


def test_a_folder_holding_a_run_is_refused_without_overwrite(workdir):
    icebond.run("impact", "out", progress=silent)
    with pytest.raises(ValueError, match="holds a run .* give --overwrite to replace it"):
        icebond.run("impact", "out", progress=silent)
    assert icebond.run("impact", "out", overwrite=True, progress=silent).exit_code == 0


def test_a_value_of_no_parameter_type_is_a_type_error(workdir):
    with pytest.raises(TypeError, match="parameter 'speed'"):
        icebond.run("impact", "out", speed=[1, 2])


def test_missing_config_file_is_file_not_found(workdir):
    with pytest.raises(FileNotFoundError, match="cannot read config file '/no/such/file.ini'"):
        icebond.run("impact", "out", config="/no/such/file.ini")
    assert "cannot read config file '/no/such/file.ini'" in run_cli("run", "impact", "--out", "o", "--config",
                                                                    "/no/such/file.ini", check=False).stderr


def test_an_output_folder_that_cannot_be_made_is_an_os_error(workdir):
    (workdir / "file").write_text("")
    with pytest.raises(OSError):
        icebond.run("impact", "file/out", progress=silent)


def test_a_folder_without_a_run_is_file_not_found(workdir):
    with pytest.raises(FileNotFoundError, match="no run in"):
        icebond.open_run(workdir / "nothing")
    with pytest.raises(FileNotFoundError):
        icebond.open_run(workdir)


def test_resume_without_or_with_a_damaged_checkpoint_is_a_checkpoint_error(workdir):
    r = icebond.run("impact", "imp", progress=silent)
    with pytest.raises(icebond.CheckpointError) as e:
        r.resume()
    assert isinstance(e.value, OSError)
    assert f"icebond: checkpoint error: {e.value}\n" in run_cli("resume", "imp", check=False).stderr
    (workdir / "imp" / "checkpoint.bin").write_bytes(b"ICEBOND-CKPT\n\x03\x00\x00")
    with pytest.raises(icebond.CheckpointError) as e:
        r.resume()
    assert f"icebond: checkpoint error: {e.value}\n" in run_cli("resume", "imp", check=False).stderr


def test_resume_to_a_bad_duration_is_a_value_error(workdir):
    with pytest.raises(ValueError, match="parameter 'threads' = -1 must be >= 0"):
        icebond.open_run(icebond.run("impact", "imp", progress=silent).dir).resume(threads=-1)
    from conftest import SPAR
    r = icebond.run("spar-ice", "spar", threads=1, checkpoint_every=0.02, duration=0.02, progress=silent, **SPAR)
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match="parameter 'duration' = .* is out of range: allowed \\(0, inf\\)"):
            r.resume(duration=bad, progress=silent)
    with pytest.raises(ValueError, match="is shorter than the checkpoint's time 0.02"):
        r.resume(duration=0.01, progress=silent)
    assert r.scene["duration"] == 0.02  # a refused resume leaves scene.ini as it was
