"""Figure families: what each figure shows is its dataset, figure numbers as the thesis lists them, saving.

Datasets are small ones made by the real study functions; expected figure numbers and cases come from
the thesis' list of figures (``/work/shared/thesis`` text or the ranges of the study matrix), not from
the figure modules.
"""

import importlib
import re
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from drawing import drawn
from matplotlib.contour import QuadContourSet
from matplotlib.patches import Rectangle

from rotorabs.figures import style
from rotorabs.figures.style import save_figure
from rotorabs.studies import (
    beyond_articulated,
    beyond_design,
    beyond_failures,
    beyond_hammond,
    beyond_harvesting,
    beyond_response_design,
    beyond_spinup,
    beyond_vibration,
    s2,
    s3,
    s4,
    s5_modes,
    s5_response,
    s6,
    s7,
    se,
)

THESIS = Path("/work/shared/thesis/byers-2006-thesis.txt")
CLAIMS_CSV = Path(__file__).resolve().parents[1] / "data" / "thesis_claims.csv"


def _numbers(prefix, first, last):
    return [f"{prefix}-{n}" for n in range(first, last + 1)]


FAMILIES = {
    "s2_modal": _numbers("2", 4, 12),
    "s2_frf": _numbers("2", 13, 15),
    "s2_amplitude": _numbers("2", 16, 24),
    "s3_ground_resonance": _numbers("3", 3, 21),
    "s4_damping": _numbers("4", 3, 14),
    "s4_amplitude": _numbers("4", 15, 26),
    "s5_modes": ["5-5"],
    "s5_tip": _numbers("5", 6, 14) + ["5-114"],
    "s5_absorber": _numbers("5", 15, 23) + ["5-115"],
    "s5_root": _numbers("5", 24, 68) + _numbers("5", 116, 120),
    "s5_spanwise": _numbers("5", 69, 95) + _numbers("5", 121, 123),
    "s5_hub": _numbers("5", 96, 113) + ["5-124", "5-125"],
    "sd_frf": ["D-1", "D-2"],
    "se_comparison": ["E-3"],
    "se_response": _numbers("E", 4, 14),
    "s6_nonlinear_spring": ["6-3", "6-4", "6-5"],
    "s6_euler_spring": ["6-7", "6-euler-spinup"],
    "s6_fluid_elastic": ["6-fluid-elastic-map"],
    "s7_energy": ["7-energy-cycle", "7-power-map"],
}
"""Family module -> its figure numbers (the brief's table; thesis numbering of the list of figures)."""
DATASETS = {"s2_modal": ["modal"], "s2_frf": ["frf"], "s2_amplitude": ["amplitude"],
            "s3_ground_resonance": ["sweep", "baseline"], "s4_damping": ["comparison"], "s4_amplitude": ["comparison"],
            "s5_modes": ["fig_5_5"], "sd_frf": ["waterbed"], "se_comparison": ["comparison"],
            "se_response": ["response"], "s6_nonlinear_spring": ["nonlinear_spring"],
            "s6_euler_spring": ["euler_spring"], "s6_fluid_elastic": ["fluid_elastic"],
            "s7_energy": ["energy", "power_map"],
            **{f"s5_{v}": ["bo105_sweep", "hart1_sweep"] for v in ("tip", "absorber", "root", "spanwise", "hub")}}
"""Family module -> the ``datasets`` keys its ``draw`` reads (the brief's table)."""
EXTRA = {"6-euler-spinup", "6-fluid-elastic-map", "7-energy-cycle", "7-power-map"}  # not thesis figures
BEYOND_FAMILIES = {"beyond_hammond": ["beyond-hammond-stability"],
                   "beyond_articulated": ["beyond-articulated-absorbers"],
                   "beyond_design": ["beyond-design-front"],
                   "beyond_failures": ["beyond-failures-stability", "beyond-failures-spread"],
                   "beyond_harvesting": ["beyond-harvesting-load", "beyond-harvesting-flight"],
                   "beyond_vibration": ["beyond-vibration-tradeoff"], "beyond_spinup": ["beyond-spinup"],
                   "beyond_response_design": ["beyond-response-design"]}
"""The figure families of the studies beyond the thesis (report chapter "Beyond the thesis")."""
BEYOND_DATASETS = {"beyond_hammond": ["hammond"], "beyond_articulated": ["map", "minimum_mass"],
                   "beyond_design": ["design", "fronts"], "beyond_failures": ["failures", "spread"],
                   "beyond_harvesting": ["load", "flight"], "beyond_vibration": ["vibration"],
                   "beyond_spinup": ["spinup"],
                   "beyond_response_design": ["response_design", "response_front"]}


def _module(family):
    return importlib.import_module(f"rotorabs.figures.{family}")


def _thesis_list_of_figures():
    """Thesis figure number -> title, from the list of figures (the first occurrence of each number)."""
    out = {}
    for line in THESIS.read_text(encoding="utf-8", errors="replace").splitlines():
        m = re.match(r"Figure ([0-9A-E]+-\d+): (.*?)\s*(\.{4,}\s*\d*)?$", line.strip())
        if m:
            out.setdefault(m.group(1), m.group(2))
    return out


def _thesis_case(title):
    """``(a, zeta_a)`` of a list-of-figures title: the extraction writes ``a = 0.7`` as ``70a .=``."""
    values = {("zeta_a" if zeta else "a"): float(f"{d2}.{d1}")
              for d1, d2, zeta in re.findall(r"(\d)(\d)a \.=(ζ?)", title)}
    return values.get("a"), values.get("zeta_a")


def _lines(ax):
    """Data lines of an axis: in data coordinates (no axhline/axvline), with points (no legend proxies)."""
    return [line for line in ax.get_lines() if len(line.get_xdata()) > 1 and line.get_transform() is ax.transData]


