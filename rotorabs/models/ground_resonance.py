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

Dissimilar blades (Floquet, Hill)
---------------------------------
:func:`rotating_matrices` assembles the periodic rotating-frame equations of all blades on the
body (no multiblade transformation) from the generated single-blade equations; every blade may
have its own blade and absorber parameters (``blades``, a trailing blade axis) and its absorber
may be locked to the blade (``locked``: no absorber degree of freedom, the mass kept at its
station). With identical blades the system is the 8 x 8 one plus the collective (and, for even
``N_b``, differential) modes. :func:`floquet_stability` gives the fixed-frame Floquet exponents
of a whole batch (rotor speeds x cases) from one stacked RK4 integration per step count, the
count chosen per point by step doubling; :func:`hill_stability` the Hill (harmonic-balance)
exponents of the multiblade system. Exponents are in 1/rev (times ``Omega`` for 1/s).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs import floquet, hill, mbc
from rotorabs.linear import energy_participation, greedy_assignment, modal_analysis, state_matrix, track_modes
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


def _spring_rate(rotor, tuning_rpm, tuned_ratio, s_beta_star):
    """``k_a / m_a`` (1/s^2) of the spring that gives ``alpha_f = tuned_ratio`` at ``tuning_rpm`` (Eq. 3.84)."""
    omega_t = tuning_rpm * np.pi / 30
    return (np.asarray(tuned_ratio, dtype=float) * lag_frequency(rotor, tuning_rpm, s_beta_star=s_beta_star)) ** 2 \
        + omega_t**2


def absorber_frequency_ratio(rotor, rpm, tuning_rpm=750.0, *, s_beta_star=None, tuned_ratio=1.0):
    """``alpha_f(Omega)`` for an absorber tuned to ``alpha_f = 1`` at ``tuning_rpm`` (Eq. 3.84).

    Returns ``(alpha_f, diverged)``: ``alpha_f = omega_a / omega_zeta`` (NaN where
    diverged) and the boolean static-divergence flag ``Omega^2 >= k_a / m_a``.
    ``tuned_ratio`` (array broadcasting against ``rpm``): the spring gives ``alpha_f = tuned_ratio``
    at ``tuning_rpm`` instead of 1 (a mistuned absorber).
    """
    omega = np.asarray(rpm, dtype=float) * np.pi / 30
    wa2 = _spring_rate(rotor, tuning_rpm, tuned_ratio, s_beta_star) - omega**2
    diverged = wa2 <= 0
    alpha_f = np.sqrt(np.where(diverged, np.nan, wa2)) / lag_frequency(
        rotor, rpm, s_beta_star=s_beta_star)
    return alpha_f, diverged


def divergence_rpm(rotor, tuning_rpm=750.0, *, s_beta_star=None, tuned_ratio=1.0):
    """Rotor speed (RPM) above which the tuned absorber diverges statically, ``sqrt(k_a/m_a)``
    (an array of the shape of ``tuned_ratio``, see :func:`absorber_frequency_ratio`, when that is one)."""
    value = np.sqrt(_spring_rate(rotor, tuning_rpm, tuned_ratio, s_beta_star)) * 30 / np.pi
    return float(value) if np.ndim(value) == 0 else value


def _args(params):
    return tuple(params[p] for p in PARAMETERS)


def matrices(params):
    """Nondimensional 8 x 8 ``M, C, K`` for a dict of all :data:`PARAMETERS` (broadcast)."""
    out = generated.evaluate(*_args(params))
    return out["M"], out["C"], out["K"]


def energy_weights(params):
    """Kinetic-energy weights of :data:`COORDINATES` (units ``N_b I_beta Omega^2 / 2``)."""
    return generated.evaluate(*_args(params))["energy_weights"][..., 0]


BLADE_PARAMETERS = ("a", "zeta_a", "alpha_m", "alpha_f", "nu_beta", "nu_zeta", "c_zeta", "e", "s_beta", "m_b",
                    "beta_0", "gamma", "theta_0", "cd_a")
