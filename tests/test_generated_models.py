"""Generated numpy model code: equal to its sympy derivation, up to date, and free of sympy at run time."""

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from rotorabs.derivations import (
    blade_absorber,
    codegen,
    fluid_elastic,
    ground_resonance,
    rigid_blade_offset,
    rigid_blade_radial,
)
from rotorabs.models.generated import blade_absorber as gen_blade_absorber
from rotorabs.models.generated import fluid_elastic as gen_fluid_elastic
from rotorabs.models.generated import ground_resonance as gen_ground_resonance
from rotorabs.models.generated import rigid_blade_offset as gen_rigid_blade_offset
from rotorabs.models.generated import rigid_blade_radial as gen_rigid_blade_radial

BATCH = (4, 5)
"""20 random points per model."""

# physically sensible ranges of every parameter (nondimensional, see the derivation docstrings)
RANGES = {
    "a": (0.2, 0.9), "r_c": (0.2, 0.9), "c_a": (-0.05, 0.05), "e": (0.0, 0.1), "zeta_a": (0.1, 0.8),
    "alpha_m": (0.005, 0.06), "alpha_f": (0.5, 1.5), "nu_zeta": (0.3, 1.5), "zeta_L": (0.0, 0.05),
    "mu_t": (0.0, 0.3), "G": (1.0, 10.0),
    "nu_beta": (1.0, 1.3), "c_zeta": (0.0, 0.1), "h": (0.2, 1.5), "s_beta": (1.2, 1.8), "m_b": (2.0, 4.0),
    "beta_0": (0.0, 0.06), "gamma": (3.0, 9.0), "theta_0": (0.0, 0.15), "lambda_i": (0.0, 0.08),
    "cd_a": (0.0, 0.003), "i_x": (0.5, 5.0), "i_y": (0.5, 5.0), "c_x": (0.0, 0.5), "c_y": (0.0, 0.5),
    "k_x": (0.1, 5.0), "k_y": (0.1, 5.0), "psi": (0.0, 2 * np.pi),
    "m_a": (0.005, 0.05), "x_s": (0.0, 0.05), "k_a": (0.01, 0.3), "beta_p": (0.0, 0.05),
}


def _same(keys):
    return {k: (k,) for k in keys}


MCKFW = _same(("M", "C", "K", "f", "energy_weights"))

# (generated function, derivation thunk, parameter symbols, {output: derivation keys summed})
CASES = {
    "rigid_blade_radial": (gen_rigid_blade_radial.evaluate, rigid_blade_radial.derive,
                           rigid_blade_radial.PARAMETERS, MCKFW),
    "offset_radial": (gen_rigid_blade_offset.evaluate_radial, rigid_blade_offset.derive_radial,
                      rigid_blade_offset.RADIAL_PARAMETERS, MCKFW),
    "offset_chordwise": (gen_rigid_blade_offset.evaluate_chordwise, rigid_blade_offset.derive_chordwise,
                         rigid_blade_offset.CHORDWISE_PARAMETERS, MCKFW),
    **{f"fluid_elastic_{spring}": (getattr(gen_fluid_elastic, f"evaluate_{spring}"),
                                   lambda spring=spring: fluid_elastic.derive(spring),
                                   fluid_elastic.PARAMETERS, MCKFW)
       for spring in fluid_elastic.SPRING_CONVENTIONS},
    "ground_resonance": (gen_ground_resonance.evaluate, ground_resonance.derive, ground_resonance.PARAMETERS,
                         _same(("M", "C", "K", "energy_weights"))),
    "ground_resonance_blade": (gen_ground_resonance.evaluate_blade, ground_resonance.derive_blade,
                               (*ground_resonance.PARAMETERS, ground_resonance.PSI),
                               {"M": ("M",), "C": ("C", "Ca"), "K": ("K", "Ka")}),
    "blade_absorber": (gen_blade_absorber.evaluate, blade_absorber.derive, blade_absorber.PARAMETERS,
                       _same(("M", "C", "K", "f", "tension"))),
}


def _lambdified(expr, symbols, values):
    """Entry-by-entry lambdify of a sympy matrix (or scalar), broadcast to the batch: ``(..., n, m)`` or ``(...)``."""
    if not isinstance(expr, sp.MatrixBase):
        return np.broadcast_to(sp.lambdify(symbols, expr, "numpy")(*values), BATCH)
    return np.stack([np.stack([np.broadcast_to(sp.lambdify(symbols, expr[i, j], "numpy")(*values), BATCH)
                               for j in range(expr.cols)], axis=-1) for i in range(expr.rows)], axis=-2)