def _finite(values):
    """The finite values (a curve broken with NaN where its mode label swaps, or a diverged point)."""
    y = np.asarray(values, dtype=float)
    return y[np.isfinite(y)]


def _y(line):
    return _finite(line.get_ydata())


def _open(x):
    """A closed periodic curve (first point repeated at 360 deg) without its repeated point."""
    return np.asarray(x, dtype=float)[:-1]


def _unit(ds, name):
    return ds[name].attrs["units"].replace(" ", "-")


def _text(fig):
    """Every title of a figure (suptitle and axes titles)."""
    return " ".join([fig.get_suptitle()] + [ax.get_title() for ax in fig.axes])


# ---------------------------------------------------------------- small datasets from the real studies
AF = np.linspace(0.5, 1.5, 41)
AM2 = [0.01, 0.05]


@pytest.fixture(scope="module")
def chapter2():
    grid = ([0.3, 0.5, 0.7], [0.3, 0.5, 0.7], AM2, AF)
    return {"modal": s2.modal_sweep(*grid), "amplitude": s2.absorber_amplitude_1rev(*grid),
            "frf": s2.frequency_response(0.7, 0.3, [0.0, 0.05], 1.0, np.linspace(0.0, 2.0, 201))}


@pytest.fixture(scope="module")
def chapter3():
    rpm = np.linspace(200.0, 1000.0, 41)
    return {"baseline": s3.rpm_sweep(rpm), "sweep": s3.rpm_sweep(rpm, [0.3, 0.5, 0.7], [0.3, 0.5], [0.01, 0.03, 0.05])}


@pytest.fixture(scope="module")
def chapter4():
    return {"comparison": s4.comparison(**s4.thesis_grid(n_alpha_f=41))}


@pytest.fixture(scope="module")
def chapter5():
    """One BO-105 case (a = 0.5, zeta_a = 0.3; the figures select the nearest), one HART I absorber."""
    bo105 = s5_response.bo105_absorber_sweep(a=0.5, zeta_a=0.3, alpha_m=AM2, trim=s5_response.bo105_baseline_trim(),
                                              n_psi=36, n_r=11)
    hart1 = s5_response.hart1_absorber_sweep(alpha_m=0.05, trim=s5_response.hart1_baseline_trim(n_elements=6),
                                              n_elements=6, n_psi=36, n_r=11)
    return {"bo105_sweep": bo105, "hart1_sweep": hart1, "fig_5_5": s5_modes.fig_5_5(n_points=21, n_elements=6),
            "waterbed": s5_response.waterbed_frf(n_frequency=101, n_fine=51)}


@pytest.fixture(scope="module")
def appendix_e():
    return {"response": se.response(s5_modes.table_e_1(n_elements=10), n_elements=10, n_psi=37, n_r=21),
            "comparison": se.comparison(n_psi=37)}


@pytest.fixture(scope="module")
def chapters67():
    return {"nonlinear_spring": s6.nonlinear_spring(t_end=6.0, t_impulse=3.0, n_out=601),
            "euler_spring": s6.euler_spring(rpm_fraction=np.linspace(0.5, 1.1, 13)),
            "fluid_elastic": s6.fluid_elastic([0.3, 0.7], 0.3, 0.05, 1.0, s6.default_mu_t(11), s6.default_G(12)),
            "energy": s7.energy(n_revolutions=10, n_per_rev=200),
            "power_map": s7.power_map([0.3, 0.7], [0.3, 0.5], [0.03, 0.05], np.linspace(0.5, 1.5, 11))}


@pytest.fixture(scope="module")
def beyond(chapter5):
    trim = s5_response.bo105_baseline_trim()
    bounds = {"a": (0.3, 0.9), "zeta_a": (0.05, 1.0), "alpha_m": (0.01, 0.05), "alpha_f": (0.8, 1.45)}
    return {"hammond": beyond_hammond.hammond_stability(np.linspace(10.0, 40.0, 31), hill_every=10),
            "load": beyond_harvesting.damping_sweep(np.geomspace(0.1, 1e5, 41), (20.0, 50.0)),
            "flight": beyond_harvesting.flight_power(chapter5["bo105_sweep"]),
            "map": beyond_articulated.absorber_map(np.linspace(5.0, 40.0, 15), (0.05, 0.2), (0.5, 2.0)),
            "minimum_mass": beyond_articulated.minimum_mass(np.linspace(5.0, 40.0, 15), (0.05, 0.2), (0.5, 2.0),
                                                            (1.0, 5.0), (1.25,), bisection_steps=0),
            "design": beyond_design.reference_design(CLAIMS_CSV, restarts=1),
            "fronts": beyond_design.pareto_fronts(CLAIMS_CSV, stroke_limits=(0.02,), alpha_m_limits=(0.05,),
                                                  n_sample_log2=6, restarts=1),
            "failures": beyond_failures.failure_stability(np.linspace(600.0, 900.0, 7), a=[0.7], zeta_a=[0.3],
                                                          alpha_m=[0.05]),
            "spread": beyond_failures.manufacturing_spread(np.linspace(700.0, 800.0, 3), sigmas=(0.0, 0.1),
                                                           n_samples=4),
            "vibration": beyond_vibration.vibration_sweep(a=(0.7,), n_alpha_f=3, n_psi=36, trim=trim),
            "response_design": beyond_response_design.response_design(
                trim, bounds=bounds, thesis_cases={"a": [0.5, 0.7], "zeta_a": [0.3], "alpha_m": [0.05]}, n_psi=36,
                popsize=2, maxiter=1),
            "response_front": beyond_response_design.response_front(
                trim, bounds=bounds, hub_load_limits=[150.0, 170.0], thesis_cases={"a": [0.7], "zeta_a": [0.3],
                                                                                   "alpha_m": [0.05]},
                n_psi=36, popsize=2, maxiter=1),
            "spinup": beyond_spinup.spinup_study(ramp_times=(10.0,), cases=("absorbers",))}


