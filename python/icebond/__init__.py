"""IceBond from Python: run scenes, read run directories as NumPy arrays (docs/python.md).

    import icebond
    r = icebond.run("impact", "runs/impact", speed=2.0)
    r.timeseries["time_s"], r.summary, r.scene
    icebond.parameters("spar-ice")          # every key: default, unit, range, help
    icebond.open_run("runs/old").resume(duration=20.0)
"""
from ._icebond import CheckpointError, World, __version__
from . import _icebond
from ._run import Run, Scene, open_run, parameters, run, scenes

__all__ = ["run", "open_run", "parameters", "scenes", "Run", "Scene", "World", "CheckpointError", "__version__"]


def _scene_parameter_doc():
    # help(icebond.run) lists every scene's parameters, as `icebond run SCENE --help` prints them
    parts = ["\nParameters of each scene (key = default [unit]  description  range), keywords with '_':\n"]
    for s in _icebond.scenes():
        parts.append(f"\n{s['name']} - {s['summary']}\n")
        parts.append(_icebond.help_text(s["name"]))
    return "".join(parts)


run.__doc__ += _scene_parameter_doc()
