"""Periodic aeroelastic response of the blade by harmonic balance in modal space (thesis Section 5.5.2).

Modal equations (thesis Eq. 5.33, with the airloads of :mod:`rotorabs.models.blade.aero`)

    M p** + C p* + K p = Phi^T f + Q(p, p*, psi),        q = Phi p,

nondimensional as the beam (time by ``1/Omega``, ``( )* = d/dpsi``, rows in ``m0 Omega^2 R``);
``Q`` is the generalized airload on the modal coordinates (nonlinear, periodic in ``psi``),
``f`` a constant structural load on the physical dofs. The steady periodic response is

    p(psi) = p_0 + sum_{n=1}^{N} (p_nc cos n psi + p_ns sin n psi)

with ``N`` harmonics (``N >= 5`` for the 4/rev hub loads of a four-bladed rotor). The
residual is evaluated at ``n_psi`` equally spaced azimuths (alternating frequency-time) and
projected on the ``2N + 1`` Fourier functions (Galerkin); the projected equations are solved
by Newton's method with the exact Jacobian of the airloads
(:meth:`rotorabs.models.blade.aero.StripAero.loads`), all azimuths at once. The
coefficients are stored as ``(2N + 1, n_modes)`` in the order ``[0, 1c, 1s, 2c, 2s, ...]``.

:func:`integrate` solves the same periodic equations in time (``scipy.integrate.solve_ivp``),
the independent check of the harmonic-balance solution; :func:`steady_state` integrates
revolution by revolution until the response repeats (the plain alternative to the harmonic
balance, see ``benchmarks/bench_s5_response.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["basis", "harmonic_labels", "Response", "modal_problem", "solve", "integrate",
           "steady_state", "dynamic_load"]


def _solve_ivp():
    """``scipy.integrate.solve_ivp``, imported when a time integration runs: the harmonic-balance jobs
    never integrate, and scipy.integrate is most of their start-up."""
    from scipy.integrate import solve_ivp

    return solve_ivp


def basis(n_harmonics, psi):
    """Fourier functions and their first two azimuth derivatives at ``psi`` (rad).

    Returns ``B, dB, ddB`` of shape ``(len(psi), 2 N + 1)``, columns
    ``[1, cos psi, sin psi, ..., cos N psi, sin N psi]``.
    """
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    n = np.arange(1, n_harmonics + 1)
    a = psi[:, None] * n
    c, s = np.cos(a), np.sin(a)
    B = np.empty((len(psi), 2 * n_harmonics + 1))
    dB = np.zeros_like(B)
    ddB = np.zeros_like(B)
    B[:, 0] = 1.0
    B[:, 1::2], B[:, 2::2] = c, s
    dB[:, 1::2], dB[:, 2::2] = -n * s, n * c
    ddB[:, 1::2], ddB[:, 2::2] = -(n**2) * c, -(n**2) * s
    return B, dB, ddB


def harmonic_labels(n_harmonics):
    """Labels ``["0", "1c", "1s", ...]`` of the coefficient rows."""
    return ["0"] + [f"{k}{t}" for k in range(1, n_harmonics + 1) for t in ("c", "s")]


@dataclass(frozen=True)
class Response:
    """Periodic modal response.

    coefficients : ``(2N + 1, n_modes)`` Fourier coefficients of ``p`` (see module docstring).
    phi : ``(n, n_modes)`` modal matrix (``q = phi p``).
    iterations : Newton iterations; residual : max-norm of the projected residual at the end.
    """

    coefficients: np.ndarray
    phi: np.ndarray
    iterations: int = 0
    residual: float = 0.0

    @property
    def n_harmonics(self):
        return (self.coefficients.shape[0] - 1) // 2

    def modal(self, psi, derivative=0):
        """``p``, ``p*`` or ``p**`` ``(len(psi), n_modes)`` at azimuths ``psi`` (rad)."""
        return basis(self.n_harmonics, psi)[derivative] @ self.coefficients

    def physical(self, psi, derivative=0):
        """``q = phi p`` (or its derivatives) ``(len(psi), n)`` at azimuths ``psi`` (rad)."""
        return self.modal(psi, derivative) @ self.phi.T

    def amplitude(self):
        """``(N + 1, n_modes)`` harmonic amplitudes ``|p_0|, sqrt(p_nc^2 + p_ns^2)``."""
        c = self.coefficients
        return np.vstack([np.abs(c[:1]), np.hypot(c[1::2], c[2::2])])


def dynamic_load(system):
    """Constant load ``f`` of a BladeSystem for the dynamic response: the absorber's
    centrifugal load is removed (thesis Section 5.5.2: it is carried by the static spring)."""
    f = np.array(system.f, dtype=float)
    if system.absorber is not None:
        f[..., system.groups()["absorber"]] = 0.0
    return f


@dataclass(frozen=True)
class _Problem:
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    load: np.ndarray
    aero: object
    controls: object
    flight: object

    def residual(self, p, pd, pdd, psi, jacobian=True):
        """Time-domain residual ``(n_psi, m)`` and its Jacobians."""
        out = self.aero.loads(p, pd, psi, self.controls, self.flight, jacobian)
        Q = out[0] if jacobian else out
        R = pdd @ self.M.T + pd @ self.C.T + p @ self.K.T - self.load - Q
        if not jacobian:
            return R
        return R, self.K - out[1], self.C - out[2]


def modal_problem(reduced, aero_modal, controls, flight, load=None):
    """Bundle the modal matrices (a :class:`rotorabs.models.blade.modes.Reduced`), the modal
    airloads (``StripAero.modal(reduced.phi)``), the controls, the flight condition and a
    constant physical load ``f`` (``(n,)`` or ``None``)."""
    m = reduced.M.shape[-1]
    load = np.zeros(m) if load is None else reduced.load(np.asarray(load, dtype=float))
    return _Problem(reduced.M, reduced.C, reduced.K, load, aero_modal, controls, flight)


def _galerkin(W, A, B):
    """``sum_s W[s,h] A[s,i,j] B[s,k]``, shape ``(h, i, k, j)``: the projection of the time-domain Jacobian
    ``A`` (collocation azimuth ``s``) onto the test functions ``W`` and the basis ``B``, as one matrix product."""
    n_s, n_h = W.shape
    X = A[:, :, None, :] * B[:, None, :, None]  # (s, i, k, j)
    return (W.T @ X.reshape(n_s, -1)).reshape((n_h,) + X.shape[1:])


def solve(problem, phi, n_harmonics=5, n_psi=None, initial=None, tol=1e-11, max_iter=30):
    """Harmonic balance with Newton iteration.

    Parameters
    ----------
    problem : from :func:`modal_problem`; phi : ``(n, n_modes)`` modal matrix (for the
        Response); n_harmonics : ``N``; n_psi : collocation azimuths (default ``8 (N + 1)``,
        enough for the polynomial airloads without aliasing in the low harmonics);
    initial : Response or coefficient array to start from (default: zero response);
    tol : convergence on the max-norm of the Newton step (modal coordinates).

    Returns
    -------
    Response (raises RuntimeError without convergence in ``max_iter`` iterations).
    """
    N = int(n_harmonics)
    n_psi = 8 * (N + 1) if n_psi is None else int(n_psi)
    psi = 2.0 * np.pi * np.arange(n_psi) / n_psi
    B, dB, ddB = basis(N, psi)
    m = problem.M.shape[-1]
    nh = 2 * N + 1
    X = np.zeros((nh, m))
    if initial is not None:
        Xi = initial.coefficients if isinstance(initial, Response) else np.asarray(initial)
        k = min(nh, Xi.shape[0])
        X[:k] = Xi[:k]
    W = B / n_psi  # Galerkin projection (mean of R times each function)
    iterations = 0
    while True:
        iterations += 1
        R, Kt, Ct = problem.residual(B @ X, dB @ X, ddB @ X, psi)
        G = W.T @ R  # (nh, m)
        J = (_galerkin(W, Kt, B) + _galerkin(W, Ct, dB)
             + (W.T @ ddB)[:, None, :, None] * problem.M[None, :, None, :])
        step = np.linalg.solve(J.reshape(nh * m, nh * m), G.ravel()).reshape(nh, m)
        X = X - step
        if np.abs(step).max() < tol:
            break
        if iterations >= max_iter:
            raise RuntimeError(f"harmonic balance: no convergence in {max_iter} Newton iterations "
                               f"(last step {np.abs(step).max():.3e})")
    R = problem.residual(B @ X, dB @ X, ddB @ X, psi, jacobian=False)
    return Response(X, np.asarray(phi), iterations, float(np.abs(W.T @ R).max()))


def _rhs(problem):
    m = problem.M.shape[-1]
    Minv = np.linalg.inv(problem.M)

    def rhs(t, y):
        p, pd = y[:m], y[m:]
        Q = problem.aero.loads(p[None], pd[None], np.array([t]), problem.controls,
                               problem.flight, jacobian=False)[0]
        return np.concatenate([pd, Minv @ (problem.load + Q - problem.C @ pd - problem.K @ p)])

    return rhs


def steady_state(problem, tol=1e-6, max_revolutions=2000, initial=None, points_per_rev=72, rtol=1e-9,
                 atol=1e-12):
    """Time integration from ``psi = 0`` one revolution at a time until the state ``[p, p*]`` at
    the start of a revolution changes by less than ``tol`` of its size over that revolution.

    Returns ``(psi, p, p*, revolutions)``: the last revolution sampled ``points_per_rev`` times
    (arrays ``(points_per_rev, m)``) and the number of revolutions integrated (``RuntimeError``
    after ``max_revolutions``). The convergence is set by the least damped mode: the transient
    decays as ``exp(-2 pi zeta omega)`` per revolution.
    """
    m = problem.M.shape[-1]
    rhs = _rhs(problem)
    y = np.zeros(2 * m) if initial is None else np.asarray(initial, dtype=float)
    t_eval = 2.0 * np.pi * np.arange(points_per_rev + 1) / points_per_rev
    for rev in range(1, max_revolutions + 1):
        sol = _solve_ivp()(rhs, (0.0, 2.0 * np.pi), y, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(sol.message)
        change = np.abs(sol.y[:, -1] - y).max()
        y = sol.y[:, -1]
        if change < tol * max(np.abs(sol.y).max(), 1e-300):
            return sol.t[:-1], sol.y[:m, :-1].T, sol.y[m:, :-1].T, rev
    raise RuntimeError(f"steady_state: the response does not repeat within {max_revolutions} revolutions")


def integrate(problem, revolutions, initial=None, points_per_rev=72, rtol=1e-9, atol=1e-12):
    """Direct time integration of the modal equations from ``psi = 0``.

    ``initial`` : ``(2 m,)`` state ``[p, p*]`` at ``psi = 0`` (default zero). Returns
    ``(psi, p, p*)`` sampled ``points_per_rev`` times per revolution over the last revolution
    (``psi`` reduced to ``[0, 2 pi)``; arrays ``(points_per_rev, m)``).
    """
    m = problem.M.shape[-1]
    rhs = _rhs(problem)
    y0 = np.zeros(2 * m) if initial is None else np.asarray(initial, dtype=float)
    t_end = 2.0 * np.pi * revolutions
    t_eval = t_end - 2.0 * np.pi + 2.0 * np.pi * np.arange(points_per_rev) / points_per_rev
    sol = _solve_ivp()(rhs, (0.0, t_end), y0, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(sol.message)
    return np.mod(sol.t, 2.0 * np.pi), sol.y[:m].T, sol.y[m:].T