def _each(family, datasets, check):
    """Draw every figure of ``family`` and run ``check(fig, spec, number)`` on it."""
    module = _module(family)
    for number in module.FIGURES:
        with drawn(module, datasets, number) as fig:
            check(fig, module.FIGURES[number], number)


# ---------------------------------------------------------------- figures reused within a family
REUSING = [f for f in FAMILIES if getattr(_module(f), "subplots", None) is style.subplots]
"""The families whose figures come from :func:`rotorabs.figures.style.subplots` (one figure per layout, reused)."""


@pytest.mark.parametrize("family", REUSING)
def test_a_reused_figure_is_byte_for_byte_the_figure_drawn_fresh(family, request, tmp_path):
    """Drawn one after another on the reused figure (as the figure job does), each figure's PNG equals the one
    drawn on a new figure: nothing a figure draws or sets carries over to the next. The first three and the
    last three figures of the family (its different kinds, e.g. BO-105 then HART I)."""
    datasets = request.getfixturevalue(FIXTURE_OF[family.split("_")[0]])
    module = _module(family)
    numbers = list(module.FIGURES)
    numbers = numbers[:3] + numbers[3:][-3:]

    def png(fig, name):
        return save_figure(fig, tmp_path / name, formats=("png",))[0].read_bytes()

    style.release_figures()
    figures, reused = [], []
    for i, n in enumerate(numbers):
        fig = module.draw(datasets, n)
        figures.append(id(fig))
        reused.append(png(fig, f"reused_{i}"))
    assert len(set(figures)) < len(numbers)  # the pool was used
    for i, n in enumerate(numbers):
        style.release_figures()
        assert png(module.draw(datasets, n), f"fresh_{i}") == reused[i], f"{family} figure {n}"
    style.release_figures()


def test_the_pool_hands_out_a_new_figure_while_one_is_in_use():
    """Two figures of one layout drawn before either is saved are two figures; the pool keeps one."""
    style.release_figures()
    first, _ = style.subplots(figsize=(2.0, 2.0))
    second, _ = style.subplots(figsize=(2.0, 2.0))
    assert first is not second
    plt.close(first)  # the pool keeps the second
    style.release_figures()


# ---------------------------------------------------------------- numbering
def test_families_partition_the_figures():
    seen = []
    for family, numbers in FAMILIES.items():
        module = _module(family)
        assert list(module.FIGURES) == numbers, family
        # the docstring says which figures it draws and from which datasets
        assert numbers[0] in module.__doc__ and numbers[-1] in module.__doc__, family
        assert all(f'"{key}"' in module.__doc__ for key in DATASETS[family]), family
        seen += numbers
    assert len(seen) == len(set(seen)) == 207
    assert set(seen) - EXTRA <= set(_thesis_list_of_figures())  # each one a figure of the thesis


def test_beyond_families_name_their_figures_and_datasets():
    for family, numbers in BEYOND_FAMILIES.items():
        module = _module(family)
        assert list(module.FIGURES) == numbers and all(n.startswith("beyond-") for n in numbers), family
        assert numbers[0] in module.__doc__ and all(f'"{k}"' in module.__doc__ for k in BEYOND_DATASETS[family])
        assert all(module.FIGURES[n]["title"] for n in numbers)  # the report's caption of a non-thesis figure


def test_hammond_figure_shows_both_cases_and_the_stability_boundary(beyond):
    """Panel (a): per case the Floquet curve is the dataset's max_real_part, Hill points lie on it, zero
    marked; panel (b): the least-stable frequency."""
    from rotorabs.figures import beyond_hammond as module

    ds = beyond["hammond"]
    with drawn(module, beyond, "beyond-hammond-stability") as fig:
        growth, frequency = fig.axes[:2]
        curves = [line for line in _lines(growth) if line.get_linestyle() == "-"]
        assert len(curves) == ds.sizes["case"]
        for line, case in zip(curves, ds["case"].values, strict=True):
            np.testing.assert_allclose(line.get_ydata(), ds["max_real_part"].sel(case=case).values)
        assert any(np.allclose(line.get_ydata(), 0.0) for line in growth.get_lines())  # the stability boundary
        assert len(_lines(frequency)) == ds.sizes["case"] and "rad/s" in frequency.get_ylabel()
        assert "Hammond" in fig.get_suptitle()


def test_articulated_figure_shows_each_mass_ratio_and_the_margin_map(beyond):
    from rotorabs.figures import beyond_articulated as module

    best = beyond["minimum_mass"]
    with drawn(module, beyond, "beyond-articulated-absorbers") as fig:
        curves = _lines(fig.axes[0])
        for mu in best["mass_ratio"].values:
            expected = best["best_max_real_part"].sel(mass_ratio=mu).values
            assert any(np.allclose(line.get_ydata(), expected) for line in curves), mu
        mesh = fig.axes[1].collections[0]
        np.testing.assert_allclose(np.sort(mesh.get_array().ravel()), np.sort(beyond["map"]["margin"].values.ravel()))