"""Parameters that may differ from blade to blade in :func:`rotating_matrices` (``blades``).

The others (hub height, inflow, body) belong to the rotor as a whole. Every blade's equations
keep the common normalisation (``I_beta``, ``R - e`` of the nominal blade), so a blade's own
values are its properties in those units, e.g. ``alpha_m`` its own absorber mass.
"""

LOCKED_ABSORBER = (1.0, 3.0, 2.0)
"""``M, C, K`` diagonal entries of a locked absorber's placeholder equation ``x'' + 3 x' + 2 x = 0``.

A locked absorber (:func:`rotating_matrices`, ``locked``) has no degree of freedom: ``x = 0`` on
the blade, whose rows keep the absorber mass at its station. Its row and column are replaced by
this decoupled equation, so the state keeps its size across a batch; the system is block
diagonal, its two extra exponents have the real parts -1 and -2 per rev exactly (the fixed-frame
mapping may shift their imaginary parts by whole harmonics) and the others are those of the
reduced system.
"""


def _blade_arguments(params, blades, n_blades):
    """Arguments of the generated blade function with a trailing blade axis ``(..., N_b)``."""
    blades = blades or {}
    unknown = set(blades) - set(BLADE_PARAMETERS)
    if unknown:
        raise ValueError(f"not blade parameters: {sorted(unknown)} (see BLADE_PARAMETERS)")
    args = []
    for name in PARAMETERS:
        if name in blades:
            value = np.asarray(blades[name], dtype=float)
            if value.shape[-1:] != (n_blades,):
                raise ValueError(f"blades[{name!r}] needs a trailing axis of length {n_blades}")
        else:
            value = np.asarray(params[name], dtype=float)[..., None]
        args.append(value)
    return args


def rotating_matrices(params, psi, n_blades, blades=None, locked=None):
    """Periodic rotating-frame matrices of all ``N_b`` blades on the body (no MBC).

    State ``[beta_1..beta_N, zeta_1..zeta_N, x_1..x_N, alpha_x, alpha_y]``, blade ``i``
    at ``psi + 2 pi i / N_b``; blade rows as in
    :func:`rotorabs.derivations.ground_resonance.derive_blade`, body rows
    ``(2 / N_b) sum_i`` (blade loads) plus the body's own terms, i.e. divided by
    ``N_b I_beta Omega^2 / 2`` as the multiblade body equations.

    Parameters
    ----------
    params : dict of all :data:`PARAMETERS`, arrays broadcasting to a batch ``(...)``.
    psi : azimuth of blade 0 (rad), broadcasting against the batch (e.g. a trailing axis
        of azimuths for a block of Runge-Kutta nodes).
    n_blades : number of blades ``N_b``.
    blades : optional dict ``{name: array (..., N_b)}`` of :data:`BLADE_PARAMETERS` that differ
        from blade to blade (trailing blade axis); they replace ``params[name]``.
    locked : optional bool array ``(..., N_b)``: the absorber of that blade is locked to the blade
        at its station ``a`` (no absorber degree of freedom; see :data:`LOCKED_ABSORBER`).

    Returns ``M, C, K`` of shape ``(..., 3 N_b + 2, 3 N_b + 2)``, the batch being the broadcast
    of the parameters, ``psi`` and the per-blade arrays without their blade axis. With identical
    blades and nothing locked the result is that of the blade-by-blade assembly.
    """
    nb, n = n_blades, 3 * n_blades + 2
    args = _blade_arguments(params, blades, nb)
    azimuth = np.asarray(psi, dtype=float)[..., None] + 2 * np.pi * np.arange(nb) / nb
    blade = generated.evaluate_blade(*args, azimuth)  # (..., N_b, 5, 5)
    shape = blade["M"].shape[:-3]
    own = np.arange(nb)[:, None] + nb * np.arange(3)  # (N_b, 3): beta_i, zeta_i, x_i
    body = slice(3 * nb, n)
    out = []
    for key, (kx, ky) in (("M", ("i_x", "i_y")), ("C", ("c_x", "c_y")), ("K", ("k_x", "k_y"))):
        b = blade[key]
        mat = np.zeros(shape + (n, n))
        mat[..., own[:, :, None], own[:, None, :]] = b[..., :3, :3]
        mat[..., own, body] = b[..., :3, 3:]
        mat[..., body, own] = np.moveaxis(b[..., 3:, :3], -3, -2) * (2 / nb)
        for i in range(nb):  # the body rows add up blade by blade
            mat[..., body, body] += (2 / nb) * b[..., i, 3:, 3:]
        mat[..., 3 * nb, 3 * nb] += params[kx]
        mat[..., 3 * nb + 1, 3 * nb + 1] += params[ky]
        out.append(mat)
    if locked is not None:
        _lock_absorbers(out, np.broadcast_to(np.asarray(locked, dtype=bool), shape + (nb,)))
    return tuple(out)


