"""Beyond the thesis: the absorber tuned between the lag frequency and 1/rev for vibration reduction
(thesis Section 7.2.2).

The thesis tunes the absorber to the baseline lag frequency (``alpha_f = 1``) throughout and
suggests (Section 7.2.2) tuning it closer to the rotor frequency ``Omega`` to reduce the vibratory
hub loads while keeping enough lag damping. Here, with the S5 aeroelastic model of the
BO-105-type elastic blade (:mod:`rotorabs.studies.s5_response`: harmonic balance at the controls
and orientation of the baseline propulsive trim, mu = 0.35, force summation, hub loads of the
four-bladed rotor):

* :func:`vibration_sweep`: over the tuning ``alpha_f`` (default :func:`tuning_grid`, ``1`` to
  ``1 / nu_lag``, i.e. the absorber's rotating frequency from the lag frequency to 1/rev) and the
  station ``a``, at one ``zeta_a`` and ``alpha_m`` (default 0.3 and 0.05): the steady and 4/rev hub
  forces (lbf) and moments (ft lbf), the scalar 4/rev hub load index (:func:`hub_load_index`,
  lbf), each case's in-vacuo lag damping ratio (:func:`rotorabs.studies.s5_modes.lag_damping` at
  that ``alpha_f``), the baseline blade without absorber, and the trade-off front
  (:func:`pareto_front`: the cases no other case beats in both damping and load index).
* :func:`findings`: the plain answer, with the load changes against the tuned absorber
  (``alpha_f = 1`` at the same station) and against the baseline, and the damping left.

The absorber's tuning enters only through its dynamic spring and damper (``omega_a = alpha_f
nu_lag``, ``c_a = 2 zeta_a m_a omega_a``, :func:`rotorabs.models.blade.absorber.tuned`); the static
offset (2.5 % R), the blade mass scaling ``1 - alpha_m`` and the held baseline controls are those
of S5 (thesis Section 5.8.1). The lag damping is that of the blade structure with the absorber
(no aerodynamics), the quantity of thesis Table 5-3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import failures
from rotorabs.claims import significant
from rotorabs.datasets import finalize, variable
from rotorabs.models.blade import absorber, modes
from rotorabs.studies import s5_modes
from rotorabs.studies import s5_response as s5
from rotorabs.studies.s5_modes import STATIC_OFFSET

__all__ = ["FlightCase", "flight_case", "absorber_stroke", "STATIONS", "ZETA_A", "ALPHA_M", "N_ALPHA_F",
           "REQUIRED_DAMPING", "tuning_grid", "hub_load_index", "pareto_front", "vibration_sweep", "findings"]

STATIONS = (0.3, 0.5, 0.7)
"""Default absorber stations a / R (the S5 grid)."""
ZETA_A = 0.3
"""Default absorber damping ratio."""
ALPHA_M = 0.05
"""Default absorber mass ratio (absorber mass / blade mass)."""
N_ALPHA_F = 7
"""Default number of tuning values from 1 to 1 / nu_lag."""
REQUIRED_DAMPING = 0.03
"""Lag damping ratio taken as "enough" (fraction of critical; assumption): the lower end of the 3-5 %
critical of fluid-elastic lag dampers the thesis cites (Section 6, refs [41-44])."""
FOOT = 0.3048
"""m per ft."""


def tuning_grid(nu_lag, n=N_ALPHA_F):
    """``n`` tuning ratios ``alpha_f`` from 1 (the baseline lag frequency ``nu_lag``, /rev) to
    ``1 / nu_lag`` (absorber tuned to 1/rev), equally spaced (nondimensional)."""
    return np.linspace(1.0, 1.0 / float(nu_lag), int(n))


def hub_load_index(forces, moments, radius):
    """4/rev hub load index, lbf: ``sqrt(Fx^2 + Fy^2 + Fz^2 + (Mx^2 + My^2 + Mz^2) / R^2)``.

    ``forces`` (lbf) and ``moments`` (ft lbf) are the 4/rev amplitudes over a last dimension of
    three components; ``radius`` in ft (the moments become equivalent forces at the blade tip,
    so every component of the force and moment vectors weighs the same)."""
    f = np.asarray(forces, dtype=float)
    m = np.asarray(moments, dtype=float) / float(radius)
    return np.sqrt(np.sum(f**2, axis=-1) + np.sum(m**2, axis=-1))


def pareto_front(damping, load):
    """Non-dominated cases of the trade-off (more damping, less load): boolean mask of the shape of
    ``damping`` and ``load``; a case is off the front when another case has at least its damping
    and at most its load, and is better in one of them."""
    d = np.asarray(damping, dtype=float).ravel()
    q = np.asarray(load, dtype=float).ravel()
    better_eq = (d[None, :] >= d[:, None]) & (q[None, :] <= q[:, None])
    strict = (d[None, :] > d[:, None]) | (q[None, :] < q[:, None])
    return ~np.any(better_eq & strict, axis=1).reshape(np.shape(damping))


@dataclass(frozen=True)
class FlightCase:
    """The S5 rotor at its baseline trim (controls and flight state held for every absorber, as in S5).

    ``setup``: :class:`rotorabs.studies.s5_response.RotorSetup`; ``controls`` and ``flight`` from the trim
    dataset (:func:`rotorabs.studies.s5_response.trim_state`); ``psi``: azimuths (rad) of the response and
    loads; ``r``: the blade root station (/R), where the hub loads are summed; ``radius``: R in ft (the
    moment weight of :func:`hub_load_index`); ``n_harmonics``: harmonics of the harmonic balance.
    """

    setup: s5.RotorSetup
    controls: object
    flight: object
    psi: np.ndarray
    r: np.ndarray
    radius: float
    n_harmonics: int

    def response(self, a=None, zeta_a=None, alpha_m=0.0, alpha_f=1.0) -> dict:
        """Aeroelastic response and hub loads (:func:`rotorabs.studies.s5_response.response_case`) of the blade
        with the absorber at ``a`` (/R), ``zeta_a``, ``alpha_m`` (absorber / blade mass) and ``alpha_f``
        (absorber rotating frequency / ``nu_lag``); the baseline blade for ``alpha_m = 0``. One
        harmonic-balance solve (about 10 ms)."""
        setup, d = self.setup, self.setup.data
        if alpha_m:
            system = absorber.blade_with_absorber(d.section, setup.n_elements, a, zeta_a, alpha_m, alpha_f,
                                                  setup.nu_lag, static_offset=STATIC_OFFSET, collective=d.collective,
                                                  precone=d.precone)
            rot = setup.build(system, alpha_m)
        else:
            rot = setup.baseline
        return s5.response_case(setup, rot, self.controls, self.flight, self.n_harmonics, self.psi, self.r)

    def hub_load_index(self, out) -> float:
        """:func:`hub_load_index` (lbf) of a :meth:`response`."""
        return float(hub_load_index(out["hub"][1, :3], out["hub"][1, 3:], self.radius))


def absorber_stroke(out) -> float:
    """Largest excursion ``max |x| / R`` of the absorber about its static offset over the azimuths of a
    :meth:`FlightCase.response` (the travel the device needs on either side; nondimensional)."""
    return float(np.abs(out["absorber"]).max())


def flight_case(trim, rotor="bo105", n_elements=6, n_modes=8, n_harmonics=5, n_psi=72) -> FlightCase:
    """:class:`FlightCase` of ``rotor`` at the baseline trim of ``trim`` (a
    :func:`rotorabs.studies.s5_response.bo105_baseline_trim` dataset), ``n_psi`` azimuths (a multiple of the
    number of blades)."""
    setup = s5.RotorSetup(rotor, n_elements, n_modes)
    if n_psi % setup.params.n_blades:
        raise ValueError("n_psi must be a multiple of the number of blades")
    controls, alpha_s, mu_inf, induced = s5.trim_state(trim)
    d = setup.data
    return FlightCase(setup, controls, setup.baseline.flight(mu_inf, alpha_s, induced),
                      2.0 * np.pi * np.arange(n_psi) / n_psi, np.array([float(d.section.x[0])]),
                      d.radius if setup.rotor.parameters["radius"].units == "ft" else d.radius / FOOT, int(n_harmonics))


def vibration_sweep(alpha_f=None, a=STATIONS, zeta_a=ZETA_A, alpha_m=ALPHA_M, *, trim, n_alpha_f=N_ALPHA_F,
                    n_elements=6, n_modes=8, n_harmonics=5, n_psi=72, rotor="bo105"):
    """Hub loads and lag damping of the BO-105-type blade with the absorber over ``alpha_f x a``.

    ``trim``: a :func:`rotorabs.studies.s5_response.bo105_baseline_trim` dataset (controls and
    flight state held for every case, as S5). ``alpha_f`` (nondimensional, default
    :func:`tuning_grid` with ``n_alpha_f`` values), ``a`` (/R), scalar ``zeta_a`` and
    ``alpha_m > 0``; the rest as :func:`rotorabs.studies.s5_response.bo105_absorber_sweep`.

    Variables: ``hub_forces`` (lbf) over ``(alpha_f, a, harmonic, force)``, ``hub_moments``
    (ft lbf) over ``(alpha_f, a, harmonic, moment)`` (``harmonic`` 0: steady, 4: 4/rev amplitude),
    ``hub_load_index`` (lbf, :func:`hub_load_index`), ``absorber_stroke`` (/R, :func:`absorber_stroke`),
    ``lag_damping_ratio``, ``lag_frequency``,
    ``absorber_frequency`` (/rev), ``on_front`` (1 on the trade-off front) over ``(alpha_f, a)``;
    the baseline blade's ``baseline_hub_forces``, ``baseline_hub_moments``,
    ``baseline_hub_load_index``, ``baseline_lag_damping_ratio``; ``nu_lag`` (/rev), ``radius`` (ft).
    About 20 ms per case with its lag-damping analysis (21 cases: 0.5 s).
    """
    zeta_a, alpha_m = float(zeta_a), float(alpha_m)
    if not alpha_m > 0.0:
        raise ValueError("alpha_m must be positive (the baseline blade is in the dataset already)")
    case = flight_case(trim, rotor, n_elements, n_modes, n_harmonics, n_psi)
    setup = case.setup
    af = tuning_grid(setup.nu_lag, n_alpha_f) if alpha_f is None else np.atleast_1d(np.asarray(alpha_f, float))
    a_ = np.atleast_1d(np.asarray(a, dtype=float))
    nb = setup.params.n_blades
    radius = case.radius

    base = case.response()["hub"]  # (2, 6)
    hub = np.empty((len(af), len(a_), 2, 6))
    residual, stroke = np.empty((len(af), len(a_))), np.empty((len(af), len(a_)))
    shape = (len(af), len(a_))
    damping, f_lag, f_abs = np.empty(shape), np.empty(shape), np.empty(shape)
    for i, fi in enumerate(af):
        md, _ = s5_modes.lag_damping(setup.rotor, a_, zeta_a, alpha_m, fi, n_elements)
        damping[i] = md["lag_damping_ratio"].values[:, 0, 0]
        f_lag[i] = md["lag_frequency"].values[:, 0, 0]
        f_abs[i] = md["absorber_frequency"].values[:, 0, 0]
        for j, aj in enumerate(a_):
            with failures.case("vibration sweep", alpha_f=fi, a=aj, zeta_a=zeta_a, alpha_m=alpha_m):
                out = case.response(aj, zeta_a, alpha_m, fi)
            hub[i, j] = out["hub"]  # steady and 4/rev amplitudes, lbf and ft lbf
            residual[i, j] = out["hb_residual"]
            stroke[i, j] = absorber_stroke(out)
    index = hub_load_index(hub[:, :, 1, :3], hub[:, :, 1, 3:], radius)
    base_index = hub_load_index(base[1, :3], base[1, 3:], radius)
    base_damping = float(modes.analyse(setup.system(0.0)).take("lag")[1][0])
    D = ("alpha_f", "a")
    what = f"zeta_a = {zeta_a:g}, alpha_m = {alpha_m:g}"
    data = {
        "hub_forces": variable(hub[..., :3], D + ("harmonic", "force"), "lbf",
                               f"hub forces with the absorber ({what}): steady value and N_b/rev amplitude"),
        "hub_moments": variable(hub[..., 3:], D + ("harmonic", "moment"), "ft lbf",
                                f"hub moments with the absorber ({what}): steady value and N_b/rev amplitude"),
        "hub_load_index": variable(index, D, "lbf", "N_b/rev hub load index sqrt(|F|^2 + |M|^2 / R^2)"),
        "absorber_stroke": variable(stroke, D, "1", "largest absorber excursion |x| / R about its static offset "
                                    "over a revolution"),
        "lag_damping_ratio": variable(damping, D, "1", "lag mode damping ratio with the absorber (in vacuo)"),
        "lag_frequency": variable(f_lag, D, "1", "lag mode frequency with the absorber, per rev"),
        "absorber_frequency": variable(f_abs, D, "1", "absorber mode frequency, per rev"),
        "on_front": variable(pareto_front(damping, index).astype(np.int8), D, "1",
                             "1: on the trade-off front of lag damping vs hub load index"),
        "harmonic_balance_residual": variable(residual, D, "1", "max-norm of the projected harmonic balance residual"),
        "baseline_hub_forces": variable(base[:, :3], ("harmonic", "force"), "lbf",
                                        "hub forces, baseline blade without absorber"),
        "baseline_hub_moments": variable(base[:, 3:], ("harmonic", "moment"), "ft lbf",
                                         "hub moments, baseline blade without absorber"),
        "baseline_hub_load_index": variable(base_index, (), "lbf", "N_b/rev hub load index, baseline blade"),
        "baseline_lag_damping_ratio": variable(base_damping, (), "1", "lag mode damping ratio, baseline blade"),
        "nu_lag": variable(setup.nu_lag, (), "1", "baseline first rotating lag frequency (alpha_f = 1), per rev"),
        "zeta_a": variable(zeta_a, (), "1", "absorber damping ratio"),
        "alpha_m": variable(alpha_m, (), "1", "absorber mass / blade mass"),
        "radius": variable(radius, (), "ft", "rotor radius R (moment weight of the hub load index)"),
    }
    ds = xr.Dataset(data, coords={
        "alpha_f": variable(af, "alpha_f", "1", "absorber tuning omega_a / omega_L1 (1: baseline lag frequency)"),
        "a": variable(a_, "a", "1", "absorber radial position a / R"),
        "harmonic": variable([0, nb], "harmonic", "1", "harmonic number of the hub loads (per rev)"),
        "force": variable(np.array(s5.COMPONENTS[:3]), "force", "1",
                          "hub force component (X aft, Y advancing side, Z up)"),
        "moment": variable(np.array(s5.COMPONENTS[3:]), "moment", "1",
                           "hub moment component (about X aft, Y advancing side, Z up)")})
    cfg = {"alpha_f": af.tolist(), "a": a_.tolist(), "zeta_a": zeta_a, "alpha_m": alpha_m, "n_elements": n_elements,
           "n_modes": n_modes, "n_harmonics": n_harmonics, "n_psi": n_psi, "rotor": setup.name,
           "trim": [value for _, value, _, _ in s5.trim_values(trim)]}
    return finalize(ds, title="Beyond the thesis: absorber tuning for 4/rev hub load reduction vs lag damping "
                              "(Section 7.2.2)", study="beyond", config=cfg, references=s5.REFERENCES)


def _row(fid, quantity, value, unit, note=""):
    return {"id": f"vibration.{fid}", "quantity": quantity, "value": significant(float(value)), "unit": unit,
            "note": note}


def _pct(new, ref):
    return 100.0 * (float(new) / float(ref) - 1.0)


def findings(ds: xr.Dataset, required_damping=REQUIRED_DAMPING) -> pd.DataFrame:
    """Report statements of a :func:`vibration_sweep` dataset, columns ``id, quantity, value, unit, note``.

    The baseline and tuned-absorber (``alpha_f = 1``, must be in the grid) load index and damping;
    for each station the retuning's effect; the lowest load index among the cases with lag damping
    ratio at least ``required_damping`` (fraction; default :data:`REQUIRED_DAMPING`), its change
    against the tuned absorber at its station and against the baseline, the damping left; the
    front; and the plain answer.
    """
    J, z = ds["hub_load_index"], ds["lag_damping_ratio"]
    J0 = float(ds["baseline_hub_load_index"])
    tuned = dict(alpha_f=1.0)
    if not np.isclose(ds["alpha_f"].values, 1.0).any():
        raise ValueError("findings need alpha_f = 1 (the tuned absorber) in the grid")
    Jt, zt = J.sel(tuned, method="nearest"), z.sel(tuned, method="nearest")
    case = f"zeta_a={float(ds['zeta_a']):g}, alpha_m={float(ds['alpha_m']):g}"
    af_max = float(ds["alpha_f"].max())
    rows = [_row("baseline.load_index", "4/rev hub load index, baseline blade", J0, "lbf",
                 "sqrt(Fx^2+Fy^2+Fz^2+(Mx^2+My^2+Mz^2)/R^2) of the 4/rev amplitudes"),
            _row("nu_lag", "baseline lag frequency (alpha_f = 1)", ds["nu_lag"], "1",
                 f"alpha_f up to {af_max:.3f} (1/nu_lag: absorber tuned to 1/rev)")]
    for aj in ds["a"].values:
        Ja, za = J.sel(a=aj), z.sel(a=aj)
        rows.append(_row(f"a={aj:g}.tuned.load_change", f"a={aj:g}, alpha_f=1: load index vs baseline",
                         _pct(Jt.sel(a=aj), J0), "%",
                         f"{case}; lag damping {100 * float(zt.sel(a=aj)):.1f} % critical"))
        best = int(np.argmin(Ja.values))
        rows.append(_row(f"a={aj:g}.retuned.load_change",
                         f"a={aj:g}: largest load index change by retuning, vs alpha_f=1",
                         _pct(Ja[best], Jt.sel(a=aj)), "%",
                         f"at alpha_f={float(ds['alpha_f'][best]):.3f}, lag damping {100 * float(za[best]):.1f} % "
                         f"critical (tuned: {100 * float(zt.sel(a=aj)):.1f} %)"))
        rows.append(_row(f"a={aj:g}.one_per_rev.damping", f"a={aj:g}, alpha_f={af_max:.3f}: lag damping ratio",
                         za.isel(alpha_f=-1), "1", f"{_pct(za.isel(alpha_f=-1), zt.sel(a=aj)):.0f} % vs alpha_f=1"))
    ok = z >= required_damping
    if bool(ok.any()):
        Jok = J.where(ok)
        i, j = np.unravel_index(int(np.nanargmin(Jok.values)), Jok.shape)
        sel = {"alpha_f": i, "a": j}
        af_b, a_b = float(ds["alpha_f"][i]), float(ds["a"][j])
        vs_tuned = _pct(J.isel(sel), Jt.isel(a=j))
        vs_base = _pct(J.isel(sel), J0)
        z_b = float(z.isel(sel))
        rows += [
            _row("best.load_index", f"lowest load index with lag damping >= {100 * required_damping:g} %",
                 J.isel(sel), "lbf", f"alpha_f={af_b:.3f}, a={a_b:g}, {case}"),
            _row("best.vs_tuned", "its load index change vs the tuned absorber at that station", vs_tuned, "%"),
            _row("best.vs_baseline", "its load index change vs the baseline blade", vs_base, "%"),
            _row("best.damping", "its lag damping ratio", z_b, "1",
                 f"tuned absorber at a={a_b:g}: {float(zt.isel(a=j)):.4f} "
                 f"({_pct(z_b, zt.isel(a=j)):.0f} %)")]
        front = ds["on_front"].values.astype(bool)
        AF, A = np.meshgrid(ds["alpha_f"].values, ds["a"].values, indexing="ij")
        pts = sorted(zip(z.values[front], J.values[front], AF[front], A[front]))
        text = "; ".join(f"(alpha_f={f:.3f}, a={s:g}: {100 * d:.1f} %, {q:.1f} lbf)" for d, q, f, s in pts)
        span = (J.values[front].max() - J.values[front].min()) / J.values[front].max() * 100.0
        rows.append(_row("front.load_span", "load index span along the trade-off front", span, "%", text))
        rows.append(_row("answer", "can one absorber reduce the 4/rev hub loads and keep enough lag damping?",
                         1.0 if vs_base < 0.0 else 0.0, "1",
                         _answer(vs_base, vs_tuned, z_b, float(zt.isel(a=j)), af_b, a_b, required_damping)))
    else:
        rows.append(_row("answer", "can one absorber reduce the 4/rev hub loads and keep enough lag damping?", 0.0,
                         "1", f"no case has lag damping >= {100 * required_damping:g} % critical"))
    return pd.DataFrame(rows, columns=["id", "quantity", "value", "unit", "note"])


def _answer(vs_base, vs_tuned, z_b, z_t, af_b, a_b, required):
    where = f"alpha_f={af_b:.3f}, a={a_b:g}"
    verdict = "yes" if vs_base < 0.0 else "no"
    return (f"{verdict}: the lowest 4/rev hub load index with lag damping >= {100 * required:g} % critical is at "
            f"{where}: {vs_base:+.1f} % vs the baseline, of which the retuning (vs the tuned absorber at that "
            f"station) gives {vs_tuned:+.1f} %; lag damping left {100 * z_b:.1f} % critical (tuned absorber: "
            f"{100 * z_t:.1f} %)")