def test_design_and_failure_figures_show_their_datasets(beyond):
    from rotorabs.figures import beyond_design, beyond_failures

    with drawn(beyond_design, beyond, "beyond-design-front") as fig:
        optimum = beyond["design"].sel(design="s2_min_damping_stroke2")
        stars = [line for line in fig.axes[0].get_lines() if line.get_marker() == "*"]
        assert any(np.isclose(line.get_ydata()[0], 100 * float(optimum["min_damping_ratio"])) for line in stars)
    failures = beyond["failures"]
    with drawn(beyond_failures, beyond, "beyond-failures-stability") as fig:
        curves = _lines(fig.axes[0])
        band = failures["body_band_decay_rate"].isel(a=0, zeta_a=0, alpha_m=0)
        for failure in failures["failure"].values:
            assert any(np.allclose(line.get_ydata(), band.sel(failure=failure), equal_nan=True) for line in curves)
    with drawn(beyond_failures, beyond, "beyond-failures-spread") as fig:
        assert "P(unstable)" in fig.axes[0].get_ylabel()


def test_vibration_figure_shows_loads_and_damping_per_station(beyond):
    from rotorabs.figures import beyond_vibration as module

    ds = beyond["vibration"]
    with drawn(module, beyond, "beyond-vibration-tradeoff") as fig:
        loads, damping = fig.axes[:2]
        for a in ds["a"].values:
            assert any(np.allclose(line.get_ydata(), ds["hub_load_index"].sel(a=a)) for line in _lines(loads))
            assert any(np.allclose(line.get_ydata(), 100 * ds["lag_damping_ratio"].sel(a=a))
                       for line in _lines(damping))


def test_spinup_figure_shows_the_unstable_band_and_each_ramp(beyond):
    from rotorabs.figures import beyond_spinup as module

    ds = beyond["spinup"]
    with drawn(module, beyond, "beyond-spinup") as fig:
        stability, envelope = fig.axes[:2]
        assert any(np.allclose(line.get_ydata(), ds["max_real_part"].sel(case="absorbers"))
                   for line in _lines(stability))
        expected = 1e3 * ds["hub_envelope"].sel(case="absorbers", direction="spin_up", ramp_time=10.0).values
        assert any(np.allclose(line.get_ydata(), expected, equal_nan=True) for line in _lines(envelope))


def test_harvesting_figures_show_the_datasets(beyond):
    from rotorabs.figures import beyond_harvesting as module

    load = beyond["load"]
    with drawn(module, beyond, "beyond-harvesting-load") as fig:
        damping, power = fig.axes[:2]
        solid = [line for line in _lines(damping) if line.get_linestyle() == "-"]
        for line, kt in zip(solid, load["force_constant"].values, strict=True):
            np.testing.assert_allclose(line.get_ydata(), 100 * load["lag_damping_ratio"].sel(force_constant=kt))
        assert len(_lines(power)) == load.sizes["force_constant"] and "W" in power.get_ylabel()
    flight = beyond["flight"]
    with drawn(module, beyond, "beyond-harvesting-flight") as fig:
        assert len(fig.axes) == flight.sizes["zeta_a"]
        plotted = sorted(y for ax in fig.axes for line in _lines(ax) if line.get_marker() == "o"
                       for y in line.get_ydata())
        np.testing.assert_allclose(plotted, np.sort(flight["harvested_power"].values.ravel()))


def test_cases_and_views_follow_the_thesis_list_of_figures():
    listed = _thesis_list_of_figures()
    for family in ("s2_modal", "s2_amplitude", "s4_damping", "s4_amplitude", "s5_tip", "s5_absorber", "s5_root",
                   "s5_spanwise", "s5_hub"):
        for number, spec in _module(family).FIGURES.items():
            title = listed[number]
            if "title" in spec:  # chapter 5: the view named as the thesis names it
                assert spec["title"].split(" (")[0] == title.split(" (")[0].strip(), number
            if "HART" in title:
                assert spec["dataset"] == "hart1_sweep", number
            else:
                assert (spec["a"], spec["zeta_a"]) == _thesis_case(title), (number, title)


@pytest.mark.parametrize("family", list(FAMILIES))
def test_draw_refuses_a_figure_of_another_family(family):
    other = next(n for f, numbers in FAMILIES.items() if f != family for n in numbers)
    with pytest.raises(KeyError, match=re.escape(other)):
        _module(family).draw({}, other)


# ---------------------------------------------------------------- chapter 2
def test_s2_modal(chapter2):
    modal = chapter2["modal"]

    def check(fig, spec, number):
        ax_d, ax_f = fig.axes
        case = modal.sel(a=spec["a"], zeta_a=spec["zeta_a"])
        assert len(_lines(ax_d)) == len(_lines(ax_f)) == 2 * modal.sizes["alpha_m"]
        for line, (am, mode) in zip(_lines(ax_d), [(m, k) for m in AM2 for k in ("lag", "absorber")], strict=True):
            np.testing.assert_allclose(_y(line), _finite(case["damping_ratio"].sel(alpha_m=am, mode=mode)))
        np.testing.assert_allclose(_y(_lines(ax_f)[0]), _finite(case["frequency"].sel(alpha_m=AM2[0], mode="lag")))
        assert "(/rev)" in ax_f.get_ylabel() and "alpha_f" in ax_f.get_xlabel()
        assert f"$a$ = {spec['a']:g}" in _text(fig) and rf"$\zeta_a$ = {spec['zeta_a']:g}" in _text(fig)

    _each("s2_modal", chapter2, check)