def _lock_absorbers(matrices_, locked):
    """Replace the row and column of each locked absorber by :data:`LOCKED_ABSORBER` (in place)."""
    nb = locked.shape[-1]
    for i in range(nb):
        j, mask = 2 * nb + i, locked[..., i, None]
        for mat, diagonal in zip(matrices_, LOCKED_ABSORBER, strict=True):
            mat[..., j, :] = np.where(mask, 0.0, mat[..., j, :])
            mat[..., :, j] = np.where(mask, 0.0, mat[..., :, j])
            mat[..., j, j] = np.where(mask[..., 0], diagonal, mat[..., j, j])


def rotating_state_matrix(params, psi, n_blades, blades=None, locked=None):
    """State matrix ``A(psi)`` (1/rev) of the rotating-frame system, state ``[q, dq/dpsi]``.

    ``q`` and the arguments as in :func:`rotating_matrices`; ``A = [[0, I], [-M^-1 K, -M^-1 C]]``,
    shape ``(..., 6 N_b + 4, 6 N_b + 4)``.
    """
    return _state_matrix(*rotating_matrices(params, psi, n_blades, blades, locked))


def _state_matrix(M, C, K):
    """``[[0, I], [-M^-1 K, -M^-1 C]]`` for the rotating-frame matrices (:func:`_solve_arrow`)."""
    n = M.shape[-1]
    A = np.zeros(M.shape[:-2] + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    _solve_arrow(M, -np.concatenate([K, C], axis=-1), A[..., n:, :])
    return A


def _state_rows(M, C, K):
    """Lower rows ``-M^-1 [K, C]`` of the rotating-frame state matrix (:func:`_state_matrix`), ``(..., n, 2n)``."""
    n = M.shape[-1]
    rhs, out = np.empty(M.shape[:-1] + (2 * n,)), np.empty(M.shape[:-1] + (2 * n,))
    np.negative(K, out=rhs[..., :n])
    np.negative(C, out=rhs[..., n:])
    _solve_arrow(M, rhs, out)
    return out


def _solve_arrow(M, rhs, out):
    """``out = M^-1 rhs`` for the rotating-frame mass matrix, whose blade rows couple only through the body.

    ``M = [[D, B], [E, H]]``: ``D`` diagonal (blade and absorber inertias; the blades are
    inertially coupled only through the two body angles), ``B`` and ``E`` the blade-body
    couplings, ``H`` the 2 x 2 body block. With ``G = D^-1 B`` and ``S = H - E G``:
    ``X_body = S^-1 (R_body - E D^-1 R_blade)``, ``X_blade = D^-1 R_blade - G X_body``.
    """
    nb = M.shape[-1] - 2
    d_inverse = 1 / np.diagonal(M[..., :nb, :nb], axis1=-2, axis2=-1)[..., None]
    E = M[..., nb:, :nb]
    G = M[..., :nb, nb:] * d_inverse
    S = M[..., nb:, nb:] - E @ G
    x_blade, x_body, x0, x1 = out[..., :nb, :], out[..., nb:, :], out[..., nb, :], out[..., nb + 1, :]
    np.multiply(rhs[..., :nb, :], d_inverse, out=x_blade)
    y = rhs[..., nb:, :] - E @ x_blade
    s00, s01, s10, s11 = (S[..., i, j, None] for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)))
    det = s00 * s11 - s01 * s10
    x0[...] = (s11 * y[..., 0, :] - s01 * y[..., 1, :]) / det
    x1[...] = (s00 * y[..., 1, :] - s10 * y[..., 0, :]) / det
    x_blade -= G @ x_body


