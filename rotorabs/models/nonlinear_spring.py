"""Dimensional two-degree-of-freedom blade + radial absorber with a piecewise spring (Eqs. 6.3-6.5).

The linear part is the Chapter-2 model (:mod:`rotorabs.models.rigid_blade_radial`,
the single source of the matrices) restored to dimensions: with
``q = [zeta (rad), x_r (length)]`` and time ``t``,

    M_d = S M T^-1 / Omega^2,   C_d = S C T^-1 / Omega,   K_d = S K T^-1,
    f_d = S f,

``S = diag(I_b Omega^2, m_a R Omega^2)`` the row scales and ``T = diag(1, R)``
the coordinate scales of the nondimensionalisation, ``I_b = m R^3 / 3`` and
``m_a = alpha_m m R`` for a uniform blade of line density ``m`` (thesis
Section 2.2). This is Eq. 6.3: the absorber row reads
``m_a x'' + 2 m_a a Omega zeta'(sign as Eq. 2.16) + c_a x' + (k_a - m_a Omega^2) x = m_a a Omega^2``
with ``a`` dimensional, the lag row ``(I_b + m_a a^2) zeta'' - 2 m_a a Omega x' + k_zeta zeta = M_zeta``.

Piecewise spring (Section 6.2.1): the spring force is ``k_static x`` up to the
chosen static displacement ``x_static`` and continues with the tuned slope
``k_dynamic`` beyond it,

* ``k_static = m_a Omega^2 (a + x_static) / x_static`` (Eq. 6.4): the spring
  alone balances the centrifugal load at ``x_static``;
* ``k_dynamic = m_a (omega_zeta^2 + Omega^2)`` (Eq. 6.5; ``alpha_f = 1``):
  the absorber's rotating frequency equals the lag frequency on this branch.

With these two, the static equilibrium is exactly the kink ``x = x_static``:
small motions see the tuned spring outward and the stiff one inward (a
bilinear, positively homogeneous oscillator, so its decay rate does not depend
on the amplitude). A ``kink_fraction < 1`` moves the kink inboard of the
equilibrium, which then lies on the tuned branch (used to validate the time
integration against the linear eigen-analysis).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs import linear
from rotorabs.models import rigid_blade_radial

__all__ = ["TwoDof", "two_dof", "static_stiffness", "tuned_stiffness", "PiecewiseSpring",
           "simulate", "log_decrement"]


@dataclass(frozen=True)
class TwoDof:
    """Dimensional linear 2-dof system with the tuned constant spring (Eq. 6.3, ``k_a`` tuned).

    ``M, C, K`` (2 x 2) act on ``q = [zeta, x_r]``; ``f_static`` is the constant
    centrifugal load (``[0, m_a Omega^2 a]``). ``k_a`` and ``c_a`` are the
    absorber spring and damper, ``m_a``, ``I_b`` the masses, ``a`` the absorber
    station (length), ``R``, ``Omega`` (rad/s), ``omega_zeta`` (rad/s) the rotor.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    f_static: np.ndarray
    k_a: float
    c_a: float
    m_a: float
    I_b: float
    a: float
    R: float
    Omega: float
    omega_zeta: float

    def with_absorber_stiffness(self, k):
        """Absorber spring ``k`` in place of ``k_a`` (the ``K22`` entry is ``k - m_a Omega^2``)."""
        K = self.K.copy()
        K[1, 1] += k - self.k_a
        return K


def two_dof(m, R, Omega, a, alpha_m, zeta_a, alpha_f=1.0, nu_zeta=0.7, zeta_L=0.0) -> TwoDof:
    """The dimensional Chapter-2 system for a uniform blade (``m`` mass per length, ``R``, ``Omega`` rad/s).

    ``a`` is the absorber station / R; units follow ``m`` and ``R`` (e.g. slug/ft
    and ft give lbf, ft-lbf).
    """
    M, C, K = rigid_blade_radial.matrices(a, zeta_a, alpha_m, alpha_f, nu_zeta, zeta_L)
    I_b = m * R**3 / 3.0
    m_a = alpha_m * m * R
    S = np.diag([I_b * Omega**2, m_a * R * Omega**2])
    Tinv = np.diag([1.0, 1.0 / R])
    omega_a = alpha_f * nu_zeta * Omega
    return TwoDof(M=S @ M @ Tinv / Omega**2, C=S @ C @ Tinv / Omega, K=S @ K @ Tinv,
                  f_static=S @ np.array([0.0, a]), k_a=m_a * (omega_a**2 + Omega**2),
                  c_a=2.0 * zeta_a * m_a * omega_a, m_a=m_a, I_b=I_b, a=a * R, R=R, Omega=Omega,
                  omega_zeta=nu_zeta * Omega)


def static_stiffness(m_a, Omega, a, x_static):
    """Eq. 6.4: ``k = m_a Omega^2 (a + x_static) / x_static`` (``a`` dimensional)."""
    return m_a * Omega**2 * (a + x_static) / x_static


