"""Running scenes and reading run directories (icebond.run, icebond.open_run, Run)."""
from __future__ import annotations

import io
import numbers
import os
import re
from pathlib import Path

import numpy as np

from . import _icebond

__all__ = ["run", "open_run", "parameters", "scenes", "Run", "Scene"]


def scenes():
    """The built-in scenes: a list of dicts (name, summary, resumable, writes_vtk)."""
    return _icebond.scenes()


def parameters(scene):
    """Every parameter of `scene`, as declared, in the order of `icebond run SCENE --help`.

    Each entry is a dict: key (as in the CLI and scene.ini, with '-'), name (the keyword for
    icebond.run, with '_'), kind ('real', 'integer', 'text'), default (its text, as scene.ini writes
    it), unit, description, and for numbers lo, hi, lo_inclusive, hi_inclusive and range (the text of
    the CLI's messages, e.g. '(0, inf)'), for text choices (empty: any text).
    Raises ValueError for an unknown scene.
    """
    out = []
    for p in _icebond.parameters(scene):
        p = dict(p)
        p["name"] = p["key"].replace("-", "_")
        if p["kind"] != "text":
            p["range"] = _range_text(p)
        out.append(p)
    return out


def _shortest(x):
    # the CLI's formatShortest: the shortest text that reads back as the same double
    if x == int(x) and abs(x) < 1e16:
        return str(int(x))
    return repr(float(x))


def _range_text(p):
    lo, hi = p["lo"], p["hi"]
    hi_text = "inf" if np.isinf(hi) else _shortest(hi)
    lo_text = "-inf" if np.isinf(lo) else _shortest(lo)
    return (("[" if p["lo_inclusive"] else "(") + lo_text + ", " + hi_text +
            ("]" if p["hi_inclusive"] and not np.isinf(hi) else ")"))


def _value_text(key, value):
    # what `--set key=TEXT` would carry: numbers in their shortest round-trip text
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"parameter '{key}': give a number or a text, not {type(value).__name__}")


def _cli_key(name, declared):
    # keywords are written with '_' for the CLI's '-'; a key given with '-' (**{"ice-speed": 2}) is kept
    if name in declared:
        return name
    return name.replace("_", "-")


def run(scene, out, *, threads=0, vtk_every=0, checkpoint_every=0.0, overwrite=False, quiet=False,
        progress=None, config=None, **params):
    """Run a scene into the folder `out`, as `icebond run SCENE --out OUT` does, in this process.

    params are the scene's parameters as keywords, the CLI's '-' written '_':
        icebond.run("spar-ice", "runs/a", duration=2.0, ice_thickness=1.2, mooring="lumped-mass")
    Numbers may be int, float or text ("5e-5"); the value reaches the scene as `--set key=value`
    would. icebond.parameters(scene) lists every key with its default, unit and range; the lists of
    all scenes follow below.

    Options (the CLI's, with '_'):
      threads           OpenMP threads (0: the default). A run's results are bitwise per thread count.
      vtk_every         particle snapshots every N output samples (0: none).
      checkpoint_every  simulated seconds between checkpoints (0: only on Ctrl-C).
      overwrite         replace a run already in `out` (else such a folder is refused).
      quiet             no progress lines.
      progress          a callable given each line of the run's log (progress with ETA, notes,
                        warnings); None: the lines go to sys.stderr. If it raises, the run stops as
                        on Ctrl-C (checkpoint, summary) and the exception is re-raised.
      config            an INI file of key = value lines (the CLI's --config; keywords override it).

    Returns a Run (timeseries, summary, broken_bonds, scene, resume()).

    Ctrl-C stops the run after its current step with a checkpoint and summary.ini, as in the CLI,
    then raises KeyboardInterrupt; open_run(out).resume() continues it. The GIL is released while
    the scene runs.

    Raises ValueError for a bad parameter or option (the CLI's message: key, value, allowed range),
    OSError for files (icebond.CheckpointError, a subclass, for checkpoints), RuntimeError when the
    run itself fails (a state that blew up; the outputs so far are kept).
    """
    values = _values(scene, params)
    if config is not None:
        config = os.fspath(config)
        if not os.path.isdir(config) and not os.access(config, os.R_OK):
            raise FileNotFoundError(2, f"cannot read config file '{config}'", config)
    out = os.fspath(out)
    code = _icebond.run(scene, out, values, config or "", vtk_every=vtk_every, threads=threads,
                        checkpoint_every=checkpoint_every, overwrite=overwrite, quiet=quiet,
                        progress=progress)
    r = Run(out)
    r.exit_code = code
    return r


