"""Rotor-body ground resonance with radial absorbers (thesis Ch. 3): batched RPM sweeps.

The 8 x 8 multiblade matrices are evaluated by :mod:`rotorabs.models.generated.ground_resonance`,
numpy code generated from :mod:`rotorabs.derivations.ground_resonance` (the single source of the
model), in ``q = [beta_1c, beta_1s, zeta_1c, zeta_1s, x_1c,
x_1s, alpha_x, alpha_y]``; nondimensional time ``psi = Omega t``, lengths by ``R - e``.
Eigenvalues ``s`` are in 1/rev; dimensional values are ``s Omega`` (1/s), fixed-frame
modal frequencies ``Im(s) Omega / (2 pi)`` in Hz, decay rates ``-Re(s) Omega`` in 1/s
(positive = decaying).

Rotor data
----------
``rotor`` is the plain dict of a rotor file (``rotorabs/rotors/*.yaml`` or a user's: either the whole
file with its ``parameters`` block or a ``{name: value}`` dict), SI units as in the file.
Derived quantities (:func:`rotor_parameters`):

* uniform blade from the hinge to the tip carrying ``I_beta``: ``S* = 1.5`` unless
  given; the blade mass ``M_b`` (for the hub-translation inertia) from the file unless
  given (the mass beyond the uniform part sits at the hinge);
* ``nu_beta^2 = 1 + e S* + (omega_beta0 / Omega)^2``,
  ``nu_zeta^2 = e S* + (omega_zeta0 / Omega)^2`` with the non-rotating frequencies;
* lag damper ``c_zeta = 2 zeta_L I_beta omega_zeta0`` (damping ratio referred to the
  non-rotating lag frequency), so ``c_zeta / (I_beta Omega) = 2 zeta_L omega_zeta0 / Omega``;
* body: ``K = I (2 pi f)^2``, ``C = 2 zeta I (2 pi f)`` from the Table C-1 inertias,
  frequencies and damping ratios.

Absorber tuning (thesis Eq. 3.84)
---------------------------------
The spring ``k_a`` is fixed by tuning ``alpha_f = 1`` at ``tuning_rpm``:
``k_a / m_a = omega_zeta(Omega_t)^2 + Omega_t^2``. At any other speed
``omega_a^2 = k_a / m_a - Omega^2`` and ``alpha_f = omega_a / omega_zeta(Omega)``.
``zeta_a`` is held constant over the sweep (the thesis' matrices use ``zeta_a`` as the
parameter). When ``Omega^2 > k_a / m_a`` the spring can no longer hold the absorber
against the centrifugal force (static divergence, ``omega_a^2 < 0``): those points
are flagged in ``diverged`` and their modal results are NaN.

Mode labels
-----------
Modes are tracked along the RPM sweep by eigenvector correlation
(:func:`rotorabs.linear.track_modes`); each tracked branch is then named once, at the
sweep point nearest ``label_rpm`` (default 500 RPM, where the regressing lag, the body
modes and the absorber (``alpha_f ~ 1.4``) are well separated), by a unique greedy
assignment on the kinetic-energy participation of the coordinate groups flap
``[beta_1c, beta_1s]`` (two labels), lag ``[zeta_1c, zeta_1s]`` (two), absorber
``[x_1c, x_1s]`` (two), roll ``[alpha_x]`` and pitch ``[alpha_y]``. Of the two modes of
a cyclic pair the one with the higher fixed-frame frequency there is the progressing
mode (``1 + nu``), the other the regressing mode (``|1 - nu|``). A label therefore
follows a continuous branch through coalescences and veerings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs.linear import energy_participation, greedy_assignment, modal_analysis, track_modes
from rotorabs.models.generated import ground_resonance as generated
from rotorabs.models.generated.ground_resonance import PARAMETERS

COORDINATES = generated.COORDINATES
"""Fixed-frame coordinates, in matrix order."""

MODES = ("regressing_flap", "progressing_flap", "regressing_lag", "progressing_lag",
         "regressing_absorber", "progressing_absorber", "body_roll", "body_pitch")
"""Mode labels, in the order of the mode axis of :class:`SweepResult`."""

_GROUPS = ([0, 1], [0, 1], [2, 3], [2, 3], [4, 5], [4, 5], [6], [7])
_ABSORBER_WEIGHT_FLOOR = 1e-6
"""Energy weight given to the absorber coordinates when ``alpha_m = 0`` (no absorber)."""


def rotor_values(rotor):
    """``{name: value}`` from a rotor file dict (with or without its ``parameters`` block)."""
    params = rotor.get("parameters", rotor)
    return {k: (v["value"] if isinstance(v, dict) else v) for k, v in params.items()}


def uniform_blade_flap_inertia(rotor):
    """Flap inertia about the hinge (kg m^2) a uniform blade of the rotor file's mass ``M_b`` (kg) from
    the hinge ``e`` to the tip ``R`` (m) would have: ``M_b (R - e)^2 / 3`` (``rotor`` as in :func:`rotor_values`)."""
    r = rotor_values(rotor)
    return r["blade_mass"] * (r["radius"] - r["hinge_offset"]) ** 2 / 3


def rotor_parameters(rotor, rpm, *, s_beta_star=None, blade_mass=None):
    """Nondimensional rotor and body parameters at the rotor speeds ``rpm`` (RPM array).

    Returns a dict keyed by the names in :data:`PARAMETERS` (without the absorber
    ones ``a, zeta_a, alpha_m, alpha_f``), arrays of the shape of ``rpm`` or scalars.
    ``s_beta_star`` overrides ``S* = S_beta (R - e) / I_beta`` (default 1.5, uniform
    blade); ``blade_mass`` overrides ``M_b`` in kg (default: the rotor file's).
    """
    r = rotor_values(rotor)
    omega = np.asarray(rpm, dtype=float) * np.pi / 30
    span = r["radius"] - r["hinge_offset"]
    i_beta = r["flap_inertia"]
    s_star = 1.5 if s_beta_star is None else s_beta_star
    m_b = r["blade_mass"] if blade_mass is None else blade_mass
    e = r["hinge_offset"] / span
    w_beta0 = 2 * np.pi * r["flap_frequency_nonrotating"]
    w_zeta0 = 2 * np.pi * r["lag_frequency_nonrotating"]
    scale = r["n_blades"] * i_beta / 2

    def body(axis):
        inertia = r[f"body_{axis}_inertia"]
        w = 2 * np.pi * r[f"body_{axis}_frequency"]
        return (inertia / scale, 2 * r[f"body_{axis}_damping"] * inertia * w / (scale * omega),
                inertia * w**2 / (scale * omega**2))

    i_x, c_x, k_x = body("roll")
    i_y, c_y, k_y = body("pitch")
    return {
        "nu_beta": np.sqrt(1 + e * s_star + (w_beta0 / omega) ** 2),
        "nu_zeta": np.sqrt(e * s_star + (w_zeta0 / omega) ** 2),
        "c_zeta": 2 * r["lag_damping"] * w_zeta0 / omega,
        "e": e,
        "h": r["hub_height"] / span,
        "s_beta": s_star,
        "m_b": m_b * span**2 / i_beta,
        "beta_0": r["precone"],
        "gamma": r["lock_number"],
        "theta_0": r["collective_pitch"],
        "lambda_i": r["inflow_ratio"],
        "cd_a": r["profile_drag"] / r["lift_curve_slope"],
        "i_x": i_x, "i_y": i_y, "c_x": c_x, "c_y": c_y, "k_x": k_x, "k_y": k_y,
    }


def lag_frequency(rotor, rpm, *, s_beta_star=None):
    """Rotating lag frequency ``omega_zeta`` in rad/s (thesis Section 3.5), shape of ``rpm``."""
    p = rotor_parameters(rotor, rpm, s_beta_star=s_beta_star)
    return p["nu_zeta"] * np.asarray(rpm, dtype=float) * np.pi / 30


def absorber_frequency_ratio(rotor, rpm, tuning_rpm=750.0, *, s_beta_star=None):
    """``alpha_f(Omega)`` for an absorber tuned to ``alpha_f = 1`` at ``tuning_rpm`` (Eq. 3.84).

    Returns ``(alpha_f, diverged)``: ``alpha_f = omega_a / omega_zeta`` (NaN where
    diverged) and the boolean static-divergence flag ``Omega^2 >= k_a / m_a``.
    """
    omega = np.asarray(rpm, dtype=float) * np.pi / 30
    omega_t = tuning_rpm * np.pi / 30
    ka_ma = lag_frequency(rotor, tuning_rpm, s_beta_star=s_beta_star) ** 2 + omega_t**2
    wa2 = ka_ma - omega**2
    diverged = wa2 <= 0
    alpha_f = np.sqrt(np.where(diverged, np.nan, wa2)) / lag_frequency(
        rotor, rpm, s_beta_star=s_beta_star)
    return alpha_f, diverged


def divergence_rpm(rotor, tuning_rpm=750.0, *, s_beta_star=None):
    """Rotor speed (RPM) above which the tuned absorber diverges statically, ``sqrt(k_a/m_a)``."""
    omega_t = tuning_rpm * np.pi / 30
    ka_ma = lag_frequency(rotor, tuning_rpm, s_beta_star=s_beta_star) ** 2 + omega_t**2
    return float(np.sqrt(ka_ma) * 30 / np.pi)


def _args(params):
    return tuple(params[p] for p in PARAMETERS)


def matrices(params):
    """Nondimensional 8 x 8 ``M, C, K`` for a dict of all :data:`PARAMETERS` (broadcast)."""
    out = generated.evaluate(*_args(params))
    return out["M"], out["C"], out["K"]


def energy_weights(params):
    """Kinetic-energy weights of :data:`COORDINATES` (units ``N_b I_beta Omega^2 / 2``)."""
    return generated.evaluate(*_args(params))["energy_weights"][..., 0]


def rotating_matrices(params, psi, n_blades):
    """Periodic rotating-frame matrices of all ``N_b`` blades on the body (no MBC).

    State ``[beta_1..beta_N, zeta_1..zeta_N, x_1..x_N, alpha_x, alpha_y]``, blade ``i``
    at ``psi + 2 pi i / N_b``; blade rows as in
    :func:`rotorabs.derivations.ground_resonance.derive_blade`, body rows
    ``(2 / N_b) sum_i`` (blade loads) plus the body's own terms, i.e. divided by
    ``N_b I_beta Omega^2 / 2`` as the multiblade body equations. Returns ``M, C, K``
    of shape ``(..., 3 N_b + 2, 3 N_b + 2)`` for a scalar ``psi``.
    """
    nb, n = n_blades, 3 * n_blades + 2
    args = _args(params)
    shape = np.broadcast(*args).shape
    out = [np.zeros(shape + (n, n)) for _ in range(3)]
    body = {0: ("i_x", "i_y"), 1: ("c_x", "c_y"), 2: ("k_x", "k_y")}
    for i in range(nb):
        psi_i = psi + 2 * np.pi * i / nb
        blades = generated.evaluate_blade(*args, psi_i)
        for mat, key in zip(out, ("M", "C", "K"), strict=True):
            blade = blades[key]
            rows = [i, nb + i, 2 * nb + i, 3 * nb, 3 * nb + 1]
            for r_loc, r_glob in enumerate(rows):
                scale = 2 / nb if r_loc >= 3 else 1.0
                for c_loc, c_glob in enumerate(rows):
                    mat[..., r_glob, c_glob] += scale * blade[..., r_loc, c_loc]
    for mat, (kx, ky) in zip(out, body.values(), strict=True):
        mat[..., 3 * nb, 3 * nb] += params[kx]
        mat[..., 3 * nb + 1, 3 * nb + 1] += params[ky]
    return tuple(out)


@dataclass(frozen=True)
class SweepResult:
    """Modal results of RPM sweeps; arrays ``(..., n_rpm[, 8])``, mode axis = :data:`MODES`.

    Attributes
    ----------
    rpm : (n_rpm,) rotor speed, RPM.
    eigenvalues : complex, 1/rev (nondimensional ``s``).
    frequency_hz : fixed-frame modal frequency ``Im(s) Omega / 2 pi``, Hz.
    decay_rate : ``-Re(s) Omega``, 1/s (negative = unstable).
    damping_ratio : ``-Re(s) / |s|``.
    participation : (..., n_rpm, 8 coordinates, 8 modes) kinetic-energy shares.
    alpha_f : absorber / lag frequency ratio (NaN where diverged or no absorber).
    nu_zeta : (n_rpm,) rotating lag frequency, /rev.
    diverged : bool, absorber statically diverged (``Omega^2 >= k_a / m_a``).
    has_absorber : bool ``(...)``, ``alpha_m > 0``; without it the absorber modes are
        the decoupled massless-absorber limit and carry no meaning.
    divergence_rpm : float, static divergence speed of the tuned absorber.
    label_rpm : float, sweep point at which the branches were named.
    """

    rpm: np.ndarray
    eigenvalues: np.ndarray
    frequency_hz: np.ndarray
    decay_rate: np.ndarray
    damping_ratio: np.ndarray
    participation: np.ndarray
    alpha_f: np.ndarray
    nu_zeta: np.ndarray
    diverged: np.ndarray
    has_absorber: np.ndarray
    divergence_rpm: float
    label_rpm: float

    def mode(self, label):
        """Index of ``label`` on the mode axis."""
        return MODES.index(label)


def sweep(rotor, rpm, a=0.0, zeta_a=0.0, alpha_m=0.0, *, tuning_rpm=750.0, label_rpm=500.0,
          s_beta_star=None, blade_mass=None):
    """Modal RPM sweeps of the rotor-body system, batched over absorber cases.

    Parameters
    ----------
    rotor : dict, rotor file (see module docstring).
    rpm : (n_rpm,) ascending rotor speeds, RPM.
    a, zeta_a, alpha_m : absorber distance from the hinge / (R - e), damping ratio,
        mass ratio (``3 alpha_m = m_a (R - e)^2 / I_beta``); arrays broadcast to the
        case shape ``(...)``; ``alpha_m = 0`` is the baseline without absorber.
    tuning_rpm : rotor speed where ``alpha_f = 1`` (thesis: 750 RPM).
    label_rpm : rotor speed at which the tracked branches are named.
    s_beta_star, blade_mass : overrides for the blade mass distribution (sensitivity).

    Returns
    -------
    SweepResult with arrays of shape ``(..., n_rpm, 8)``.
    """
    rpm = np.asarray(rpm, dtype=float)
    if np.any(np.diff(rpm) <= 0):
        raise ValueError("rpm must be strictly ascending")
    a, zeta_a, alpha_m = (np.asarray(v, dtype=float)[..., None] for v in (a, zeta_a, alpha_m))
    params = rotor_parameters(rotor, rpm, s_beta_star=s_beta_star, blade_mass=blade_mass)
    alpha_f, diverged = absorber_frequency_ratio(rotor, rpm, tuning_rpm, s_beta_star=s_beta_star)
    has_abs = np.broadcast_to(alpha_m > 0, np.broadcast(a, zeta_a, alpha_m).shape)
    # clip the diverged points to a finite absorber so that tracking sees no NaN;
    # their results are masked below
    params.update(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=np.nan_to_num(alpha_f, nan=0.0))
    shape = np.broadcast(*_args(params)).shape
    params = {k: np.broadcast_to(v, shape) for k, v in params.items()}
    M, C, K = matrices(params)
    weights = energy_weights(params).copy()
    weights[..., 4:6] = np.maximum(weights[..., 4:6], _ABSORBER_WEIGHT_FLOOR)

    modes = track_modes(modal_analysis(M, C, K), axis=len(shape) - 1)
    part = energy_participation(modes.eigenvectors, weights)
    # name each branch at the reference speed, then keep the names along the sweep
    k_ref = int(np.argmin(np.abs(rpm - label_rpm)))
    share = np.stack([part[..., k_ref, g, :].sum(axis=-2) for g in _GROUPS], axis=-2)
    col = greedy_assignment(share)
    freq_ref = np.take_along_axis(modes.eigenvalues[..., k_ref, :].imag, col, axis=-1)
    for j in (0, 2, 4):  # regressing = lower frequency of each cyclic pair
        swap = freq_ref[..., j] > freq_ref[..., j + 1]
        lo, hi = col[..., j].copy(), col[..., j + 1].copy()
        col[..., j], col[..., j + 1] = np.where(swap, hi, lo), np.where(swap, lo, hi)
    order = np.broadcast_to(col[..., None, :], modes.eigenvalues.shape)
    modes = modes.reorder(order)
    part = np.take_along_axis(part, order[..., None, :], axis=-1)

    s = np.where(np.broadcast_to(diverged & has_abs, shape)[..., None], np.nan, modes.eigenvalues)
    omega = rpm * np.pi / 30
    return SweepResult(
        rpm=rpm,
        eigenvalues=s,
        frequency_hz=s.imag * omega[:, None] / (2 * np.pi),
        decay_rate=-s.real * omega[:, None],
        damping_ratio=-s.real / np.abs(s),
        participation=part,
        alpha_f=np.where(has_abs, alpha_f, np.nan),
        nu_zeta=params["nu_zeta"][(0,) * (len(shape) - 1)],
        diverged=np.broadcast_to(diverged, shape) & has_abs,
        has_absorber=has_abs[..., 0],
        divergence_rpm=divergence_rpm(rotor, tuning_rpm, s_beta_star=s_beta_star),
        label_rpm=float(rpm[k_ref]),
    )