def tuned_stiffness(m_a, omega_zeta, Omega):
    """Eq. 6.5: ``k = m_a (omega_zeta^2 + Omega^2)``."""
    return m_a * (omega_zeta**2 + Omega**2)


@dataclass(frozen=True)
class PiecewiseSpring:
    """Spring force ``k_static x`` for ``x <= x_kink``, ``k_static x_kink + k_dynamic (x - x_kink)`` beyond."""

    k_static: float
    k_dynamic: float
    x_kink: float

    def force(self, x):
        x = np.asarray(x, dtype=float)
        return np.where(x <= self.x_kink, self.k_static * x,
                        self.k_static * self.x_kink + self.k_dynamic * (x - self.x_kink))

    def stiffness(self, x):
        """Local slope (the tuned one exactly at and beyond the kink)."""
        return np.where(np.asarray(x) < self.x_kink, self.k_static, self.k_dynamic)

    @classmethod
    def thesis(cls, system: TwoDof, x_static, kink_fraction=1.0):
        """Eqs. 6.4 and 6.5 for ``system`` and static displacement ``x_static`` (length)."""
        k_s = static_stiffness(system.m_a, system.Omega, system.a, x_static)
        return cls(k_s, tuned_stiffness(system.m_a, system.omega_zeta, system.Omega), kink_fraction * x_static)


def static_equilibrium(system: TwoDof, spring: PiecewiseSpring):
    """Absorber static displacement: ``F_s(x) - m_a Omega^2 x = m_a Omega^2 a`` (closed form per branch)."""
    w2 = system.m_a * system.Omega**2
    load = w2 * system.a
    x1 = load / (spring.k_static - w2)
    if x1 <= spring.x_kink:
        return x1
    return (load - spring.k_static * spring.x_kink + spring.k_dynamic * spring.x_kink) / (spring.k_dynamic - w2)


class _Branch:
    """The motion on one branch of the spring, ``y' = A y + c`` with ``y = [q, q']``: exact in closed form,
    ``y(tau) = y_eq + Re(V exp(Lambda tau) V^-1 (y(0) - y_eq))`` (``A = V Lambda V^-1``, ``y_eq`` the branch's
    equilibrium)."""

    def __init__(self, system: TwoDof, stiffness, load):
        K = system.K.copy()
        K[1, 1] += stiffness - system.k_a
        A = linear.state_matrix(system.M, system.C, K)
        c = np.concatenate([np.zeros(2), np.linalg.solve(system.M, load)])
        self.y_eq = -np.linalg.solve(A, c)
        self.rates, self.V = np.linalg.eig(A)
        self.V_inv = np.linalg.inv(self.V)

    def states(self, y, tau):
        """States ``(len(tau), 4)`` at the times ``tau`` (s, from ``y`` at ``tau = 0``)."""
        z = self.V_inv @ (y - self.y_eq)
        return self.y_eq + ((np.exp(np.multiply.outer(tau, self.rates)) * z) @ self.V.T).real


def _branches(system: TwoDof, spring: PiecewiseSpring | None):
    """``(inner, outer)`` branches of Eq. 6.3 with ``spring`` (``None``: the constant tuned spring, one branch
    for both). Beyond the kink the spring force ``k_static x_kink + k_dynamic (x - x_kink)`` is the stiffness
    ``k_dynamic`` and the constant ``(k_static - k_dynamic) x_kink`` moved to the load."""
    f = np.asarray(system.f_static, dtype=float)
    if spring is None:
        one = _Branch(system, system.k_a, f)
        return one, one
    shift = np.array([0.0, (spring.k_static - spring.k_dynamic) * spring.x_kink])
    return _Branch(system, spring.k_static, f), _Branch(system, spring.k_dynamic, f - shift)