def test_s2_frf(chapter2):
    frf = chapter2["frf"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        if number == "2-13":
            assert len(lines) == frf.sizes["alpha_m"]
            np.testing.assert_allclose(_y(lines[1]), frf["lag_amplitude"].sel(alpha_m=0.05))
        elif number == "2-14":
            np.testing.assert_allclose(_y(lines[0]), frf["absorber_amplitude"].sel(alpha_m=0.05))
        else:  # the 1/rev point: linear interpolation of the dataset at 1/rev
            case = frf.sel(alpha_m=0.05)
            expected = np.interp(1.0, case["frequency"], case["absorber_per_lag"])
            assert ax.get_lines()[1].get_ydata()[0] == pytest.approx(expected)
            assert "%R/deg" in ax.get_ylabel()
        assert ax.get_xlabel() == "Frequency (/rev)"
        assert r"$\alpha_m$ = 0.05" in ax.get_title()

    _each("s2_frf", chapter2, check)


def test_s2_amplitude_one_curve_as_the_ratio_is_independent_of_alpha_m(chapter2):
    amplitude = chapter2["amplitude"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        (line,) = _lines(ax)
        for am in AM2:
            np.testing.assert_allclose(_y(line), amplitude["absorber_per_lag"].sel(a=spec["a"], zeta_a=spec["zeta_a"],
                                                                                    alpha_m=am), rtol=1e-9)
        assert "(%R/deg)" in ax.get_ylabel()

    _each("s2_amplitude", chapter2, check)


# ---------------------------------------------------------------- chapter 3
def test_s3_ground_resonance(chapter3):
    sweep, baseline = chapter3["sweep"], chapter3["baseline"]
    modes = ["regressing_lag", "body_roll", "body_pitch"]

    def check(fig, spec, number):
        ax_f, ax_d = fig.axes
        assert "(Hz)" in ax_f.get_ylabel() and _unit(sweep, "frequency") == "Hz"
        assert "(1/s)" in ax_d.get_ylabel() and "(RPM)" in ax_d.get_xlabel()
        lines = _lines(ax_f)
        if number == "3-3":
            assert len(lines) == 3
            for line, mode in zip(lines, modes, strict=True):
                np.testing.assert_allclose(line.get_ydata(), baseline["frequency"].sel(mode=mode))
            return
        case = sweep.sel(a=spec["a"], zeta_a=spec["zeta_a"], alpha_m=spec["alpha_m"])
        assert len(lines) == 4 + 3  # four modes of the case, three baseline modes (black)
        np.testing.assert_allclose(lines[3].get_ydata(), case["frequency"].sel(mode="regressing_absorber"))
        np.testing.assert_allclose(_lines(ax_d)[0].get_ydata(), case["decay_rate"].sel(mode="regressing_lag"))
        assert all(line.get_color() == "k" for line in lines[4:])
        assert rf"$\alpha_m$ = {spec['alpha_m']:g}" in _text(fig) and f"$a$ = {spec['a']:g}" in _text(fig)

    _each("s3_ground_resonance", chapter3, check)


def test_s3_cases_in_thesis_order():
    """Zeta_a outer, then a, then alpha_m: Fig 3-8 is a = 0.5, zeta_a = 0.3, alpha_m = 0.03 (list of figures)."""
    figures = _module("s3_ground_resonance").FIGURES
    assert figures["3-8"] == {"kind": "case", "a": 0.5, "zeta_a": 0.3, "alpha_m": 0.03}
    assert figures["3-21"] == {"kind": "case", "a": 0.7, "zeta_a": 0.5, "alpha_m": 0.05}


# ---------------------------------------------------------------- chapter 4
def test_s4_damping(chapter4):
    ds = chapter4["comparison"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        assert len(lines) == 2 * ds.sizes["alpha_m"] * 2  # absorbers x mass ratios x modes
        case = ds.sel(a=spec["a"], zeta_a=spec["zeta_a"])
        radial_lag = case["damping_ratio"].sel(absorber="radial", mode="lag").isel(alpha_m=0)
        chordwise_absorber = case["damping_ratio"].sel(absorber="chordwise", mode="absorber").isel(alpha_m=-1)
        np.testing.assert_allclose(_y(lines[0]), _finite(radial_lag))
        np.testing.assert_allclose(_y(lines[-1]), _finite(chordwise_absorber))
        assert "alpha_f" in ax.get_xlabel() and "fraction of critical" in ax.get_ylabel()
        assert f"$a$ = {spec['a']:g}" in ax.get_title()

    _each("s4_damping", chapter4, check)


def test_s4_amplitude(chapter4):
    ds = chapter4["comparison"]

    def check(fig, spec, number):
        ax_a, ax_b, twin = fig.axes  # (a), (b) and the chord axis of (b)
        case = ds.sel(a=spec["a"], zeta_a=spec["zeta_a"]).isel(alpha_m=-1)
        radial, chordwise = _lines(ax_a)
        np.testing.assert_allclose(radial.get_ydata(), case["absorber_per_lag"].sel(absorber="radial"))
        np.testing.assert_allclose(chordwise.get_ydata(), case["absorber_per_lag"].sel(absorber="chordwise"))
        np.testing.assert_allclose(_lines(twin)[0].get_ydata(), case["chordwise_per_lag_chord"])
        assert "%R" in ax_a.get_ylabel() and "%c" in twin.get_ylabel()

    _each("s4_amplitude", chapter4, check)


# ---------------------------------------------------------------- chapter 5 and appendix D
def test_s5_modes(chapter5):
    shapes = chapter5["fig_5_5"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        assert len(lines) == shapes.sizes["blade"] == len(ax.get_legend().get_texts())
        for line, blade in zip(lines, shapes["blade"].values, strict=True):
            np.testing.assert_allclose(line.get_ydata(), shapes["lag_shape"].sel(blade=blade))
        assert "r/R" in ax.get_xlabel() and "lag deflection" in ax.get_ylabel().lower()

    _each("s5_modes", chapter5, check)


def _case5(chapter5, spec):
    ds = chapter5[spec["dataset"]]
    return ds.sel(a=ds["a"].values[0], zeta_a=ds["zeta_a"].values[0])


def _titled(fig, spec):
    text = _text(fig)
    assert ("HART I" in text) if spec["dataset"] == "hart1_sweep" else (
        f"a = {spec['a']}, zeta_a = {spec['zeta_a']}" in text)


def test_s5_tip(chapter5):
    def check(fig, spec, number):
        (ax,) = fig.axes
        case = _case5(chapter5, spec)
        lines = _lines(ax)
        assert len(lines) == 2 * case.sizes["alpha_m"]  # flap and lag, baseline and each alpha_m
        for k, m in enumerate(case["alpha_m"].values):
            np.testing.assert_allclose(_open(lines[2 * k].get_ydata()), 100 * case["tip_flap"].sel(alpha_m=m))
            np.testing.assert_allclose(_open(lines[2 * k + 1].get_ydata()), 100 * case["tip_lag"].sel(alpha_m=m))
        assert lines[0].get_xdata()[-1] == 360.0 and lines[0].get_ydata()[-1] == lines[0].get_ydata()[0]
        assert lines[0].get_color() == "k" and "(%R)" in ax.get_ylabel() and "(deg)" in ax.get_xlabel()
        _titled(fig, spec)

    _each("s5_tip", chapter5, check)


def test_s5_absorber(chapter5):
    def check(fig, spec, number):
        (ax,) = fig.axes
        case = _case5(chapter5, spec)
        lines = _lines(ax)
        masses = [m for m in case["alpha_m"].values if m > 0]
        assert len(lines) == len(masses)  # no baseline: it has no absorber
        for line, m in zip(lines, masses, strict=True):
            c = case.sel(alpha_m=m)
            np.testing.assert_allclose(_open(line.get_ydata()),
                                       100 * (c["absorber_displacement"] + c["absorber_static_offset"]))
        assert "(%R)" in ax.get_ylabel()
        _titled(fig, spec)

    _each("s5_absorber", chapter5, check)


def test_s5_root(chapter5):
    quantities = set()

    def check(fig, spec, number):
        (ax,) = fig.axes
        case = _case5(chapter5, spec)
        name = f"root_{spec['quantity']}"
        lines = _lines(ax)
        assert len(lines) == case.sizes["alpha_m"]
        for line, m in zip(lines, case["alpha_m"].values, strict=True):
            np.testing.assert_allclose(_open(line.get_ydata()), case[name].sel(alpha_m=m))
        assert ax.get_ylabel().endswith(f"({_unit(case, name)})")
        quantities.add(spec["quantity"])
        _titled(fig, spec)

    _each("s5_root", chapter5, check)
    assert quantities == {"drag_shear", "lag_moment", "vertical_shear", "flap_moment", "radial_shear"}


def test_s5_spanwise(chapter5):
    def check(fig, spec, number):
        case = _case5(chapter5, spec)
        q = spec["quantity"]
        assert len(fig.axes) == 4
        for ax, azimuth in zip(fig.axes, (45.0, 135.0, 225.0, 315.0), strict=True):
            cut = case.sel(psi=azimuth, method="nearest")
            assert ax.get_title() == f"psi = {float(cut['psi']):g} deg"
            lines = _lines(ax)
            assert len(lines) == case.sizes["alpha_m"]
            np.testing.assert_allclose(lines[-1].get_ydata(), cut[q].isel(alpha_m=-1))
            assert ax.get_ylabel().endswith(f"({_unit(case, q)})")
        _titled(fig, spec)

    _each("s5_spanwise", chapter5, check)


def test_s5_hub(chapter5):
    def check(fig, spec, number):
        (ax,) = fig.axes
        case = _case5(chapter5, spec)
        bars = [p for p in ax.patches if isinstance(p, Rectangle)]
        forces = case["hub_forces"].sel(harmonic=spec["quantity"]).transpose("alpha_m", "force").values
        moments = case["hub_moments"].sel(harmonic=spec["quantity"]).transpose("alpha_m", "moment").values
        loads = np.hstack([forces, moments])  # Fx Fy Fz (lbf) then Mx My Mz (ft lbf), per alpha_m
        assert len(bars) == loads.size
        np.testing.assert_allclose([b.get_height() for b in bars], loads.ravel())
        assert [t.get_text() for t in ax.get_xticklabels()] == [*case["force"].values, *case["moment"].values]
        assert "lbf" in ax.get_ylabel() and ("Steady" in ax.get_ylabel()) == (spec["quantity"] == 0)
        _titled(fig, spec)

    _each("s5_hub", chapter5, check)


def test_sd_frf(chapter5):
    wb = chapter5["waterbed"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        assert len(lines) == 4  # baseline and absorber, tip lag and tip flap
        keep = wb["frequency"].values <= spec["fmax"]
        np.testing.assert_allclose(lines[0].get_ydata(),
                                   wb["frf_magnitude"].sel(alpha_m=0.0, output="lag", input="lag").values[keep])
        np.testing.assert_allclose(lines[3].get_ydata(),
                                   wb["frf_magnitude"].sel(alpha_m=0.05, output="flap", input="flap").values[keep])
        assert ax.get_yscale() == "log" and ax.get_xlim()[1] == spec["fmax"]
        marks = [line.get_xdata()[0] for line in ax.get_lines() if line not in lines]
        expected = [float(wb["natural_frequency"].sel(alpha_m=0.0, mode=m)) for m in ("lag1", "flap1")]
        assert marks == (expected if number == "D-2" else [])

    _each("sd_frf", chapter5, check)


# ---------------------------------------------------------------- appendix E
def test_se_comparison(appendix_e):
    ds = appendix_e["comparison"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        expected = [("rigid", "tip_response"), ("rigid", "absorber_response"), ("elastic", "tip_response"),
                    ("elastic", "absorber_response")]
        for line, (model, var) in zip(lines, expected, strict=True):
            np.testing.assert_allclose(line.get_ydata(), ds[var].sel(model=model))
        assert ax.get_ylabel() == f"Response ({_unit(ds, 'tip_response')})"
        assert ax.get_title().startswith("Fig E-3: ")

    _each("se_comparison", appendix_e, check)


def test_se_response(appendix_e):
    ds = appendix_e["response"]
    n_config = ds.sizes["configuration"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        lines = _lines(ax)
        kind = spec["kind"]
        if kind == "mode_shapes":
            assert len(lines) == n_config * ds.sizes["mode"]
            np.testing.assert_allclose(lines[0].get_ydata(),
                                       ds["mode_shape"].sel(configuration="without_absorber").isel(mode=0))
        elif kind in ("tip", "tip_absorber"):
            assert _unit(ds, "tip_response") == "m" and "(cm)" in ax.get_ylabel()
            np.testing.assert_allclose(lines[-1].get_ydata(), 100 * ds[
                "tip_response" if kind == "tip" else "absorber_response"].sel(configuration="with_absorber"))
        elif kind == "root":
            assert len(lines) == n_config * ds.sizes["load_method"]
            np.testing.assert_allclose(lines[0].get_ydata(), ds[spec["variable"]].sel(
                configuration="without_absorber", load_method="force_summation"))
        elif kind == "azimuth":
            assert len(lines) == n_config
            np.testing.assert_allclose(lines[1].get_ydata(), ds[spec["variable"]].sel(configuration="with_absorber"))
        else:
            assert len(lines) == n_config * ds.sizes["psi_cut"]
            np.testing.assert_allclose(lines[-1].get_ydata(),
                                       ds[spec["variable"]].sel(configuration="with_absorber").isel(psi_cut=-1))
        assert ax.get_title() == f"Fig {number}: {spec['title']}"

    _each("se_response", appendix_e, check)


# ---------------------------------------------------------------- chapters 6 and 7
def test_s6_nonlinear_spring(chapters67):
    ds = chapters67["nonlinear_spring"]

    def check(fig, spec, number):
        (ax,) = fig.axes
        first = _lines(ax)[0]
        if number == "6-3":
            np.testing.assert_allclose(first.get_ydata(), ds["spring_force"])
            assert f"({_unit(ds, 'spring_force')})" in ax.get_ylabel()
        elif number == "6-4":
            np.testing.assert_allclose(first.get_ydata(), ds["lag"].sel(case="piecewise"))
            legend = " ".join(t.get_text() for t in ax.get_legend().get_texts())
            for case in ds["case"].values:
                assert f"{100 * float(ds['log_decrement_damping'].sel(case=case)):.1f} %" in legend
        else:
            assert _unit(ds, "absorber") == "ft" and "(in)" in ax.get_ylabel()
            np.testing.assert_allclose(first.get_ydata(), 12 * ds["absorber"].sel(case="piecewise"))

    _each("s6_nonlinear_spring", chapters67, check)


def test_s6_euler_spring(chapters67):
    ds = chapters67["euler_spring"]

    def check(fig, spec, number):
        if number == "6-7":
            (ax,) = fig.axes
            lines = _lines(ax)
            assert len(lines) == 2 * ds.sizes["curve_rpm_fraction"]  # spring force and centrifugal load per RPM
            np.testing.assert_allclose(lines[-2].get_ydata(), ds["spring_force"].isel(curve_rpm_fraction=-1))
            assert "(lbf)" in ax.get_ylabel() and "(ft)" in ax.get_xlabel()
        else:
            ax_d, ax_f = fig.axes
            lines = _lines(ax_d)
            assert len(lines) == ds.sizes["design"]
            np.testing.assert_allclose(_y(lines[0]), 100 * _finite(ds["damping_ratio"].isel(design=0).sel(mode="lag")))
            assert "(%)" in ax_d.get_ylabel()

    _each("s6_euler_spring", chapters67, check)


def test_s6_fluid_elastic(chapters67):
    ds = chapters67["fluid_elastic"]

    def check(fig, spec, number):
        panels = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
        assert [ax.get_title() for ax in panels] == [f"a = {a:g}" for a in ds["a"].values]
        for ax in panels:
            assert [c.filled for c in ax.get_children() if isinstance(c, QuadContourSet)] == [True, False, False]
            assert ax.get_xlabel() == "Tuning-port area ratio G" and ax.get_yscale() == "log"
        assert fig.axes[-1].get_ylabel() == "Lag-mode damping (%)"
        assert spec["spring"] in fig.get_suptitle()

    _each("s6_fluid_elastic", chapters67, check)


def test_s7_energy(chapters67):
    energy, power = chapters67["energy"], chapters67["power_map"]

    def check(fig, spec, number):
        if number == "7-energy-cycle":
            (ax,) = fig.axes
            (line,) = _lines(ax)
            np.testing.assert_allclose(line.get_xdata(), 12 * energy["absorber"])
            np.testing.assert_allclose(line.get_ydata(), energy["damper_force"])
            assert "(in)" in ax.get_xlabel() and f"({_unit(energy, 'damper_force')})" in ax.get_ylabel()
        else:
            assert len(fig.axes) == power.sizes["zeta_a"]
            for ax, z in zip(fig.axes, power["zeta_a"].values, strict=True):
                lines = _lines(ax)
                assert len(lines) == power.sizes["a"] * power.sizes["alpha_m"]
                np.testing.assert_allclose(lines[-1].get_ydata(), power["power"].sel(zeta_a=z).isel(a=-1, alpha_m=-1))
            assert f"({_unit(power, 'power')})" in fig.axes[0].get_ylabel()

    _each("s7_energy", chapters67, check)


# ---------------------------------------------------------------- saving
def test_save_figure_formats_and_identical_bytes(chapter2, tmp_path):
    style.release_figures()
    plt.close("all")
    draw = _module("s2_frf").draw
    first = save_figure(draw(chapter2, "2-15"), tmp_path / "a" / "fig_2-15")
    assert first == [tmp_path / "a" / "fig_2-15.png", tmp_path / "a" / "fig_2-15.pdf"]
    assert first[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and first[1].read_bytes()[:5] == b"%PDF-"
    second = save_figure(draw(chapter2, "2-15"), tmp_path / "b" / "fig_2-15.png", formats=("pdf", "png"))
    assert [p.name for p in second] == ["fig_2-15.pdf", "fig_2-15.png"]
    for p in first:
        assert p.read_bytes() == (tmp_path / "b" / p.name).read_bytes(), p.name
    assert len(plt.get_fignums()) == 1  # the family's figure of this layout, kept open for the next one
    style.release_figures()
    assert not plt.get_fignums()
    save_figure(plt.figure(figsize=(2.0, 2.0)), tmp_path / "e" / "plain", formats=("png",))
    assert not plt.get_fignums()  # a figure not from style.subplots is closed once saved
    assert not [p for p in tmp_path.rglob("*") if ".part" in p.name]  # atomic: no temporary left
    (only,) = save_figure(draw(chapter2, "2-13"), tmp_path / "c" / "fig_2-13", formats=("png",), dpi=50)
    from PIL import Image
    assert Image.open(only).size == (300, 200)  # 6 x 4 in at 50 dpi
    with pytest.raises(ValueError, match="svg"):
        save_figure(plt.figure(), tmp_path / "d", formats=("svg",))
    plt.close("all")


# ---------------------------------------------------------------- layout
FIXTURE_OF = {"s2": "chapter2", "s3": "chapter3", "s4": "chapter4", "s5": "chapter5", "sd": "chapter5",
              "se": "appendix_e", "s6": "chapters67", "s7": "chapters67", "be": "beyond"}


def _drawn_boxes(ax, renderer):
    """Display-space boxes of what ``ax`` draws outside its data: each axis' tick labels, label and
    offset text (as matplotlib draws them: ticks inside the view only), its titles, its legend."""
    boxes = [axis.get_tightbbox(renderer) for axis in (ax.xaxis, ax.yaxis)]
    boxes += [t.get_window_extent(renderer) for t in (ax.title, ax._left_title, ax._right_title) if t.get_text()]
    if ax.get_legend() is not None:
        boxes.append(ax.get_legend().get_window_extent(renderer))
    return [b for b in boxes if b is not None and b.width > 0]


@pytest.mark.parametrize("family", sorted({**FAMILIES, **BEYOND_FAMILIES}))
def test_layout_keeps_every_text_inside_the_figure_and_off_other_axes(family, request):
    """The estimated layout (style.layout, no text measured) checked with the measured extents: every
    title, label, tick label and legend entry lies inside the canvas, and no text of one axes (or the
    suptitle) overlaps the frame of another axes or that axes' texts."""
    datasets = request.getfixturevalue(FIXTURE_OF[family[:2]])
    module = _module(family)
    for number in list(module.FIGURES)[:2]:
        with drawn(module, datasets, number) as fig:
            renderer = fig.canvas.get_renderer()
            fig.canvas.draw()
            canvas = fig.bbox
            frames = {}  # frame bounds -> the axes drawn in it (an axes and its twinx share one)
            for ax in fig.axes:
                if ax.get_label() != "<colorbar>":
                    frames.setdefault(ax.bbox.bounds, []).append(ax)
            boxes = {bounds: [b for ax in group for b in _drawn_boxes(ax, renderer)]
                     for bounds, group in frames.items()}
            if fig.get_suptitle():
                boxes["suptitle"] = [fig._suptitle.get_window_extent(renderer)]
            for key, own in boxes.items():
                for box in own:
                    assert (box.x0 >= canvas.x0 - 1 and box.x1 <= canvas.x1 + 1 and box.y0 >= canvas.y0 - 1
                            and box.y1 <= canvas.y1 + 1), f"{number}: text outside the canvas at {box.bounds}"
                    for other, group in frames.items():
                        if other != key:
                            assert not box.overlaps(group[0].bbox), f"{number}: a text overlaps another frame"
                            assert not any(box.overlaps(b) for b in boxes[other]), f"{number}: texts overlap"


def test_a_figure_job_reports_progress_on_the_console_and_logs_with_timestamps(chapter2, tmp_path, capfd):
    import logging
    import re as regex

    from rotorabs.datasets import write_netcdf
    from rotorabs.figures.jobs import make_figures
    from rotorabs.jobs import start_log

    write_netcdf(chapter2["frf"], tmp_path / "frf.nc")
    start_log(tmp_path / "logs" / "figures_s2_frf.log")
    try:
        make_figures("rotorabs.figures.s2_frf", ["2-13", "2-14", "2-15"], {"frf": str(tmp_path / "frf.nc")},
                     tmp_path / "out", formats=("png",))
        logging.getLogger("fontTools.subset").info("noise")  # third-party chatter stays out
    finally:
        logging.shutdown()
    console = capfd.readouterr().err
    assert "[figures_s2_frf] figure 3/3 (2-15)," in console and "s left" in console
    log = (tmp_path / "logs" / "figures_s2_frf.log").read_text()
    assert regex.search(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d INFO rotorabs.progress: figure 1/3 \(2-13\)", log, regex.M)
    assert "noise" not in log and sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "fig_2-13.png", "fig_2-14.png", "fig_2-15.png"]
