"""Issue #13, studies S6 and S7: two named thesis inconsistencies, each with its computed counter-example.

Neither is a fit: S6 has one claim (a fit would leave nothing to validate) and in S7 the power claim is
the energy claim times a frequency (validating one on the other would be circular).

S6, ``S6.nonlinear_spring.lag_damping`` (Section 6.2.1, "approximately 12 %"). Eqs. 6.4 and 6.5 as
printed fix the stiff branch so that the spring alone balances the centrifugal load at
``x_static = 0.017 R``, i.e. the static equilibrium *is* the kink of the piecewise spring.
:func:`kink_curve` gives the log-decrement lag damping (the thesis' method, the S6 simulation
:func:`rotorabs.models.nonlinear_spring.simulate`) and the static equilibrium against the kink position
``kink_fraction = x_kink / x_static``: about 12 % needs the motion to stay on the tuned branch (kink
well inboard), where the static displacement is no longer 0.017 R; at the printed kink (fraction 1)
the damping is ~2 %, outboard of it (stiff branch only) ~0.

S7, ``S7.energy_per_cycle`` (120 ft-lb) and ``S7.power`` ("slightly more than 1000 W" at 6.6 Hz).
:func:`damper_constant_alternatives` evaluates Eq. 7.1, ``E = pi c_a Omega X^2``, for the two damper
constants ``c_a = 2 zeta_a m_a omega_a`` (the Chapter 2 definition) and ``2 zeta_a m_a Omega``, each
(i) with the absorber amplitude ``X`` of the model whose damper *is* that constant (self-consistent) and
(ii) with ``X`` of the ``omega_a``-referenced model while Eq. 7.1 uses the ``Omega``-referenced constant
(mixed). Only the mixed evaluation gives ~120 ft-lb; both self-consistent ones give ~83-84 ft-lb
(at 1/rev forcing a stiffer damper moves less, ``c X^2`` hardly changes).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import rotors, scenarios
from rotorabs.claims import default_tolerance, load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.models import nonlinear_spring as ns
from rotorabs.models import rigid_blade_radial
from rotorabs.studies import s6, s7

EXPLAINED = scenarios.THESIS_INCONSISTENCY
"""Status of a claim reproduced only under the named inconsistency."""
DEPENDENT = "dependent: not a validation"
"""Status of a claim that is a function of another claim (S7.power = energy x frequency)."""

S6_CLAIM = "S6.nonlinear_spring.lag_damping"
S7_CLAIMS = ("S7.energy_per_cycle", "S7.power")
KINK_FRACTIONS = (0.5, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995, 1.0, 1.005, 1.01, 1.1)


# --------------------------------------------------------------------------- S6


def kink_curve(thesis_claims=None, kink_fractions=KINK_FRACTIONS, rotor="bo105", a=0.3, alpha_m=0.05, zeta_a=0.3,
               nu_zeta=0.7, x_static=s6.STATIC_LIMIT, t_end=10.0, t_impulse=5.0, impulse_lag_deg=1.0,
               n_cycles=3, n_out=4001) -> xr.Dataset:
    """Log-decrement lag damping and static equilibrium of the piecewise spring against the kink position.

    The springs are Eqs. 6.4 / 6.5 (:meth:`rotorabs.models.nonlinear_spring.PiecewiseSpring.thesis`) with the
    kink at ``kink_fraction * x_static`` (1: as printed); the simulation, impulse and log decrement are those
    of :func:`rotorabs.studies.s6.nonlinear_spring` (same keyword meanings). Variables over ``kink_fraction``:
    ``log_decrement_damping`` (1), ``static_equilibrium`` (/R, closed form); scalars: the constant tuned
    spring's ``constant_spring_log_decrement_damping`` and ``eigen_lag_damping`` / ``eigen_absorber_damping``
    (linear eigen-analysis on the tuned branch), ``printed_kink_damping`` (fraction 1), and the claim
    (``thesis_value`` etc.) with status ``explained: thesis inconsistency`` when the tuned-branch value
    reproduces it. ``thesis_claims``: the claims CSV path or frame (None: 12 %).
    """
    printed = "12" if thesis_claims is None else load_thesis_claims(thesis_claims).set_index("id").loc[
        S6_CLAIM, "thesis_value"]
    system, _ = s6.rotor_system(rotor, a, alpha_m, zeta_a, nu_zeta)
    R = system.R
    H = system.M[0, 0] * system.omega_zeta * np.radians(impulse_lag_deg)
    fractions = np.asarray(kink_fractions, dtype=float)
    damping, static = [], []
    for f in fractions:
        spring = ns.PiecewiseSpring.thesis(system, x_static * R, f)
        t, q, _ = ns.simulate(system, spring, t_end, t_impulse, H, n_out=n_out)
        damping.append(ns.log_decrement(t, q[:, 0], t_impulse, n_cycles)[0])
        static.append(ns.static_equilibrium(system, spring) / R)
    t, q, _ = ns.simulate(system, None, t_end, t_impulse, H, n_out=n_out)
    constant = ns.log_decrement(t, q[:, 0], t_impulse, n_cycles)[0]
    printed_kink = ns.PiecewiseSpring.thesis(system, x_static * R, 1.0)
    tp, qp, _ = ns.simulate(system, printed_kink, t_end, t_impulse, H, n_out=n_out)
    at_printed = ns.log_decrement(tp, qp[:, 0], t_impulse, n_cycles)[0]
    eig = eigen_damping(system)
    thesis = float(printed) / 100
    tol = default_tolerance(printed) / 100
    status = EXPLAINED if abs(constant - thesis) <= tol and abs(at_printed - thesis) > tol else "differs"
    K = ("kink_fraction",)
    damping = np.array(damping)
    static = np.array(static)
    both = (np.abs(damping - thesis) <= tol) & (np.abs(static - x_static) <= 0.05 * x_static)
    ds = xr.Dataset(
        {
            "log_decrement_damping": variable(damping, K, "1",
                                              f"lag damping ratio from the log decrement of {n_cycles} cycles"),
            "static_equilibrium": variable(static, K, "1", "absorber static equilibrium / R (closed form)"),
            "reproduces_both": variable(both.astype(np.int8), K, "1",
                                        "1 if both the claimed damping and the 0.017 R static offset hold"),
            "printed_kink_damping": variable(at_printed, (), "1", "log-decrement damping with the kink as printed"),
            "constant_spring_log_decrement_damping": variable(constant, (), "1",
                                                              "log-decrement damping, constant tuned spring"),
            "eigen_lag_damping": variable(eig[0], (), "1", "lag-mode damping ratio, linear eigen-analysis"),
            "eigen_absorber_damping": variable(eig[1], (), "1", "absorber-mode damping ratio, eigen-analysis"),
            "x_static": variable(x_static, (), "1", "chosen static displacement / R (Eq. 6.4)"),
            "thesis_value": variable(np.array([thesis]), ("claim",), "1", "thesis lag damping ratio (12 %)"),
            "predicted_value": variable(np.array([at_printed]), ("claim",), "1",
                                        "model value with Eqs. 6.4/6.5 as printed"),
            "alternative_value": variable(np.array([constant]), ("claim",), "1",
                                          "model value with the equilibrium on the tuned branch"),
            "tolerance": variable(np.array([tol]), ("claim",), "1", "claims tolerance"),
            "status": variable(np.array([status]), ("claim",), "1", "differs or explained: thesis inconsistency"),
        },
        coords={"kink_fraction": variable(fractions, K, "1", "kink position / x_static (1: as printed)"),
                "claim": variable(np.array([S6_CLAIM]), ("claim",), "1", "thesis claim id")},
    )
    ds.attrs.update(inconsistency="Eqs. 6.4/6.5 as printed put the static equilibrium on the kink of the piecewise "
                    "spring; ~12 % needs the motion on the tuned branch, where the static offset is not 0.017 R",
                    fitted_claims="", validation_claims="", rotor=str(rotor) if isinstance(rotor, str) else "")
    return ds


def eigen_damping(system: ns.TwoDof) -> np.ndarray:
    """Damping ratios ``[lag, absorber]`` of the linear constant-spring system (eigenvalues of the
    first-order form; the lag mode is the one with the larger lag share of the eigenvector, in kinetic
    energy ``I_eff |zeta|^2`` against ``m_a |x|^2``)."""
    n = 2
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(system.M, system.K), -np.linalg.solve(system.M, system.C)]])
    s, v = np.linalg.eig(A)
    up = s.imag > 0
    s, v = s[up], v[:n, up]
    lag_share = system.M[0, 0] * np.abs(v[0]) ** 2
    abs_share = system.m_a * np.abs(v[1]) ** 2
    lag = int(np.argmax(lag_share / (lag_share + abs_share)))
    zeta = -s.real / np.abs(s)
    return np.array([zeta[lag], zeta[1 - lag]])


# --------------------------------------------------------------------------- S7

CONSTANT_SPRING_CLAIMS = ("S5.constant_spring_static.a=0.3", "S6.constant_spring.static")
"""Two thesis statements of one quantity: the constant tuned spring's static deflection at a = 0.3 (Section
5.8.1.2: about 5 ft; Section 6.2.1: 9.9 ft)."""


def constant_spring_counterexample(thesis_claims, rotor="bo105", a=0.3, nu_zeta=0.7) -> xr.Dataset:
    """The constant tuned spring's static deflection against the thesis' two statements of it.

    The static balance ``(k_a - m_a Omega^2) x = m_a a R Omega^2`` with the spring tuned to ``alpha_f = 1``
    gives ``x = a R / nu_zeta^2`` (:func:`rotorabs.models.rigid_blade_radial.static_offset`, ft with the
    rotor's radius in ft). Over ``claim`` (:data:`CONSTANT_SPRING_CLAIMS`): ``thesis_value``,
    ``model_value``, ``tolerance`` (ft) and ``status``: ``reproduced`` within tolerance, ``explained: thesis
    inconsistency`` for a statement the balance misses while it reproduces the other statement of the same
    quantity, else ``differs``. ``lag_frequency_for_statement`` (/rev): the ``nu_zeta`` that would give
    each statement (``sqrt(a R / x)``).
    """
    printed = load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
    thesis = np.array([float(printed[c]) for c in CONSTANT_SPRING_CLAIMS])
    radius = float(rotors.load(rotor).value("radius", "ft"))
    model = float(rigid_blade_radial.static_offset(a, 1.0, nu_zeta)) * radius
    tol = np.array([default_tolerance(str(printed[c])) for c in CONSTANT_SPRING_CLAIMS])
    within = np.abs(model - thesis) <= tol + 1e-12
    status = np.where(within, "reproduced", np.where(within[::-1], EXPLAINED, "differs"))
    C = ("claim",)
    ds = xr.Dataset(
        {"thesis_value": variable(thesis, C, "ft", "static deflection of the constant tuned spring, thesis"),
         "model_value": variable(np.full(2, model), C, "ft", "static balance a R / nu_zeta^2 of the tuned spring"),
         "tolerance": variable(tol, C, "ft", "claims tolerance"),
         "status": variable(status, C, "1", "reproduced, explained: thesis inconsistency, or differs"),
         "lag_frequency_for_statement": variable(np.sqrt(a * radius / thesis), C, "1",
                                                 "nu_zeta (/rev) that would give the statement")},
        coords={"claim": variable(np.array(CONSTANT_SPRING_CLAIMS), C, "1", "thesis claim id"),
                "a": variable(float(a), (), "1", "absorber station / R"),
                "nu_zeta": variable(float(nu_zeta), (), "1", "rotating lag frequency (/rev) the spring is tuned to"),
                "radius": variable(radius, (), "ft", "rotor radius R")},
    )
    ds.attrs["rotor"] = rotors.load(rotor).name
    return ds


VARIANTS = ("absorber_frequency", "rotor_frequency_consistent", "rotor_frequency_mixed")


def damper_constant_alternatives(thesis_claims=None, rotor="bo105", a=0.7, alpha_m=0.05, zeta_a=0.3, alpha_f=1.0,
                                 nu_zeta=0.7, lag_amplitude_deg=1.0, power_frequency_hz=s7.THESIS_FREQUENCY_HZ,
                                 simulate=True) -> xr.Dataset:
    """Eq. 7.1 under the damper-constant definitions (dimension ``variant``, :data:`VARIANTS`).

    * ``absorber_frequency``: ``c_a = 2 zeta_a m_a omega_a``, ``X`` of that model (today's S7);
    * ``rotor_frequency_consistent``: ``c_a = 2 zeta_a m_a Omega`` in the dynamics too, i.e. the
      Chapter-2 model at ``zeta_eff = zeta_a Omega / omega_a``, ``X`` of that model;
    * ``rotor_frequency_mixed``: ``c_a = 2 zeta_a m_a Omega`` in Eq. 7.1 with ``X`` of the
      ``absorber_frequency`` model.

    Variables over ``variant``: ``damper_constant`` (lbf s/ft), ``absorber_amplitude`` (ft),
    ``energy_per_cycle`` (ft lbf), ``power`` (W at ``power_frequency_hz``) and, with ``simulate``,
    ``energy_per_cycle_simulated`` (damper work of one steady simulated revolution, NaN for the mixed
    variant, which is no dynamical system). Scalars ``thesis_*``, ``predicted_*`` (today's definition),
    ``alternative_*`` (mixed), ``consistent_alternative_*`` and ``tolerance_*`` for ``energy_per_cycle``
    (ft lbf) and ``power`` (W); over ``claim`` (the two S7 ids) the status: S7.energy_per_cycle ``explained: thesis
    inconsistency`` when only the mixed variant reproduces it, S7.power ``dependent: not a validation``.
    """
    claims = None if thesis_claims is None else load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
    printed = ({"S7.energy_per_cycle": "120", "S7.power": "1000"} if claims is None
               else {c: claims[c] for c in S7_CLAIMS})
    r, (m, R, Om) = s7.rotor_scales(rotor)
    omega_a = alpha_f * nu_zeta * Om
    zeta_eff = zeta_a * Om / omega_a
    X0, c0, E0 = (float(v) for v in s7.closed_form(m, R, Om, a, zeta_a, alpha_m, alpha_f, nu_zeta, lag_amplitude_deg))
    X1, c1, E1 = (float(v) for v in s7.closed_form(m, R, Om, a, zeta_eff, alpha_m, alpha_f, nu_zeta,
                                                   lag_amplitude_deg))
    E2 = np.pi * c1 * Om * X0**2
    energy = np.array([E0, E1, E2])
    sim = np.full(3, np.nan)
    if simulate:
        for k, z in ((0, zeta_a), (1, zeta_eff)):
            system = ns.two_dof(m, R, Om, a, alpha_m, z, alpha_f=alpha_f, nu_zeta=nu_zeta)
            sim[k] = s7.simulate_cycle(system, lag_amplitude_deg)[5]
    power = energy * power_frequency_hz * s7.FT_LBF_TO_J
    thesis = np.array([float(printed[c]) for c in S7_CLAIMS])
    tol = np.array([default_tolerance(printed[c]) for c in S7_CLAIMS])
    own, alt = np.array([E0, power[0]]), np.array([E2, power[2]])
    consistent = np.array([E1, power[1]])
    explained = (abs(alt[0] - thesis[0]) <= tol[0]) and abs(own[0] - thesis[0]) > tol[0] \
        and abs(consistent[0] - thesis[0]) > tol[0]
    status = np.array([EXPLAINED if explained else "differs", DEPENDENT])
    V, C = ("variant",), ("claim",)
    ds = xr.Dataset(
        {
            "damper_constant": variable([c0, c1, c1], V, "lbf s/ft", "absorber damper constant in Eq. 7.1"),
            "absorber_amplitude": variable([X0, X1, X0], V, "ft", "1/rev absorber amplitude in Eq. 7.1 (2-dof FRF)"),
            "energy_per_cycle": variable(energy, V, "ft lbf", "energy dissipated per revolution, Eq. 7.1"),
            "energy_per_cycle_simulated": variable(sim, V, "ft lbf",
                                                   "damper work over one steady simulated revolution"),
            "power": variable(power, V, "W", "dissipated power at power_frequency_hz"),
            "reference_frequency": variable([omega_a, Om, Om], V, "rad/s", "frequency the damping ratio refers to"),
            "effective_zeta_a": variable([zeta_a, zeta_eff, zeta_a], V, "1",
                                         "absorber damping ratio of the model giving X"),
            **{f"{kind}_{q}": variable(vals[k], (), unit, f"{what}, {q.replace('_', ' ')}")
               for k, (q, unit) in enumerate((("energy_per_cycle", "ft lbf"), ("power", "W")))
               for kind, vals, what in (("thesis", thesis, "thesis value"),
                                        ("predicted", own, "value with c_a = 2 zeta_a m_a omega_a (today)"),
                                        ("alternative", alt, "value of the mixed evaluation"),
                                        ("consistent_alternative", consistent,
                                         "value with c_a = 2 zeta_a m_a Omega throughout"),
                                        ("tolerance", tol, "claims tolerance"))},
            "status": variable(status, C, "1", "explained: thesis inconsistency, differs, or dependent"),
        },
        coords={"variant": variable(np.array(VARIANTS), V, "1", "damper-constant definition"),
                "claim": variable(np.array(S7_CLAIMS), C, "1", "thesis claim id"),
                "power_frequency": variable(power_frequency_hz, (), "Hz", "frequency of the quoted power")},
    )
    ds.attrs.update(inconsistency="Eq. 7.1's ~120 ft-lb needs c_a = 2 zeta_a m_a Omega with the absorber amplitude "
                    "of the omega_a-referenced model; either damper constant used consistently gives ~83-84 ft-lb",
                    dependent_claims="S7.power = S7.energy_per_cycle x 6.6 Hz (not counted as validation)",
                    fitted_claims="", validation_claims="", rotor=r.name)
    return ds


def validation_frame(kink: xr.Dataset | None = None, damper: xr.Dataset | None = None) -> pd.DataFrame:
    """The S6 and S7 claim rows of :func:`kink_curve` / :func:`damper_constant_alternatives`: thesis value,
    the model value as defined today, the named alternative and the status (damping in percent, energy in
    ft lbf, power in W)."""
    rows = []
    if kink is not None:
        rows.append({"claim": S6_CLAIM, "thesis": 100 * float(kink["thesis_value"][0]),
                     "model": round(100 * float(kink["predicted_value"][0]), 3),
                     "alternative": round(100 * float(kink["alternative_value"][0]), 3),
                     "consistent_alternative": np.nan, "unit": "%", "status": str(kink["status"].values[0])})
    if damper is not None:
        for k, (cid, q, unit) in enumerate(zip(S7_CLAIMS, ("energy_per_cycle", "power"), ("ft-lb", "W"))):
            rows.append({"claim": cid, "thesis": float(damper[f"thesis_{q}"]),
                         "model": round(float(damper[f"predicted_{q}"]), 2),
                         "alternative": round(float(damper[f"alternative_{q}"]), 2),
                         "consistent_alternative": round(float(damper[f"consistent_alternative_{q}"]), 2),
                         "unit": unit, "status": str(damper["status"].values[k])})
    return pd.DataFrame(rows)
