"""Beyond the thesis (its Section 7.2, item 3): failed radial absorbers and manufacturing spread on the AFDD rotor.

The thesis asks for "a failure mode analysis for the radial vibration absorber ... spring failure
and catastrophic absorber mass separation ... a loss of lag damping in that particular rotor
blade, but also an unbalanced rotor". This study takes the S3 rotor-body model of Chapter 3
(:mod:`rotorabs.models.ground_resonance`, AFDD rotor, absorber tuned to ``alpha_f = 1`` at
``tuning_rpm``, Eq. 3.84) with ONE absorber (blade :data:`FAILED_BLADE`) failed, which makes the
blades dissimilar: the multiblade system stays periodic, and stability comes from the Floquet
exponents of the all-blade rotating-frame system
(:func:`rotorabs.models.ground_resonance.floquet_stability`, mapped to the fixed frame).

Nondimensionalisation as in S3: time ``psi = Omega t``, lengths by ``R - e``; ``a`` is the
absorber's distance from the hinge over ``R - e``, ``3 alpha_m = m_a (R - e)^2 / I_beta``. Decay
rates are ``-Re(s) Omega`` in 1/s (negative = unstable; ``growth rate`` = ``-decay rate``),
frequencies fixed-frame ``|Im(s)| Omega / (2 pi)`` in Hz.

Failure models (:data:`FAILURE_MODELS`), blade 0 only unless stated:

* ``none``: all absorbers working (identical blades: S3 plus the collective modes).
* ``no_absorbers``: the baseline rotor (every ``alpha_m = 0``).
* ``spring_broken``: ``k_a = 0``, i.e. ``omega_a^2 = k_a / m_a - Omega^2 = -Omega^2``: the absorber
  equation loses its restoring force and the centrifugal field drives the mass outboard, ``x'' +
  c x' - x = 0`` in the rotating frame (a real exponent close to +1/rev: the mass slides out within
  a fraction of a revolution, :func:`broken_spring_slide_rate`). It stops at the outer stop,
  ``stop_position`` (same units as ``a``; 1 = the blade tip, where the thesis' Section 5.8 says a
  constant-spring absorber would be "pinned ... by the centrifugal force"). There the centrifugal
  preload ``m_a Omega^2 r_stop`` holds it against the stop, far above the small-perturbation
  forces of the linear model, so it moves with the blade: modelled as ``jammed`` at the stop
  (absorber locked to the blade at ``a = stop_position``).
* ``damper_failed``: ``zeta_a = 0`` (the spring still tunes the absorber).
* ``jammed``: the mass locked to the blade at its station ``a`` (no absorber degree of freedom;
  the blade keeps the absorber mass as a point mass at ``a``).
* ``mass_separated``: the absorber mass lost, ``alpha_m = 0`` on that blade (no absorber degree of
  freedom).

Imbalance (:func:`imbalance`): each absorber of mass ``m_a`` at the radius ``r`` from the hub
centre; a working absorber sits at its station, ``r = e + a (R - e)`` (the linear model's
equilibrium; the thesis' Chapter 5 design keeps the static deflection small with a stiff static
spring, and its 2.5 % R static offset is taken to be part of the station). The in-plane first
mass moment ``U = sum_i m_i r_i (cos psi_i, sin psi_i)`` vanishes for identical blades; a failure
leaves ``|U| = m_a |delta r|`` (spring broken: ``delta r = r_stop - r``) or ``m_a r`` (mass
separated). It moves the rotor's centre of mass off the shaft by ``|U| / M_rotor`` and drives a
1/rev in-plane hub force ``|U| Omega^2`` rotating with the rotor. ``M_rotor = N_b M_b + sum m_i``
(the rotor file's blade mass; no hub mass is given). ``m_a = 3 alpha_m I_beta / (R - e)^2``, the
mass the dynamic model uses (``alpha_m`` times the 98.5 g uniform blade that carries ``I_beta``; the
rotor file's 209 g blade mass would double it: ``absorber_mass_basis="blade_mass"``).

Manufacturing spread (:func:`manufacturing_spread`): each absorber's tuning (``alpha_f`` at
``tuning_rpm``, i.e. its spring) and damping ratio drawn independently per blade from normal
distributions of relative standard deviation ``sigma``; the probability that the rotor is unstable
anywhere on the RPM grid (non-diverged points), with a Wilson confidence interval.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from scipy.special import ndtri

from rotorabs import rotors
from rotorabs.claims import findings_frame
from rotorabs.datasets import variable
from rotorabs.models import ground_resonance as model
from rotorabs.studies.beyond_hammond import unstable_ranges as growth_ranges
from rotorabs.studies.grid import coordinate, labelled_coordinate, parameter_grid

__all__ = ["FAILURES", "FAILURE_MODELS", "FAILED_BLADE", "REFERENCE_CASE", "failure_blades", "absorber_mass",
           "failure_decay_rates", "imbalance", "broken_spring_slide_rate", "failure_stability", "manufacturing_spread",
           "wilson_interval", "unstable_ranges", "coalescence_window", "findings"]

FAILURE_MODELS = {
    "none": "all absorbers working",
    "no_absorbers": "baseline rotor without absorbers (alpha_m = 0 on every blade)",
    "spring_broken": "absorber spring of blade 0 broken (k_a = 0): the mass slides to the outer stop and is "
                     "held there by the centrifugal force (locked to the blade at a = stop_position)",
    "damper_failed": "absorber damper of blade 0 failed (zeta_a = 0)",
    "jammed": "absorber of blade 0 jammed: mass locked to the blade at its station a",
    "mass_separated": "absorber mass of blade 0 lost (alpha_m = 0 on that blade)",
}
"""The failure states and how each is modelled."""

FAILURES = tuple(FAILURE_MODELS)
FAILED_BLADE = 0
"""Index of the blade whose absorber fails."""

REFERENCE_CASE = {"a": 0.7, "zeta_a": 0.3, "alpha_m": 0.05}
"""The Table 3-5 case with the largest S3 margin near the lag/roll coalescence (620-872.5 RPM)."""

DECAY_TOLERANCE = 1e-4
"""Step-doubling tolerance of the least-stable decay rate, 1/s."""

LBF = 0.45359237 * 9.80665
"""Newtons per pound-force."""

QUANTILES = (0.05, 0.5, 0.95)
"""Quantiles of the worst decay rate reported by :func:`manufacturing_spread`."""


def _rotor_values(rotor):
    """``{name: value}`` (SI) of a rotor: package name, file, rotor-file mapping or
    :class:`rotorabs.rotors.Rotor`; a dict without ``parameters`` already is that."""
    if isinstance(rotor, dict) and "parameters" not in rotor:
        return rotor
    loaded = rotors.load(rotor)
    for name, units in (("radius", "m"), ("hinge_offset", "m"), ("blade_mass", "kg"), ("flap_inertia", "kg m2"),
                        ("precone", "rad")):
        loaded.value(name, units)  # the model reads these in these units
    return loaded.values()


def failure_blades(failures, a, zeta_a, alpha_m, n_blades, stop_position=1.0):
    """Per-blade absorber parameters and locks of each failure state.

    ``a``, ``zeta_a``, ``alpha_m``: the working absorber (arrays broadcasting to the case shape
    ``(...)``). Returns ``(blades, locked)``: ``blades`` a dict of ``a, zeta_a, alpha_m`` arrays
    ``(len(failures), ..., N_b)`` and ``locked`` a bool array of that shape (see
    :func:`rotorabs.models.ground_resonance.rotating_matrices`). Blades without an absorber get
    ``a = zeta_a = alpha_m = 0`` (no effect; identical points are integrated once).
    """
    a, zeta_a, alpha_m = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (a, zeta_a, alpha_m)))
    if "spring_broken" in failures and np.any(stop_position < a):
        raise ValueError(f"the outer stop (stop_position = {stop_position}) lies inboard of an absorber station")
    shape = (len(failures),) + a.shape + (n_blades,)
    blades = {k: np.broadcast_to(v[..., None], shape).copy() for k, v in (("a", a), ("zeta_a", zeta_a),
                                                                           ("alpha_m", alpha_m))}
    locked = np.zeros(shape, dtype=bool)
    for k, failure in enumerate(failures):
        one = (k, ...) if failure == "no_absorbers" else (k, ..., FAILED_BLADE)
        if failure in ("no_absorbers", "mass_separated"):
            for name in blades:
                blades[name][one] = 0.0
            locked[one] = True
        elif failure == "spring_broken":
            blades["a"][one], locked[one] = stop_position, True
        elif failure == "damper_failed":
            blades["zeta_a"][one] = 0.0
        elif failure == "jammed":
            locked[one] = True
        elif failure != "none":
            raise ValueError(f"unknown failure {failure!r}; known: {', '.join(FAILURES)}")
    return blades, locked


def absorber_mass(rotor, alpha_m, basis="flap_inertia"):
    """Absorber mass ``m_a`` (kg) of the mass ratio ``alpha_m``.

    ``basis="flap_inertia"``: ``3 alpha_m I_beta / (R - e)^2``, the definition of the dynamic model;
    ``"blade_mass"``: ``alpha_m M_b`` with the rotor file's blade mass.
    """
    r = _rotor_values(rotor)
    if basis == "flap_inertia":
        unit = 3 * r["flap_inertia"] / (r["radius"] - r["hinge_offset"]) ** 2
    elif basis == "blade_mass":
        unit = r["blade_mass"]
    else:
        raise ValueError(f"basis must be 'flap_inertia' or 'blade_mass', not {basis!r}")
    return np.asarray(alpha_m, dtype=float) * unit


def imbalance(rotor, rpm, a, alpha_m, *, absorber_mass_basis="flap_inertia"):
    """Rotor imbalance of per-blade absorber stations and masses.

    Parameters
    ----------
    rotor : rotor (as :func:`rotorabs.rotors.load`).
    rpm : (n_rpm,) rotor speeds, RPM.
    a, alpha_m : arrays ``(..., N_b)``: each blade's absorber station (from the hinge over ``R - e``,
        the radius ``e + a (R - e)`` from the hub centre) and mass ratio.
    absorber_mass_basis : see :func:`absorber_mass`.

    Returns
    -------
    (offset, force): the rotor centre-of-mass offset from the shaft ``|U| / M_rotor`` in m, shape
    ``(...)``, and the 1/rev hub force ``|U| Omega^2`` in N, shape ``(..., n_rpm)``, with
    ``U = sum_j m_j r_j exp(2 pi i j / N_b)`` (kg m, ``i`` the imaginary unit, blade ``j`` at azimuth
    ``2 pi j / N_b``) and ``M_rotor = N_b M_b + sum_j m_j``.
    """
    r = _rotor_values(rotor)
    a, alpha_m = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(alpha_m, dtype=float))
    nb = a.shape[-1]
    mass = absorber_mass(rotor, alpha_m, absorber_mass_basis)
    radius = r["hinge_offset"] + a * (r["radius"] - r["hinge_offset"])
    moment = np.abs(np.sum(mass * radius * np.exp(2j * np.pi * np.arange(nb) / nb), axis=-1))
    offset = moment / (nb * r["blade_mass"] + mass.sum(axis=-1))
    omega = np.asarray(rpm, dtype=float) * np.pi / 30
    return offset, moment[..., None] * omega**2


def broken_spring_slide_rate(rotor, rpm, zeta_a, tuning_rpm=750.0):
    """Growth rate (1/s) of the outward slide of an absorber whose spring broke, before it reaches the stop.

    Rotating frame, ``k_a = 0``: ``x'' + c x' - x = 0`` (``' = d/dpsi``) with the intact damper
    ``c = c_a / (m_a Omega) = 2 zeta_a alpha_f nu_zeta`` of the tuned absorber at that speed, so
    ``x ~ exp(lambda Omega t)`` with ``lambda = -c/2 + sqrt(c^2/4 + 1)`` (about 1/rev). Shape of
    ``rpm`` broadcast with ``zeta_a``; NaN where the intact absorber would have diverged.
    """
    values = _rotor_values(rotor)
    alpha_f, _ = model.absorber_frequency_ratio(values, rpm, tuning_rpm)
    nu_zeta = model.rotor_parameters(values, rpm)["nu_zeta"]
    c = 2 * np.asarray(zeta_a, dtype=float) * alpha_f * nu_zeta
    return (-c / 2 + np.sqrt(c**2 / 4 + 1)) * np.asarray(rpm, dtype=float) * np.pi / 30


def _least_stable(values, rpm, blades, locked, diverged, tol, band_hz=np.inf):
    """Least-stable fixed-frame exponent on a grid ``(..., n_rpm)`` (Floquet, one stacked integration).

    ``blades``: per-blade ``a, zeta_a, alpha_m, alpha_f`` broadcasting to ``(..., n_rpm, N_b)``;
    ``locked`` likewise; ``diverged`` ``(..., n_rpm)``: points where a working absorber has diverged
    statically (not integrated, NaN). ``tol``: decay-rate tolerance, 1/s. Returns a dict of arrays
    ``(..., n_rpm)``: ``decay_rate`` and ``error`` (1/s), ``frequency`` (Hz), ``share``, ``steps``, and
    ``band_decay_rate`` (1/s), that of the least-stable mode with a fixed-frame frequency below
    ``band_hz``.
    """
    params = model.rotor_parameters(values, rpm)
    params.update(a=0.0, zeta_a=0.0, alpha_m=0.0, alpha_f=0.0)  # replaced blade by blade
    omega = np.asarray(rpm, dtype=float) * np.pi / 30
    nb = int(values["n_blades"])
    valid = ~diverged
    shape = diverged.shape
    w = np.broadcast_to(omega, shape)[valid]
    res = model.floquet_stability(
        {k: np.broadcast_to(v, shape)[valid] for k, v in params.items()}, nb,
        {k: np.broadcast_to(v, shape + (nb,))[valid] for k, v in blades.items()},
        np.broadcast_to(locked, shape + (nb,))[valid], tol=tol / w)
    least = res.exponents[..., 0]
    in_band = np.abs(res.exponents.imag) * w[:, None] / (2 * np.pi) < band_hz
    band = -np.where(in_band, res.exponents.real, -np.inf).max(axis=-1) * w
    out = {k: np.full(shape, np.nan) for k in ("decay_rate", "error", "frequency", "share", "steps",
                                                 "band_decay_rate")}
    for key, value in (("decay_rate", -least.real * w), ("error", res.error * w),
                       ("frequency", np.abs(least.imag) * w / (2 * np.pi)), ("share", res.dominance[..., 0]),
                       ("steps", res.n_steps), ("band_decay_rate", band)):
        out[key][valid] = value
    return out


def failure_decay_rates(rotor, rpm, a, zeta_a, alpha_m, failures=FAILURES, *, tuning_rpm=750.0, stop_position=1.0,
                        tol=DECAY_TOLERANCE, band_hz=np.inf):
    """Least-stable fixed-frame decay rates of each failure state for absorber cases given as arrays.

    ``a``, ``zeta_a``, ``alpha_m``: the working absorber of each case, arrays broadcasting to one case
    shape ``(...)`` (a grid's broadcast values, or a design population ``(n_pop,)``); ``rpm`` (RPM),
    ``failures``, ``tuning_rpm``, ``stop_position``, ``tol`` (1/s) and ``band_hz`` as in
    :func:`failure_stability`; ``rotor`` as there or its values. All points are one stacked Floquet
    integration. Returns ``(result, diverged, blades)``: ``result`` a dict of arrays
    ``(len(failures), ..., n_rpm)``, ``decay_rate`` and ``error`` (1/s), ``frequency`` (Hz), ``share``,
    ``steps``, ``band_decay_rate`` (1/s), NaN where ``diverged`` (a working absorber statically diverged);
    ``blades`` the per-blade parameters of :func:`failure_blades`.
    """
    values = _rotor_values(rotor)
    rpm = np.asarray(rpm, dtype=float)
    blades, locked = failure_blades(failures, a, zeta_a, alpha_m, int(values["n_blades"]), stop_position)
    alpha_f, diverged_rpm = model.absorber_frequency_ratio(values, rpm, tuning_rpm)
    working = ~locked & (blades["alpha_m"] > 0)
    diverged = np.any(working[..., None, :] & diverged_rpm[:, None], axis=-1)
    per_blade = {k: b[..., None, :] for k, b in blades.items()}
    per_blade["alpha_f"] = np.nan_to_num(alpha_f)[:, None]  # diverged points are not integrated
    return _least_stable(values, rpm, per_blade, locked[..., None, :], diverged, tol, band_hz), diverged, blades


def failure_stability(rpm, a=REFERENCE_CASE["a"], zeta_a=REFERENCE_CASE["zeta_a"],
                      alpha_m=REFERENCE_CASE["alpha_m"], failures=FAILURES, *, tuning_rpm=750.0,
                      stop_position=1.0, absorber_mass_basis="flap_inertia", rotor="afdd",
                      tol=DECAY_TOLERANCE, band_hz=6.0) -> xr.Dataset:
    """Stability and imbalance of the rotor with one failed absorber, over rotor speed and absorber cases.

    Parameters
    ----------
    rpm : (n_rpm,) rotor speeds, RPM (the S3 grid: ``config.yaml`` ``s3.rpm``).
    a, zeta_a, alpha_m : the working absorber, scalars or 1-D sequences (dimensions in that order,
        as in :func:`rotorabs.studies.s3.rpm_sweep`; Table 3-5: ``s3.grid``).
    failures : failure states (:data:`FAILURE_MODELS`).
    tuning_rpm : rotor speed where ``alpha_f = 1`` (Eq. 3.84).
    stop_position : outer stop of the absorber stroke, from the hinge over ``R - e`` (1 = blade tip).
    absorber_mass_basis : see :func:`absorber_mass` (imbalance only).
    rotor : rotor (package name, file, mapping), default the AFDD rotor.
    tol : tolerance of the least-stable decay rate, 1/s (step doubling).
    band_hz : upper fixed-frame frequency (Hz) of the body band of ``body_band_decay_rate``.

    Returns
    -------
    Dataset over ``failure`` x the swept absorber parameters x ``rpm``: ``decay_rate`` (1/s) of the
    least-stable mode (all modes, collective ones included) and its fixed-frame ``frequency`` (Hz),
    ``harmonic_share``, ``decay_rate_error`` and ``rk4_steps``; ``body_band_decay_rate`` (1/s), that of
    the least-stable mode below ``band_hz`` (the body modes, 2 and 4 Hz, and the regressing lag that
    coalesces with roll: the ground-resonance modes; a diagnostic, its accuracy not step-controlled
    and the frequency that of the dominant multiblade harmonic); ``diverged`` (a working absorber
    statically diverged: NaN); the imbalance ``mass_centre_offset`` (m), ``hub_force`` (N) and
    ``hub_force_lbf`` (lbf); ``failure_model`` (text).
    """
    values = _rotor_values(rotor)
    rpm = np.asarray(rpm, dtype=float)
    grid = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m)
    v = grid.values
    res, diverged, blades = failure_decay_rates(values, rpm, v["a"], v["zeta_a"], v["alpha_m"], failures,
                                                tuning_rpm=tuning_rpm, stop_position=stop_position, tol=tol,
                                                band_hz=band_hz)
    offset, force = imbalance(values, rpm, blades["a"], blades["alpha_m"], absorber_mass_basis=absorber_mass_basis)

    dims = ("failure",) + grid.dims + ("rpm",)
    case_dims = dims[:-1]
    data = {
        "decay_rate": variable(res["decay_rate"], dims, "s-1",
                               "decay rate -Re(s) Omega of the least-stable mode (negative: unstable)"),
        "frequency": variable(res["frequency"], dims, "Hz", "fixed-frame frequency of the least-stable mode"),
        "harmonic_share": variable(res["share"], dims, "1", "share of the least-stable mode's multiblade energy "
                                   "in its dominant harmonic"),
        "decay_rate_error": variable(res["error"], dims, "s-1", "step-doubling error estimate of decay_rate"),
        "body_band_decay_rate": variable(res["band_decay_rate"], dims, "s-1",
                                         f"decay rate of the least-stable mode below {band_hz:g} Hz (fixed frame)"),
        "rk4_steps": variable(res["steps"], dims, "1", "Runge-Kutta steps per revolution (finer integration)"),
        "diverged": variable(diverged.astype("i1"), dims, "1", "a working absorber statically diverged "
                             "(Omega^2 >= k_a/m_a): not analysed", flag_values=np.array([0, 1], dtype="i1"),
                             flag_meanings="analysed diverged"),
        "mass_centre_offset": variable(offset, case_dims, "m", "offset of the rotor centre of mass from the shaft"),
        "hub_force": variable(force, dims, "N", "1/rev in-plane hub force of the rotor imbalance"),
        "hub_force_lbf": variable(force / LBF, dims, "lbf", "1/rev in-plane hub force of the rotor imbalance"),
        "failure_model": variable([FAILURE_MODELS[f] for f in failures], ("failure",), "1",
                                  "how the failure state is modelled"),
    }
    coords = {**grid.coords, **_absorber_coords(grid.coords), "rpm": coordinate("rpm", rpm),
              "failure": labelled_coordinate("failure", failures, "absorber failure state (blade 0)"),
              "tuning_rpm": variable(float(tuning_rpm), (), "min-1", "rotor speed where alpha_f = 1"),
              "stop_position": variable(float(stop_position), (), "1",
                                        "outer stop of the absorber stroke, distance from the hinge / (R - e)")}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(absorber_mass_basis=absorber_mass_basis, failed_blade=FAILED_BLADE, decay_rate_tolerance=tol,
                    body_band_hz=band_hz)
    return ds


def _absorber_coords(coords):
    """The S3 meaning of ``a`` and ``alpha_m`` (distance from the hinge, flap-inertia mass ratio)."""
    names = {"a": "absorber distance from the hinge / (R - e)",
             "alpha_m": "absorber mass ratio, 3 alpha_m = m_a (R - e)^2 / I_beta"}
    return {k: xr.Variable(coords[k].dims, coords[k].values, attrs={"units": "1", "long_name": name})
            for k, name in names.items()}


def wilson_interval(successes, trials, confidence=0.95):
    """Wilson score interval ``(low, high)`` of a binomial proportion (arrays broadcast).

    ``p = k / n``, ``z`` the two-sided normal quantile: centre ``(p + z^2 / 2n) / (1 + z^2 / n)``,
    half-width ``z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n)``.
    """
    k, n = np.asarray(successes, dtype=float), np.asarray(trials, dtype=float)
    z = ndtri(0.5 + confidence / 2)  # standard normal quantile
    p = k / n
    centre = (p + z**2 / (2 * n)) / (1 + z**2 / n)
    half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    return np.clip(centre - half, 0.0, 1.0), np.clip(centre + half, 0.0, 1.0)


def manufacturing_spread(rpm, sigmas=(0.0, 0.025, 0.05, 0.1, 0.2), n_samples=200, seed=0,
                         a=REFERENCE_CASE["a"], zeta_a=REFERENCE_CASE["zeta_a"], alpha_m=REFERENCE_CASE["alpha_m"],
                         *, tuning_rpm=750.0, rotor="afdd", tol=DECAY_TOLERANCE, confidence=0.95) -> xr.Dataset:
    """Monte Carlo over per-blade absorber tuning and damping spread (all absorbers working).

    Each blade's absorber gets ``alpha_f(tuning_rpm) = 1 + sigma eps_f`` (its spring, Eq. 3.84, so
    its ``alpha_f`` and divergence speed at every RPM follow) and ``zeta_a (1 + sigma eps_z)``
    (clipped at 0), ``eps`` independent standard normal draws of ``numpy.random.default_rng(seed)``,
    the same draws scaled by every ``sigma`` (common random numbers). All ``len(sigmas) x n_samples``
    rotors x ``rpm`` are one batched Floquet analysis. A rotor is unstable when its least-stable decay
    rate is negative at any analysed RPM (points where an absorber diverged statically are not
    analysed; ``divergence_rpm`` gives the lowest divergence speed of its absorbers).

    Returns
    -------
    Dataset over ``spread`` x ``sample`` (x ``rpm``, ``blade``, ``quantile``): ``decay_rate`` (1/s),
    ``worst_decay_rate`` and ``rpm_at_worst``, ``unstable`` (flag), ``divergence_rpm``, the draws
    ``tuned_ratio`` and ``blade_zeta_a``; per spread ``probability_unstable`` with its Wilson interval
    ``probability_unstable_low``/``_high`` and the ``worst_decay_rate_quantile``.
    """
    values = _rotor_values(rotor)
    nb = int(values["n_blades"])
    rpm = np.asarray(rpm, dtype=float)
    sigma = np.asarray(sigmas, dtype=float)[:, None, None]
    eps = np.random.default_rng(seed).standard_normal((2, n_samples, nb))
    tuned = 1 + sigma * eps[0]
    damping = np.maximum(0.0, zeta_a * (1 + sigma * eps[1]))
    alpha_f, diverged_blade = model.absorber_frequency_ratio(values, rpm[:, None], tuning_rpm,
                                                             tuned_ratio=tuned[..., None, :])
    blades = {"a": np.full(nb, float(a)), "alpha_m": np.full(nb, float(alpha_m)),
              "zeta_a": damping[..., None, :], "alpha_f": np.nan_to_num(alpha_f)}
    res = _least_stable(values, rpm, blades, np.zeros(nb, dtype=bool), diverged_blade.any(axis=-1), tol)
    decay = res["decay_rate"]
    worst = np.nanmin(decay, axis=-1)
    unstable = np.nanmin(np.where(np.isnan(decay), np.inf, decay), axis=-1) < 0
    count = unstable.sum(axis=-1)
    low, high = wilson_interval(count, n_samples, confidence)
    sdims = ("spread", "sample")
    data = {
        "decay_rate": variable(decay, sdims + ("rpm",), "s-1",
                               "decay rate -Re(s) Omega of the least-stable mode (negative: unstable)"),
        "worst_decay_rate": variable(worst, sdims, "s-1", "least-stable decay rate over the analysed rotor speeds"),
        "rpm_at_worst": variable(rpm[np.nanargmin(decay, axis=-1)], sdims, "min-1",
                                 "rotor speed of the least-stable decay rate"),
        "unstable": variable(unstable.astype("i1"), sdims, "1", "unstable at some analysed rotor speed",
                             flag_values=np.array([0, 1], dtype="i1"), flag_meanings="stable unstable"),
        "divergence_rpm": variable(np.min(model.divergence_rpm(values, tuning_rpm, tuned_ratio=tuned), axis=-1),
                                   sdims, "min-1", "lowest static divergence speed of the rotor's absorbers"),
        "tuned_ratio": variable(tuned, sdims + ("blade",), "1", "absorber alpha_f at the tuning speed"),
        "blade_zeta_a": variable(damping, sdims + ("blade",), "1", "absorber damping ratio"),
        "probability_unstable": variable(count / n_samples, ("spread",), "1",
                                         "fraction of the sampled rotors unstable somewhere on the rpm grid"),
        "probability_unstable_low": variable(low, ("spread",), "1",
                                             f"lower end of the {confidence:.0%} Wilson interval of "
                                             "probability_unstable"),
        "probability_unstable_high": variable(high, ("spread",), "1",
                                              f"upper end of the {confidence:.0%} Wilson interval of "
                                              "probability_unstable"),
        "worst_decay_rate_quantile": variable(np.quantile(worst, QUANTILES, axis=-1).T, ("spread", "quantile"),
                                              "s-1", "quantiles of worst_decay_rate over the samples"),
    }
    coords = {"spread": variable(sigma[:, 0, 0], ("spread",), "1",
                                 "relative standard deviation of the absorber tuning and damping"),
              "sample": variable(np.arange(n_samples), ("sample",), "1", "Monte Carlo sample"),
              "rpm": coordinate("rpm", rpm),
              "blade": variable(np.arange(nb), ("blade",), "1", "blade index (azimuth 2 pi i / N_b)"),
              "quantile": variable(np.asarray(QUANTILES), ("quantile",), "1", "probability of the quantile"),
              **_absorber_coords({k: coordinate(k, v) for k, v in (("a", a), ("alpha_m", alpha_m))}),
              "zeta_a": coordinate("zeta_a", zeta_a),
              "tuning_rpm": variable(float(tuning_rpm), (), "min-1", "rotor speed where alpha_f = 1")}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(seed=seed, confidence=confidence, decay_rate_tolerance=tol)
    return ds


def unstable_ranges(rpm, decay_rate):
    """``[(start, end), ...]`` RPM ranges where ``decay_rate < 0``, zero crossings interpolated
    (:func:`rotorabs.studies.beyond_hammond.unstable_ranges`); NaN points (diverged absorbers, the top
    of the grid) are left out, so a range reaching them ends at the last analysed speed."""
    rpm, decay = np.asarray(rpm, dtype=float), np.asarray(decay_rate, dtype=float)
    finite = np.isfinite(decay)
    return growth_ranges(rpm[finite], -decay[finite]) if finite.any() else []


def _case_label(ds, index):
    return ", ".join(f"{d} = {float(ds[d][i]):g}" for d, i in index.items())


def _least(decay, case_dims):
    """Minimum of ``decay`` over the cases and RPM: value, RPM and case indices."""
    flat = decay.stack(point=(*case_dims, "rpm"))
    k = int(flat.fillna(np.inf).argmin("point"))
    where = {d: int(np.flatnonzero(decay[d].values == flat[d].values[k])[0]) for d in case_dims}
    return float(flat[k]), float(flat["rpm"][k]), where


def _retained(failed, failure, window, case_dims):
    """Smallest ``(failed - baseline) / (working - baseline)`` of the least body-band decay rate in ``window``."""
    band = failed["body_band_decay_rate"].sel(rpm=slice(*window)).min("rpm")
    base = band.sel(failure="no_absorbers")
    share = ((band.sel(failure=failure) - base) / (band.sel(failure="none") - base)).transpose(*case_dims)
    k = np.unravel_index(int(np.nanargmin(share.values)), share.shape)
    return float(share.min()), dict(zip(case_dims, (int(i) for i in k), strict=True))


def coalescence_window(failed: xr.Dataset, margin_rpm=100.0):
    """The baseline's (``no_absorbers``) unstable RPM range widened by ``margin_rpm`` each side, or None."""
    if "no_absorbers" not in failed["failure"]:
        return None
    unstable = failed["rpm"].where((failed["decay_rate"].sel(failure="no_absorbers") < 0).any(
        [d for d in failed["decay_rate"].dims if d not in ("failure", "rpm")]))
    if int(unstable.count()) == 0:
        return None
    return float(unstable.min()) - margin_rpm, float(unstable.max()) + margin_rpm