def _advance(y, t, times, inner, outer, x_kink, chunk=512):
    """States ``(len(times), 4)`` at ``times`` (ascending, none before ``t``) from ``y`` at ``t``, switching
    branches where the absorber displacement crosses ``x_kink`` (``inf``: one branch)."""
    from scipy.optimize import brentq  # here: importing the model must not cost scipy.optimize

    out = np.empty((len(times), 4))
    side = bool(y[1] > x_kink)  # on the outer (tuned) branch
    i, tangent = 0, False
    while i < len(times):
        branch = outer if side else inner
        block = times[i:i + (1 if tangent else chunk)]
        ys = branch.states(y, block - t)
        wrong = (ys[:, 1] < x_kink) if side else (ys[:, 1] > x_kink)
        if tangent or np.isinf(x_kink):  # one branch; or after a tangency, one step taken unchecked
            out[i:i + len(ys)] = ys
            y, t, i, tangent = ys[-1], block[-1], i + len(ys), False
            continue
        sign = 1.0 if side else -1.0

        def g(tau, branch=branch, y=y, sign=sign):  # > 0 on this branch's side of the kink
            return sign * (branch.states(y, np.array([tau]))[0, 1] - x_kink)

        def speed(tau, branch=branch, y=y):
            return branch.states(y, np.array([tau]))[0, 3]

        # the first sample on the other side, or an excursion across the kink and back between two samples: a
        # turning point of the absorber (velocity through zero towards the kink) beyond it
        k = int(np.argmax(wrong)) if wrong.any() else len(block)
        taus = np.concatenate([[0.0], block - t])
        toward = -sign * np.concatenate([[y[3]], ys[:, 3]])
        lo = hi = None
        for j in np.flatnonzero((toward[:-1] > 0) & (toward[1:] <= 0) & (np.arange(len(block)) < k)):
            turn = brentq(speed, taus[j], taus[j + 1], xtol=1e-15)
            if g(turn) < 0.0:
                k, lo, hi = j, taus[j], turn
                break
        if lo is None:
            if k == len(block):
                out[i:i + k] = ys
                y, t, i = ys[-1], block[-1], i + k
                continue
            lo, hi = taus[k], taus[k + 1]
        out[i:i + k] = ys[:k]
        if g(lo) <= 0.0:  # at the kink and back at once: the first instant it was on this side, if any
            lo = next((p for p in (hi * 0.5**n for n in range(1, 60)) if g(p) > 0.0), None)
        if lo is None:  # touching the kink without entering this side: go on on the other branch
            tangent, side = True, not side
            continue
        tau = brentq(g, lo, hi, xtol=1e-15)
        y = branch.states(y, np.array([tau]))[0]
        y[1] = x_kink
        t, i, side = t + tau, i + k, not side
    return out


def simulate(system: TwoDof, spring: PiecewiseSpring | None, t_end, t_impulse, lag_impulse, n_out=4001):
    """Time history of Eq. 6.3 from rest with the centrifugal load on and a lag impulse.

    ``spring=None`` uses the constant tuned spring ``k_a``. ``lag_impulse`` is
    the angular impulse of the lag moment (moment x time) applied at
    ``t_impulse``: an ideal impulse, i.e. a jump ``M^-1 [H, 0]`` of the
    velocities. Returns ``t`` (``n_out`` points on ``[0, t_end]``) and
    ``q`` of shape ``(n_out, 2)``, ``qdot`` likewise.

    Exact up to rounding: on each side of the kink the equation is linear and its solution is the branch's
    closed form (:class:`_Branch`). The absorber displacement is checked on a grid finer than an eighth of the
    fastest period of either branch, and at every turning point of the absorber between two grid points (a
    brief excursion across the kink and back); a crossing is located by a root search of the closed form
    (``brentq``, 1e-15 s) and the motion continues on the other branch from there (the spring force, and so
    the acceleration, is continuous at the kink). Independent check: ``tests/test_s6.py`` integrates Eq. 6.3
    with ``scipy.integrate.solve_ivp`` (DOP853).
    """
    inner, outer = _branches(system, spring)
    x_kink = np.inf if spring is None else spring.x_kink
    t_out = np.linspace(0.0, t_end, n_out)
    fastest = max(np.abs(b.rates.imag).max() for b in (inner, outer))
    n_sub = max(1, int(np.ceil((t_out[1] - t_out[0]) * fastest / (2 * np.pi) * 8)))
    fine = (t_out[:-1, None] + np.diff(t_out)[:, None] * (np.arange(n_sub) / n_sub)).ravel()
    is_output = np.zeros(fine.size + 1, dtype=bool)
    is_output[::n_sub] = True
    times = np.append(fine, t_end)
    before = times < t_impulse
    up_to = _advance(np.zeros(4), 0.0, np.append(times[before], t_impulse), inner, outer, x_kink)
    kicked = up_to[-1] + np.concatenate([[0.0, 0.0], np.linalg.solve(system.M, [lag_impulse, 0.0])])
    after = _advance(kicked, t_impulse, times[~before], inner, outer, x_kink)
    y = np.concatenate([up_to[:-1], after])[is_output]
    return t_out, y[:, :2], y[:, 2:]


def log_decrement(t, signal, t_start, n_cycles=3, reference=0.0):
    """Damping ratio from the logarithmic decrement of successive positive peaks after ``t_start``.

    ``delta = ln(p_0 / p_n) / n`` over the first ``n_cycles + 1`` maxima of
    ``signal - reference`` (``reference`` the static value: 0 for the lag angle,
    which carries no static moment), ``zeta = delta / sqrt(4 pi^2 + delta^2)``.
    Returns ``(zeta, peak_times, peak_values)``.
    """
    from scipy.signal import find_peaks

    sel = t > t_start
    tt, s = t[sel], signal[sel] - reference
    idx, _ = find_peaks(s)
    idx = idx[s[idx] > 0][: n_cycles + 1]
    if idx.size < 2:
        return np.nan, tt[idx], s[idx]
    n = idx.size - 1
    delta = np.log(s[idx[0]] / s[idx[-1]]) / n
    return delta / np.sqrt(4 * np.pi**2 + delta**2), tt[idx], s[idx]
