"""A built wheel carries the package rotors: rotorabs works from any directory after ``pip install``."""

import shutil
import subprocess
import sys
import textwrap
import venv
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

SCRIPT = textwrap.dedent("""
    import numpy as np
    import rotorabs
    from rotorabs import rotors
    from rotorabs.studies import s3

    print(rotorabs.__file__)
    assert rotors.load("afdd").name == "afdd"
    ds = s3.rpm_sweep(np.linspace(500.0, 900.0, 5), rotor="afdd")
    assert ds.sizes["rpm"] == 5
    assert np.isfinite(ds["frequency"].sel(mode="regressing_lag").values).all()
    assert np.isfinite(ds["decay_rate"].sel(mode="body_roll").values).all()
""")


def _run(*args, cwd=None):
    return subprocess.run(args, cwd=cwd, check=True, capture_output=True, text=True, timeout=300)


def test_wheel_install_finds_the_rotor_files(tmp_path):
    # build from a copy of the sources, so that the build leaves nothing in the repository
    source = tmp_path / "source"
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(".git", "results", "build", "*.egg-info", ".snakemake",
                                                                "__pycache__", ".pytest_cache", ".ruff_cache"))
    wheels = tmp_path / "wheels"
    _run(sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(wheels),
         str(source))
    wheel = next(wheels.glob("rotorabs-*.whl"))
    env = tmp_path / "venv"
    venv.create(env, system_site_packages=True, with_pip=True)
    python = env / "bin" / "python"
    _run(str(python), "-m", "pip", "install", "--no-deps", "--force-reinstall", "-q", str(wheel))
    work = tmp_path / "elsewhere"
    work.mkdir()
    out = _run(str(python), "-I", "-c", SCRIPT, cwd=work)
    installed = Path(out.stdout.strip().splitlines()[-1]).resolve()
    assert installed.is_relative_to(env.resolve()), installed
    assert not installed.is_relative_to(REPO)