def findings(failed: xr.Dataset, spread: xr.Dataset | None = None, nominal_rpm=720.0) -> pd.DataFrame:
    """Report statements with numbers from :func:`failure_stability` (and :func:`manufacturing_spread`).

    Per failure: the number of absorber cases unstable somewhere; the least-stable decay rate over
    cases and RPM (1/s; negative: the peak growth rate is its negative), where and at which
    frequency, and the same within the coalescence window (:func:`coalescence_window`); the
    unstable RPM ranges of the reference (or first) case; the largest drop of the decay rate at one
    speed against all absorbers working; the imbalance hub force at ``nominal_rpm``. Per spread:
    the probability of instability with its Wilson interval and quantiles of the worst decay rate.
    Columns ``id, failure, finding, value, unit, note``.
    """
    rows = []
    case_dims = [d for d in failed["decay_rate"].dims if d not in ("failure", "rpm")]
    reference = {d: int(np.argmin(np.abs(failed[d].values - REFERENCE_CASE[d]))) if d in REFERENCE_CASE else 0
                 for d in case_dims}
    rpm = failed["rpm"].values
    window = coalescence_window(failed)
    for failure in failed["failure"].values:
        decay = failed["decay_rate"].sel(failure=failure)
        value, at, where = _least(decay, case_dims)
        frequency = float(failed["frequency"].sel(failure=failure, rpm=at).isel(where))
        state = f"unstable: peak growth rate {-value:.4f} 1/s" if value < 0 else "stable"
        ref = decay.isel(reference)
        ranges = unstable_ranges(rpm, ref.values)
        force = failed["hub_force"].sel(failure=failure).isel(reference).interp(rpm=nominal_rpm)
        offset = float(failed["mass_centre_offset"].sel(failure=failure).isel(reference))
        rows += [
            dict(id=f"failures.{failure}.unstable_cases", failure=failure, finding="absorber cases unstable somewhere",
                 value=int((decay.min("rpm") < 0).sum()), unit="1",
                 note=f"of {decay.min('rpm').size} cases, {rpm[0]:g}-{rpm[-1]:g} RPM (diverged points excluded)"),
            dict(id=f"failures.{failure}.least_stable_decay_rate", failure=failure,
                 finding="least-stable decay rate over the cases and RPM", value=value, unit="s-1",
                 note=f"{state}; at {at:g} RPM, {_case_label(failed, where)}, {frequency:.2f} Hz fixed frame"),
            dict(id=f"failures.{failure}.reference_unstable_rpm", failure=failure,
                 finding="unstable RPM ranges of the reference case",
                 value="; ".join(f"{lo:.1f}-{hi:.1f}" for lo, hi in ranges) or "none", unit="min-1",
                 note=f"{_case_label(failed, reference)}; least-stable decay rate {float(ref.min()):.4f} 1/s "
                      f"at {float(ref.idxmin()):g} RPM"),
            dict(id=f"failures.{failure}.hub_force", failure=failure, finding="1/rev imbalance hub force",
                 value=float(force), unit="N",
                 note=f"{float(force) / LBF:.3f} lbf at {nominal_rpm:g} RPM, reference case; rotor mass-centre "
                      f"offset {1e3 * offset:.3f} mm"),
        ]
        if window is not None:
            near, at, where = _least(decay.sel(rpm=slice(*window)), case_dims)
            band, band_at, band_where = _least(
                failed["body_band_decay_rate"].sel(failure=failure, rpm=slice(*window)), case_dims)
            rows += [
                dict(id=f"failures.{failure}.coalescence_decay_rate", failure=failure,
                     finding=f"least-stable decay rate within {window[0]:g}-{window[1]:g} RPM", value=near,
                     unit="s-1", note=f"at {at:g} RPM, {_case_label(failed, where)} (the baseline's unstable "
                                      "range widened by 100 RPM)"),
                dict(id=f"failures.{failure}.body_band_decay_rate", failure=failure,
                     finding=f"least-stable decay rate of the modes below {failed.attrs['body_band_hz']:g} Hz "
                             f"within {window[0]:g}-{window[1]:g} RPM", value=band, unit="s-1",
                     note=f"at {band_at:g} RPM, {_case_label(failed, band_where)} (body and regressing modes)"),
            ]
            if "none" in failed["failure"]:
                share, where = _retained(failed, failure, window, case_dims)
                rows.append(dict(id=f"failures.{failure}.retained_gain", failure=failure,
                                 finding="smallest share of the absorbers' gain in the body-band margin retained",
                                 value=share, unit="1",
                                 note=f"{_case_label(failed, where)}; (failed - baseline) / (working - baseline) of "
                                      f"the least body-band decay rate within {window[0]:g}-{window[1]:g} RPM"))
        if "none" in failed["failure"]:
            drop = failed["decay_rate"].sel(failure="none") - decay
            span = "" if window is None else f" within {window[0]:g}-{window[1]:g} RPM"
            value, at, where = _least(-drop if window is None else -drop.sel(rpm=slice(*window)), case_dims)
            rows.append(dict(id=f"failures.{failure}.largest_drop", failure=failure,
                             finding="largest drop of the least-stable decay rate against all absorbers working"
                                     + span, value=-value, unit="s-1",
                             note=f"at {at:g} RPM, {_case_label(failed, where)}"))
    if spread is not None:
        n = spread.sizes["sample"]
        near_divergence = spread["divergence_rpm"] - spread["rpm_at_worst"] < 20.0
        case = ", ".join(f"{k} = {float(spread[k]):g}" for k in ("a", "zeta_a", "alpha_m"))
        for i, sigma in enumerate(spread["spread"].values):
            q = spread["worst_decay_rate_quantile"].isel(spread=i)
            rows.append(dict(
                id=f"spread.{sigma:g}.probability_unstable", failure="none",
                finding=f"probability of instability, spread sigma = {sigma:.1%}",
                value=float(spread["probability_unstable"][i]), unit="1",
                note=f"{case}; {int(spread['unstable'].isel(spread=i).sum())}/{n} samples, "
                     f"{spread['rpm'].values[0]:g}-{spread['rpm'].values[-1]:g} RPM; "
                     f"{spread.attrs['confidence']:.0%} Wilson interval "
                     f"{float(spread['probability_unstable_low'][i]):.3f}-"
                     f"{float(spread['probability_unstable_high'][i]):.3f}; worst decay rate 5/50/95 % quantiles "
                     + "/".join(f"{float(v):.3f}" for v in q.values) + " 1/s; lowest absorber divergence speed "
                     f"{float(spread['divergence_rpm'].isel(spread=i).min()):.0f} RPM, "
                     f"{int(near_divergence.isel(spread=i).sum())} samples worst within 20 RPM below their "
                     "divergence speed"))
    return findings_frame(rows, ["id", "failure", "finding", "value", "unit", "note"])
