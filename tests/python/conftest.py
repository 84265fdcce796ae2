# Shared pieces of the Python module's tests (ctest runs each file: tests/CMakeLists.txt).
import os
import shutil
import subprocess
from pathlib import Path

import pytest

# A narrow periodic strip jammed against the hull: contact and breaking from the first steps
# (tests/scenes/test_checkpoint.cpp's case, with the cheaper catenary mooring).
SPAR = dict(domain_width=8, upstream_length=3, ice_speed=2, ice_gap=0.02, initial_sheet="upstream", dt="5e-5",
            output_interval=0.01)
SPAR_CLI = ["domain-width=8", "upstream-length=3", "ice-speed=2", "ice-gap=0.02", "initial-sheet=upstream",
            "dt=5e-5", "output-interval=0.01"]


def silent(line):
    """A progress callback that drops the log (the tests' output stays short)."""


def cli_path():
    path = os.environ.get("ICEBOND_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("ICEBOND_CLI (the icebond executable) is not set; ctest sets it")
    return path


def run_cli(*args, check=True):
    """Runs the icebond executable; returns the CompletedProcess (stdout and stderr as text)."""
    r = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"icebond {' '.join(map(str, args))} exited {r.returncode}:\n{r.stderr}")
    return r


def same_files(a, b):
    """Asserts that folders a and b hold the same file names with byte-identical contents."""
    a, b = Path(a), Path(b)
    names_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    names_b = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    assert names_a == names_b
    for name in names_a:
        assert (a / name).read_bytes() == (b / name).read_bytes(), f"{name} differs"
    return names_a


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A fresh folder, also the current one: relative --out paths then read the same in both runs."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