def fixed_frame_state_transform(psi, n_blades):
    """``F(psi)`` taking the rotating state ``[q, dq/dpsi]`` to the multiblade state ``[z, dz/dpsi]``.

    ``q = T z`` with the multiblade transformation (:func:`rotorabs.mbc.transform`) of each blade
    coordinate group (``beta``, ``zeta``, ``x``) and the identity on the body angles;
    ``dq/dpsi = T dz/dpsi + T' z``, so ``F = [[T^-1, 0], [-T^-1 T' T^-1, T^-1]]``. ``z`` is
    ``[beta_<k>, zeta_<k>, x_<k> for k in mbc.fixed_names(N_b)] + [alpha_x, alpha_y]``; shape
    ``psi.shape + (6 N_b + 4,) * 2``.
    """
    return mbc.state_transform(psi, n_blades, 3, 2)


def multiblade_state_matrix(params, psi, n_blades, blades=None, locked=None):
    """State matrix (1/rev) of the multiblade system at ``psi`` (state ``[z, dz/dpsi]``, ``z`` as in
    :func:`fixed_frame_state_transform`): constant for identical blades, periodic (``2 pi``) otherwise."""
    M, C, K = rotating_matrices(params, psi, n_blades, blades, locked)
    return state_matrix(*mbc.to_fixed_frame(M, C, K, psi, n_blades, 3))


HARMONICS = 2
"""Highest harmonic of ``psi`` in the rotating-frame ``M, C, K`` (the blade equations are trigonometric
polynomials of degree 2 in the blade azimuth, :func:`rotorabs.derivations.ground_resonance.derive`)."""


def _harmonic_basis(psi):
    """``[1, cos psi ... cos H psi, sin psi ... sin H psi]`` (``H``: :data:`HARMONICS`), ``psi.shape + (2H + 1,)``."""
    k = np.arange(1, HARMONICS + 1)
    angle = np.asarray(psi, dtype=float)[..., None] * k
    return np.concatenate([np.ones(angle.shape[:-1] + (1,)), np.cos(angle), np.sin(angle)], axis=-1)