@pytest.mark.parametrize("case", CASES)
def test_generated_equals_derivation(case):
    function, derive, symbols, outputs = CASES[case]
    rng = np.random.default_rng(sum(map(ord, case)))
    values = [rng.uniform(*RANGES[str(s)], size=BATCH) for s in symbols]
    # the first parameter as a scalar: the generated code must broadcast it (and constant entries)
    values[0] = values[0][0, 0]
    got = function(*values)
    derived = derive()
    assert set(got) == set(outputs)
    for name, keys in outputs.items():
        expr = sum((derived[k] for k in keys[1:]), derived[keys[0]])
        want = _lambdified(expr, symbols, values)
        assert got[name].shape == want.shape, name
        scale = np.max(np.abs(want))
        np.testing.assert_allclose(got[name], want, rtol=1e-12, atol=1e-14 * scale, err_msg=f"{case} {name}")


@pytest.mark.parametrize("module, derivation_symbols, name", [
    (gen_rigid_blade_radial, rigid_blade_radial.PARAMETERS, "PARAMETERS"),
    (gen_rigid_blade_offset, rigid_blade_offset.RADIAL_PARAMETERS, "RADIAL_PARAMETERS"),
    (gen_rigid_blade_offset, rigid_blade_offset.CHORDWISE_PARAMETERS, "CHORDWISE_PARAMETERS"),
    (gen_fluid_elastic, fluid_elastic.PARAMETERS, "PARAMETERS"),
    (gen_ground_resonance, ground_resonance.PARAMETERS, "PARAMETERS"),
    (gen_ground_resonance, (*ground_resonance.PARAMETERS, ground_resonance.PSI), "BLADE_PARAMETERS"),
    (gen_blade_absorber, blade_absorber.PARAMETERS, "PARAMETERS"),
])
def test_parameter_names_follow_the_derivation(module, derivation_symbols, name):
    assert getattr(module, name) == tuple(s.name for s in derivation_symbols)


def test_constants_copied_from_the_derivations():
    assert gen_fluid_elastic.SPRING_CONVENTIONS == fluid_elastic.SPRING_CONVENTIONS
    assert gen_ground_resonance.COORDINATES == ground_resonance.COORDINATES
    assert gen_ground_resonance.BLADE_COORDINATES == ground_resonance.BLADE_COORDINATES
    assert gen_blade_absorber.COORDINATES == blade_absorber.COORDINATES


def test_checked_in_files_are_up_to_date():
    """Editing a derivation (or the generator) without regenerating fails here."""
    files = codegen.generated_files()
    assert {p.name for p in files} == {p.name for p in codegen.OUTPUT_DIR.glob("*.py")}
    for path, text in files.items():
        assert path.read_text() == text, f"{path.name} is stale: run {codegen.COMMAND}"


def test_generated_header_and_imports():
    for path, text in codegen.generated_files().items():
        assert text.startswith(f"# Generated by {codegen.COMMAND} from rotorabs.derivations.") or \
            path.name == "__init__.py"
        assert "; do not edit" in text.splitlines()[0]
        imports = [line for line in text.splitlines() if line.startswith(("import ", "from "))]
        assert imports in ([], ["import numpy as np"]), path.name


def test_runtime_modules_import_neither_sympy_nor_scipy_stats():
    """Jobs import only generated code, and no module pays scipy.stats (0.5 s) at import. The thesis'
    study modules, whose tables and claims jobs import them without fitting anything, do not import
    scipy.optimize either (the beyond-thesis design modules do: they optimise in every job)."""
    code = """
import importlib, pkgutil, sys
import rotorabs.figures, rotorabs.models, rotorabs.studies
names = ["rotorabs.jobs", "rotorabs.report", "rotorabs.publish", "rotorabs.figures.jobs"]
thesis = [m.name for m in pkgutil.iter_modules(rotorabs.studies.__path__, "rotorabs.studies.")
          if not m.name.split(".")[-1].startswith("beyond")]
for name in names + thesis:
    importlib.import_module(name)
    assert "scipy.optimize" not in sys.modules, name
for package in (rotorabs.studies, rotorabs.figures, rotorabs.models):
    names += [m.name for m in pkgutil.walk_packages(package.__path__, package.__name__ + ".")]
for name in names:
    importlib.import_module(name)
    assert "sympy" not in sys.modules and "scipy.stats" not in sys.modules, name
print(len(thesis), len(names))
"""
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    n_thesis, n_all = map(int, run.stdout.split())
    assert n_thesis > 10 and n_all > 20
