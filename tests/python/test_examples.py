# examples/python/pile_in_ice.py gives the CSV of examples/pile_in_ice (its C++ twin, built in-tree).
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_python_pile_in_ice_gives_the_cpp_examples_csv(tmp_path):
    cpp = os.environ.get("ICEBOND_PILE_EXAMPLE")
    if not cpp:
        pytest.skip("ICEBOND_PILE_EXAMPLE (the C++ example) is not set; ctest sets it")
    env = dict(os.environ, OMP_NUM_THREADS="1")  # bitwise results need the same thread count
    subprocess.run([cpp, tmp_path / "cpp.csv"], check=True, env=env, capture_output=True)
    py = subprocess.run([sys.executable, ROOT / "examples" / "python" / "pile_in_ice.py", tmp_path / "py.csv"],
                        check=True, env=env, capture_output=True, text=True)
    assert "bonds broken" in py.stdout
    a, b = (np.loadtxt(tmp_path / f, delimiter=",", skiprows=1) for f in ("cpp.csv", "py.csv"))
    assert a.shape == b.shape and a.shape[0] > 50 and a[:, 1].max() > 0  # the ice reached the pile
    np.testing.assert_allclose(b, a, rtol=1e-12, atol=0)  # (the same operations in the same order: today equal)
    assert (tmp_path / "cpp.csv").read_text().splitlines()[0] == (tmp_path / "py.csv").read_text().splitlines()[0]