@dataclass(frozen=True)
class _Periodic:
    """Rotating-frame ``M, C, K`` of a batch ``(P,)`` as Fourier coefficients in ``psi``, ``(P, 2H + 1, 3, n, n)``.

    The coefficients come from the matrices at ``2H + 1`` equally spaced azimuths (exact for the
    degree-``H`` trigonometric polynomials); evaluating them at a block of azimuths is one matrix
    product instead of the generated code per azimuth.
    """

    coefficients: np.ndarray
    n_blades: int

    @classmethod
    def of(cls, params, blades, locked, n_blades):
        """From flattened parameters ``(P,)``, per-blade ``(P, N_b)`` and ``locked`` ``(P, N_b)``."""
        count = 2 * HARMONICS + 1
        psi = 2 * np.pi * np.arange(count) / count
        mats = rotating_matrices({k: v[:, None] for k, v in params.items()}, psi, n_blades,
                                 {k: v[:, None, :] for k, v in blades.items()}, locked[:, None, :])
        samples = np.stack(mats, axis=-3)  # (P, azimuth, 3, n, n)
        weights = np.linalg.inv(_harmonic_basis(psi))  # exact interpolation of the harmonics
        system = cls(np.einsum("kj,pj...->pk...", weights, samples), n_blades)
        check = 1.0  # an azimuth between the samples: the matrices must have no higher harmonic
        direct = np.stack(rotating_matrices(params, check, n_blades, blades, locked), axis=-3)
        if not np.allclose(np.stack(system.matrices(np.array([check])), axis=-3)[:, 0], direct,
                           rtol=1e-10, atol=1e-10 * np.abs(direct).max()):
            raise RuntimeError(f"rotating-frame matrices with harmonics above {HARMONICS} in psi")
        return system

    def subset(self, index):
        """The batch points ``index``."""
        return _Periodic(self.coefficients[index], self.n_blades)

    @property
    def size(self):
        """Number of batch points."""
        return self.coefficients.shape[0]

    def matrices(self, psi):
        """``M, C, K`` at the azimuths ``psi`` (1-D, ``m``), each ``(P, m, n, n)``."""
        coefficients = self.coefficients
        flat = coefficients.reshape(coefficients.shape[:2] + (-1,))
        values = (_harmonic_basis(psi) @ flat).reshape((self.size, np.size(psi)) + coefficients.shape[2:])
        return values[..., 0, :, :], values[..., 1, :, :], values[..., 2, :, :]

    def state_matrix(self, psi):
        """Rotating-frame ``A`` at the azimuths ``psi``, ``(P, m, 2n, 2n)``."""
        return _state_matrix(*self.matrices(psi))

    def state_rows(self, psi):
        """Lower rows ``-M^-1 [K, C]`` of the rotating-frame ``A`` at the azimuths ``psi``, ``(P, m, n, 2n)``."""
        return _state_rows(*self.matrices(psi))

    def multiblade_state_matrix(self, psi):
        """Multiblade ``A`` at the azimuths ``psi``, ``(P, m, 2n, 2n)``."""
        return state_matrix(*mbc.to_fixed_frame(*self.matrices(psi), psi, self.n_blades, 3))


def _flatten(params, blades, locked, n_blades):
    """Parameters ``(P,)``, per-blade values and ``locked`` ``(P, N_b)`` of the broadcast batch, and its shape."""
    blades = blades or {}
    locked = np.zeros(n_blades, dtype=bool) if locked is None else np.asarray(locked, dtype=bool)
    shape = np.broadcast_shapes(*(np.shape(params[k]) for k in PARAMETERS),
                                *(np.shape(v)[:-1] for v in blades.values()), locked.shape[:-1])
    size = int(np.prod(shape, dtype=int))
    flat = {k: np.broadcast_to(np.asarray(params[k], dtype=float), shape).reshape(size) for k in PARAMETERS}
    per_blade = {k: np.broadcast_to(np.asarray(v, dtype=float), shape + (n_blades,)).reshape(size, n_blades)
                 for k, v in blades.items()}
    if not all(np.all(np.isfinite(v)) for v in (*flat.values(), *per_blade.values())):
        raise ValueError("parameters must be finite (mask diverged absorbers before the analysis)")
    return flat, per_blade, np.broadcast_to(locked, shape + (n_blades,)).reshape(size, n_blades), shape


@dataclass(frozen=True)
class FloquetResult:
    """Fixed-frame Floquet exponents of the rotating-frame system (:func:`floquet_stability`).

    Attributes
    ----------
    exponents : complex ``(..., 6 N_b + 4)``, 1/rev, sorted by decreasing real part: the Floquet
        exponents shifted to the multiblade harmonic that dominates each mode
        (:func:`rotorabs.floquet.fixed_frame_exponents`); for identical blades the eigenvalues of the
        constant multiblade system (the 8 x 8 system of :func:`matrices` plus the collective and
        differential modes). A locked absorber adds two with real parts -1 and -2 (:data:`LOCKED_ABSORBER`).
    dominance : ``(..., 6 N_b + 4)`` share of each mode's multiblade energy in that harmonic.
    error : ``(...)`` step-doubling estimate of the error of the largest real part, 1/rev.
    n_steps : ``(...)`` RK4 steps per revolution of the finer of the two integrations.
    """

    exponents: np.ndarray
    dominance: np.ndarray
    error: np.ndarray
    n_steps: np.ndarray


def _power_of_two(x):
    return (2 ** np.ceil(np.log2(x))).astype(int)