def _values(scene, params):
    specs = {p["key"] for p in _icebond.parameters(scene)}
    values = []
    for name, value in params.items():
        key = _cli_key(name, specs)
        values.append((key, _value_text(key, value)))
    return values


class Scene(_icebond.Scene):
    """A stepped scene (spar-ice, free-decay, ...) whose time loop is yours.

        sc = icebond.Scene("spar-ice", "runs/s", threads=1, duration=2.0)
        while not sc.done:
            sc.sample()                    # world.step(n) to the next output sample, then record()
            ...                            # read sc.time, sc.progress_text, the growing CSVs
        r = sc.finish()                    # summary.ini; a Run

    The scene is built, its folder prepared (scene.ini) and its first sample written as
    icebond.run does; step(n) runs n steps in C++ without the GIL; record() writes one output
    sample over the steps since the previous one; the files equal icebond.run's when samples are
    taken every steps_per_sample steps and at the end (run() does that). No checkpoints, no Ctrl-C
    checkpoint: use icebond.run for those. Keywords and errors as in icebond.run.
    """

    def __init__(self, scene, out, *, threads=0, vtk_every=0, overwrite=False, progress=None, **params):
        super().__init__(scene, os.fspath(out), _values(scene, params), vtk_every=vtk_every, threads=threads,
                         overwrite=overwrite, progress=progress)

    @property
    def done(self):
        """True once the scene's duration is reached."""
        return self.step_count >= self.total_steps

    def sample(self):
        """Steps to the next output sample (or the end) and records it; returns the steps taken."""
        n = min(self.steps_per_sample - self.step_count % self.steps_per_sample, self.total_steps - self.step_count)
        self.step(n)
        self.record()
        return n

    def run(self):
        """Every remaining sample, then finish(): the CLI's loop from Python. Returns the Run."""
        while not self.done:
            self.sample()
        return self.finish()

    def finish(self):
        """Flushes the outputs and writes summary.ini (complete when the duration was reached);
        returns the Run of the folder."""
        super().finish()
        return Run(self.out)


def open_run(directory):
    """The run in `directory` (complete, interrupted or still running), as a Run.

    Raises FileNotFoundError when the folder holds no run (no scene.ini).
    """
    return Run(directory)


_HEADER = re.compile(r"^# IceBond \S+ scene '([^']+)'")


