"""tools/compare_results.py: every dataset of two results/ trees compared, nested scenario folders included."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import xarray as xr

TOOL = Path(__file__).resolve().parents[1] / "tools" / "compare_results.py"


def _tree(root: Path, scale: float) -> Path:
    for rel, values in (("s2/a.nc", [1.0, 2.0, 3.0]), ("reconciled/s2/a.nc", [1.0, 2.0, 3.0 * scale])):
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        xr.Dataset({"x": ("i", np.array(values), {"units": "1", "long_name": "x"})}).to_netcdf(path)
    return root


def test_a_difference_in_a_scenario_folder_is_found_and_fails(tmp_path):
    old, new = _tree(tmp_path / "old", 1.0), _tree(tmp_path / "new", 1.0 + 1e-6)
    run = subprocess.run([sys.executable, str(TOOL), str(old), str(new)], capture_output=True, text=True)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "reconciled/s2/a.nc:\n  differs  x" in run.stdout
    assert "s2/a.nc: equal within rtol 1e-08" in run.stdout
    assert "2 datasets compared; 1 shared variables differ" in run.stdout
    same = subprocess.run([sys.executable, str(TOOL), str(old), str(old)], capture_output=True, text=True)
    assert same.returncode == 0 and "2 datasets compared; 0 shared" in same.stdout