def _largest_real_part(phi):
    """Largest real part (1/rev) of the Floquet exponents from the monodromy ``phi[..., -1, :, :]``."""
    return np.log(np.abs(np.linalg.eigvals(phi[..., -1, :, :]))).max(axis=-1) / (2 * np.pi)


def floquet_stability(params, n_blades, blades=None, locked=None, *, tol=1e-7, step_rate=1.0, min_steps=16,
                      max_steps=8192, n_samples=16, block=128):
    """Fixed-frame Floquet exponents of the periodic rotating-frame system, batched, with step doubling.

    The monodromy over one revolution (``2 pi`` in ``psi``; the same period at every rotor speed,
    so a whole grid is one stacked RK4 integration, :func:`rotorabs.floquet.fundamental_matrix`;
    identical batch points are integrated once) starts at the power of two ``>= max(min_steps,
    2 pi |lambda| / step_rate)`` steps, ``|lambda|`` the spectral radius (1/rev) of ``A(0)``, and is
    doubled at the points where the step-doubling estimate ``|s_2n - s_n| / 15`` of the error of
    the largest real part exceeds ``tol`` (1/rev; an array broadcasting to the batch, e.g. a
    decay-rate tolerance in 1/s divided by ``Omega``).
    The fundamental matrices of the last two step counts are Richardson-extrapolated
    (:func:`rotorabs.floquet.richardson`) before the exponents are taken and mapped to the fixed
    frame (``n_samples`` azimuths per revolution, :func:`fixed_frame_state_transform`).

    Parameters
    ----------
    params, n_blades, blades, locked : as in :func:`rotating_matrices` (finite values).
    tol : error tolerance of the largest real part, 1/rev.
    step_rate : ``h |lambda|`` of the first step count.
    min_steps, max_steps : bounds of the step count; ``RuntimeError`` when ``max_steps`` is not enough.
        The first step count keeps ``h |lambda| <= step_rate`` whatever ``min_steps`` is; the floor of
        16 only saves the integrations a larger one would add where 16 steps already meet ``tol``.
    n_samples : azimuths per revolution of the frame mapping (a power of two ``<= min_steps``). It must
        exceed twice the highest multiblade harmonic that carries a mode's energy. For the three-bladed
        AFDD rotor with one failed absorber that is ``|k| = 4`` (every share beyond it below 1e-8, measured
        with 64 samples), so 16 resolves it and 8 aliases it; ``tests/test_beyond_failures.py`` checks the
        default against Hill's method.
    block : batch points integrated together (memory ``~ 4 block`` MB).

    Returns
    -------
    :class:`FloquetResult` with the batch shape of the broadcast arguments.
    """
    flat, per_blade, lock, shape = _flatten(params, blades, locked, n_blades)
    n = 2 * (3 * n_blades + 2)
    tol = np.broadcast_to(np.asarray(tol, dtype=float), shape).reshape(-1)
    # identical batch points (e.g. the same rotor in several cases) are integrated once
    rows = np.column_stack([*flat.values(), *per_blade.values(), lock, tol])
    _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    size = first.size
    out = FloquetResult(np.zeros((size, n), dtype=complex), np.zeros((size, n)), np.zeros(size),
                        np.zeros(size, dtype=int))
    for index in np.array_split(np.arange(size), -(-size // block)) if size else ():  # none: all diverged
        point = first[index]
        system = _Periodic.of({k: v[point] for k, v in flat.items()}, {k: v[point] for k, v in per_blade.items()},
                              lock[point], n_blades)
        radius = np.abs(np.linalg.eigvals(system.state_matrix(np.zeros(1))[:, 0])).max(axis=-1)
        start = np.maximum(min_steps, _power_of_two(2 * np.pi * radius / step_rate))
        _converge(system, index, start, tol[point], out, max_steps, n_samples)
    rank = np.argsort(-out.exponents.real, axis=-1, kind="stable")
    inverse = inverse.reshape(-1)
    return FloquetResult(*(np.take_along_axis(v, rank, axis=-1)[inverse].reshape(shape + (n,))
                           for v in (out.exponents, out.dominance)),
                         out.error[inverse].reshape(shape), out.n_steps[inverse].reshape(shape))


def _chunk(system):
    """Steps per evaluation of ``A`` for a block of ``system.size`` points (about 1024 node-points of ``A``)."""
    return int(np.clip(1024 // system.size, 2, 64))


def _fundamental(system, n_steps, n_samples):
    """Fundamental matrix of ``system`` (:class:`_Periodic`) at ``n_samples + 1`` azimuths, ``n_steps`` RK4 steps."""
    return floquet.fundamental_matrix(system.state_rows, 2 * np.pi, n_steps, n_samples, vectorised=True,
                                      chunk=_chunk(system), second_order=True)


def _fundamental_pair(system, n_steps, n_samples):
    """:func:`_fundamental` with ``n_steps`` and ``2 n_steps`` steps from one evaluation of ``A``."""
    return floquet.fundamental_pair(system.state_rows, 2 * np.pi, n_steps, n_samples, vectorised=True,
                                    chunk=max(1, _chunk(system) // 2), second_order=True)


def _converge(system, index, start, tol, out, max_steps, n_samples):
    """Step doubling for one block: each point from its own ``start`` until converged; results into ``out``.

    At each step count ``n`` the points starting there join (their ``n``- and ``2 n``-step
    integrations share the evaluations of ``A``, :func:`_fundamental_pair`), the points still
    active from ``n / 2`` are integrated with ``2 n`` steps (their ``n``-step result is the coarse
    one), the converged ones leave and the others keep the ``2 n`` result as their next coarse one.
    """
    n_steps = int(start.min())
    active = np.zeros(0, dtype=int)
    n = 2 * system.coefficients.shape[-1]
    coarse = np.zeros((0, n_samples + 1, n, n))
    while active.size or np.any(start >= n_steps):
        if 2 * n_steps > max_steps:
            raise RuntimeError(f"Floquet exponents not converged to the tolerance with {max_steps} steps")
        fine = _fundamental(system.subset(active), 2 * n_steps, n_samples) if active.size else coarse
        joining = np.flatnonzero(start == n_steps)
        if joining.size:
            pair = _fundamental_pair(system.subset(joining), n_steps, n_samples)
            coarse, fine = (np.concatenate([old, new]) for old, new in zip((coarse, fine), pair, strict=True))
            active = np.concatenate([active, joining])
        error = np.abs(_largest_real_part(fine) - _largest_real_part(coarse)) / 15
        done = error <= tol[active]
        if done.any():
            best, _ = floquet.richardson(coarse[done], fine[done])
            s, _, share = floquet.fixed_frame_exponents(
                best, 2 * np.pi, lambda psi: fixed_frame_state_transform(psi, system.n_blades))
            target = index[active[done]]
            out.exponents[target], out.dominance[target] = s, share
            out.error[target], out.n_steps[target] = error[done], 2 * n_steps
        active, coarse, n_steps = active[~done], fine[~done], 2 * n_steps


def hill_stability(params, n_blades, blades=None, locked=None, n_harmonics=4):
    """Fixed-frame exponents (1/rev) by Hill's method on the multiblade system, batched.

    The multiblade state matrix (:func:`multiblade_state_matrix`, periodic for dissimilar
    blades) is sampled over one revolution and the central-harmonic eigenvalues of its Hill
    matrix truncated at ``n_harmonics`` kept (:func:`rotorabs.hill.hill_exponents`). Arguments as
    in :func:`rotating_matrices`. Returns ``(exponents, central_share)`` of the batch shape plus
    ``(6 N_b + 4,)``, exponents sorted by decreasing real part.
    """
    flat, per_blade, lock, shape = _flatten(params, blades, locked, n_blades)
    system = _Periodic.of(flat, per_blade, lock, n_blades)
    s, share = hill.hill_exponents(system.multiblade_state_matrix, 2 * np.pi, n_harmonics, vectorised=True)
    return s.reshape(shape + s.shape[-1:]), share.reshape(shape + s.shape[-1:])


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