class Run:
    """A run directory: its outputs as NumPy arrays and dicts, read when asked for.

    Attributes: dir (Path), scene_name, exit_code (of the call that made it; None when opened).
    Every property reads the files anew, so a Run follows a run still being written, and
    resume() shows the continued run.
    """

    def __init__(self, directory):
        self.dir = Path(directory)
        ini = self.dir / "scene.ini"
        if not ini.is_file():
            raise FileNotFoundError(2, f"no run in '{self.dir}': it has no scene.ini", str(ini))
        with open(ini) as f:
            m = _HEADER.match(f.readline())
        if not m:
            raise OSError(f"'{ini}' is not an IceBond scene.ini (its first line names no scene)")
        self.scene_name = m.group(1)
        self.exit_code = None

    def __repr__(self):
        state = {True: "complete", False: "stopped early", None: "no summary"}[self.complete]
        return f"<icebond.Run {self.scene_name} in '{self.dir}' ({state})>"

    @property
    def files(self):
        """The names of the files in the run directory."""
        return sorted(p.name for p in self.dir.iterdir() if p.is_file())

    @property
    def scene(self):
        """The resolved parameters (scene.ini) as a dict, keys with '_' as icebond.run takes them:
        icebond.run(r.scene_name, other, **r.scene) repeats the run."""
        kinds = {p["key"]: p["kind"] for p in _icebond.parameters(self.scene_name)}
        out = {}
        for key, value in _read_key_values(self.dir / "scene.ini", stop_at="# derived").items():
            kind = kinds.get(key, "text")
            out[key.replace("-", "_")] = (float(value) if kind == "real" else
                                          int(float(value)) if kind == "integer" else value)
        return out

    @property
    def summary(self):
        """summary.ini as a dict: numbers as int or float, true/false as bool, the rest as text.
        Empty when the run has written none yet."""
        return {k: _typed(v) for k, v in _read_key_values(self.dir / "summary.ini").items()}

    @property
    def complete(self):
        """True when the run reached its duration, False when it stopped early, None when
        summary.ini does not say (no summary yet, or a scene that writes no 'complete')."""
        return self.summary.get("complete")

    @property
    def timeseries(self):
        """timeseries.csv as a dict of column name (units in the names, as in the CSV) to a
        NumPy array."""
        return self.csv("timeseries.csv")

    @property
    def broken_bonds(self):
        """broken_bonds.csv as a NumPy structured array (fields as the CSV's header: time_s,
        particle_i, particle_j, x_m, y_m, z_m, mode, sigma_Pa, tau_Pa); empty when no bond broke
        or the scene writes no such file."""
        path = self.dir / "broken_bonds.csv"
        if not path.exists():
            return np.zeros(0, dtype=_bond_dtype(
                "time_s,particle_i,particle_j,x_m,y_m,z_m,mode,sigma_Pa,tau_Pa".split(",")))
        header, body = _csv_text(path)
        dtype = _bond_dtype(header)
        if not body:
            return np.zeros(0, dtype=dtype)
        return np.atleast_1d(np.loadtxt(io.StringIO(body), delimiter=",", dtype=dtype))

    def csv(self, name):
        """Any CSV of the run (timeseries.csv, catenary_shape.csv, stiffness_6x6.csv, ...) as a dict
        of column name to a NumPy array: float where every value is a number, text otherwise. A last
        line cut short (a run killed mid-write) is left out."""
        header, body = _csv_text(self.dir / name)
        if not body:
            return {c: np.zeros(0) for c in header}
        try:
            data = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2)
            return {c: data[:, k].copy() for k, c in enumerate(header)}
        except ValueError:
            pass  # a column of names (stiffness_6x6.csv's state, row): column by column
        rows = [line.split(",") for line in body.splitlines()]
        out = {}
        for k, c in enumerate(header):
            col = [r[k] if k < len(r) else "" for r in rows]
            try:
                out[c] = np.array(col, dtype=np.float64)
            except ValueError:
                out[c] = np.array(col)
        return out

    @property
    def checkpoint(self):
        """The path of checkpoint.bin, or None when the run has none (resume needs one)."""
        p = self.dir / "checkpoint.bin"
        return p if p.exists() else None

    def resume(self, duration=None, threads=None, *, quiet=False, progress=None):
        """Continue the run from its checkpoint, as `icebond resume DIR [--duration S] [--threads T]`.

        duration: the new total simulated time [s] (None: the run's own); threads: OpenMP threads
        (None: the checkpoint's; another count is not bitwise). Ctrl-C, progress and the errors are
        as in icebond.run. Returns this Run.
        """
        code = _icebond.resume(os.fspath(self.dir), threads=threads or 0,
                               duration=None if duration is None else float(duration), quiet=quiet,
                               progress=progress)
        self.exit_code = code
        return self

    def stability(self):
        """The checkpointed state's time-step stability report (`icebond resume DIR --stability`)
        as text; nothing is written."""
        lines = []
        _icebond.resume(os.fspath(self.dir), stability=True, quiet=True, progress=lines.append)
        return "\n".join(lines)


def _typed(text):
    t = text.strip()
    if t in ("true", "false"):
        return t == "true"
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def _read_key_values(path, stop_at=None):
    # the rules of runtime/output.h's readKeyValues (and scene.ini's 'key = value' lines)
    out = {}
    if not path.exists():
        return out
    with open(path) as f:
        for line in f:
            if stop_at and line.startswith(stop_at):
                break
            line = line.rstrip("\n")
            if not line or line[0] in "#;" or "=" not in line:
                continue
            key, value = line.split("=", 1)
            out[key.strip()] = value.strip()
    return out


def _csv_text(path):
    if not path.exists():
        raise FileNotFoundError(2, f"the run has no {path.name}", str(path))
    text = path.read_text()
    header, _, body = text.partition("\n")
    # a last row without its line end was cut short: only whole rows count
    body = body[: body.rfind("\n") + 1]
    return header.strip().split(","), body


def _bond_dtype(header):
    def kind(name):
        if name.startswith("particle_"):
            return np.int64
        if name == "mode":
            return "U16"
        return np.float64
    return np.dtype([(c, kind(c)) for c in header])
