"""Beyond the thesis (Section 7.2.5, item 1): spin-up and run-down through ground resonance, absorber stops.

The rotor is Hammond's four-bladed articulated rotor on its anisotropic hub
(:data:`rotorabs.studies.beyond_hammond.HAMMOND_1974`) with one radial absorber per blade
(:mod:`rotorabs.models.articulated_absorber`, SI units). :mod:`rotorabs.studies.beyond_articulated`
found no absorber design alone that keeps this rotor stable over 0.5-40 rad/s, so the design here
(:func:`design`) keeps Hammond's lag dampers *degraded* to :data:`LAG_DAMPER_FRACTION` of their
value and adds absorbers (:data:`DESIGN`): the rotor is then unstable in a band of rotor speeds
(about 19-33 rad/s, both Coleman coincidences) and stable at the operating speed
:data:`OPERATING_SPEED`; the degraded dampers alone are only just stable there. The rotor must be
run up (and down) through the unstable band: how much does the passage amplify a disturbance,
and do the absorbers reach their stops?

Model
-----
The linear time-varying equations of :func:`rotorabs.models.articulated_absorber.second_order`
about the absorbers' static offsets ``x_s(Omega(t))``, with the rotor speed, its acceleration and
jerk of a prescribed history (:func:`speed_history`; the Euler and moving-offset terms in ``C, K``),
plus a stop force on each absorber slide:

    M q'' + C q' + K q = [f] + F_stop(x_a, x_a'),
    F_stop,i = -k_stop (x_i - L sign x_i) - c_stop x_i'   where |x_i| > L, else 0,

``x_i`` the slide of absorber ``i`` from its static offset (m), ``L`` the stroke limit (m; the
stops are symmetric about the static offset, i.e. they travel with it: a stop carrier that follows
the centrifugal equilibrium, as a stop-limited preloaded spring would), ``k_stop`` (N/m) and
``c_stop`` (N s/m) the contact stiffness and damping. The load ``f`` of the reference motion (the
spin-up's inertia torque on the blades) is optional and left out of the study: it drives only the
collective lag and slide, which for identical blades do not couple with the hub, and at low speed,
where the articulated blade has almost no lag stiffness, it gives lag angles of radians that the
linearisation cannot carry. The study follows a disturbance: the state is zero until a hub
displacement :data:`HUB_DISTURBANCE` is applied where the ramp enters the linearly unstable range.

Integration in multiblade coordinates (identical blades, :class:`_Tables`): the equations are then
independent of the azimuth, tabulated over time by one batched ``second_order`` call per segment and
interpolated linearly; the stop forces act per blade. ``scipy.integrate.solve_ivp`` (LSODA,
``rtol`` 1e-6), stop contacts detected by one event per absorber (``|x_i| = L``, entering, not
terminal).

Energy
------
At a constant speed the system is periodic; with ``q = T(psi) z`` (the multiblade transformation of
the lag angles and slides, :func:`rotorabs.mbc.transform`, identity on the hub) and the equations
projected by ``T^T``, the multiblade matrices ``M_L = T^T M T`` (symmetric), ``C_L`` (skew without
dampers) and ``K_L`` (symmetric without dampers) are constant for identical blades, so
``H = z'^T M_L z' / 2 + z^T K_L z / 2`` (J; ``K_L`` of the undamped system) is conserved without
dampers; with dampers ``dH/dt = -(T z')^T D q'``, ``D = diag(c_zeta, c_a, c_x, c_y)``: the work of the
damper forces on the fixed-frame multiblade velocities (:func:`jacobi_energy`; the physical
dissipation ``q'^T D q'`` minus the share the shaft supplies at a constant speed). ``K_L`` is
indefinite (the regressing lag mode below 1/rev carries negative ``H``): that is how the dampers can
destabilise.

Results
-------
:func:`spinup_study` runs :data:`CASES` x :data:`DIRECTIONS` x :data:`RAMP_TIMES`, :func:`findings`
condenses the runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr
from scipy.integrate import solve_ivp

from rotorabs import mbc
from rotorabs.claims import significant
from rotorabs.datasets import variable
from rotorabs.models import articulated_absorber as aa
from rotorabs.models import articulated_rotor as ar
from rotorabs.studies.beyond_articulated import absorber_rotor, tuning_speed
from rotorabs.studies.beyond_hammond import HAMMOND_1974, unstable_ranges

OPERATING_SPEED = 40.0
"""Operating rotor speed (rad/s): the top of Hammond's sweep."""

START_SPEED = 0.5
"""Rotor speed "near rest" at the start of a spin-up and the end of a run-down (rad/s)."""

LAG_DAMPER_FRACTION = 0.3
"""Hammond's lag dampers degraded to this fraction of their value (1)."""

DESIGN = {"mass_ratio": 0.1, "station": 1.0, "damping_ratio": 5.0, "divergence_ratio": 1.25}
"""Absorber design (:func:`rotorabs.studies.beyond_articulated.absorber_rotor`): ``m_a / m_b``,
station (m), damping ratio (1), static divergence at 1.25 x the operating speed."""

RAMP_TIMES = (10.0, 20.0, 40.0)
"""Ramp durations of the study (s)."""

STROKE_LIMIT = 0.02
"""Absorber stroke limit about its static offset (m)."""

STOP_STIFFNESS_PER_SPRING = 100.0
"""Stop contact stiffness / absorber spring stiffness (1)."""

STOP_DAMPING_RATIO = 0.1
"""Stop contact damping ``c_stop / (2 sqrt(k_stop m_a))`` (1)."""

HUB_DISTURBANCE = 1e-3
"""Initial hub displacement ``x`` (m)."""


def design(lag_damper_fraction=LAG_DAMPER_FRACTION, mass_ratio=DESIGN["mass_ratio"], station=DESIGN["station"],
           damping_ratio=DESIGN["damping_ratio"], divergence_ratio=DESIGN["divergence_ratio"],
           top_speed=OPERATING_SPEED, data=HAMMOND_1974) -> aa.AbsorberRotor:
    """Hammond's rotor, its lag dampers at ``lag_damper_fraction``, one tuned absorber per blade.

    ``mass_ratio`` (1; ``0`` gives a 1e-9 kg, i.e. no, absorber), ``station`` (m), ``damping_ratio``
    (1), ``divergence_ratio`` (1) of the tuning relative to ``top_speed`` (rad/s).
    """
    base = absorber_rotor(max(mass_ratio, 1e-11), station, damping_ratio,
                          tuning_speed(divergence_ratio, top_speed, data), data)
    rotor = ar.ArticulatedRotor(**{**data, "lag_damping": lag_damper_fraction * data["lag_damping"]})
    return aa.AbsorberRotor(rotor, base.absorber_mass, base.absorber_station, base.absorber_stiffness,
                            base.absorber_damping)


def undamped(model: aa.AbsorberRotor) -> aa.AbsorberRotor:
    """``model`` with every damper (lag, absorber, hub) at zero."""
    rotor = ar.ArticulatedRotor(**{**{n: getattr(model.rotor, n) for n in (*ar.BLADE_FIELDS, *ar.HUB_FIELDS)},
                                   "lag_damping": 0.0, "hub_damping_x": 0.0, "hub_damping_y": 0.0},
                                n_blades=model.n_blades, hub_mass_includes_blades=model.rotor.hub_mass_includes_blades)
    return aa.AbsorberRotor(rotor, model.absorber_mass, model.absorber_station, model.absorber_stiffness, 0.0)


@dataclass(frozen=True)
class Ramp:
    """A rotor-speed history: ``start`` to ``end`` (rad/s) over ``duration`` (s), then ``hold`` (s) at ``end``.

    ``shape``: ``"linear"`` or ``"cosine"`` (``Omega = start + (end - start) (1 - cos(pi t / T)) / 2``,
    zero acceleration at both ends). ``duration = 0``: constant speed ``end`` for ``hold``.
    """

    start: float
    end: float
    duration: float
    hold: float = 0.0
    shape: str = "linear"

    def __post_init__(self):
        if self.shape not in ("linear", "cosine"):
            raise ValueError("shape must be 'linear' or 'cosine'")


def speed_history(ramp: Ramp, t):
    """``(psi, Omega, Omega_dot, Omega_ddot)`` at the times ``t`` (s) of ``ramp``: rad, rad/s, rad/s^2, rad/s^3.

    ``psi(0) = 0``; after the ramp the speed stays at ``ramp.end``.
    """
    t = np.asarray(t, dtype=float)
    T, delta = ramp.duration, ramp.end - ramp.start
    if T == 0:
        zero = np.zeros_like(t)
        return ramp.end * t, zero + ramp.end, zero, zero
    s = np.clip(t / T, 0.0, 1.0)
    on = (t >= 0) & (t <= T)
    if ramp.shape == "linear":
        omega, alpha, jerk = ramp.start + delta * s, np.where(on, delta / T, 0.0), np.zeros_like(t)
        psi_ramp = ramp.start * s * T + delta * T * s**2 / 2
    else:
        w = np.pi / T
        omega = ramp.start + delta * (1 - np.cos(np.pi * s)) / 2
        alpha = np.where(on, delta * w * np.sin(np.pi * s) / 2, 0.0)
        jerk = np.where(on, delta * w**2 * np.cos(np.pi * s) / 2, 0.0)
        psi_ramp = ramp.start * s * T + delta * (s * T - np.sin(np.pi * s) / w) / 2
    return psi_ramp + ramp.end * np.maximum(t - T, 0.0), omega, alpha, jerk


def _segments(ramp: Ramp, t_start, t_end):
    """``[(t0, t1), ...]`` from ``t_start`` to ``t_end`` (s): the ramp and the hold, integrated separately.

    (The acceleration jumps between them.)
    """
    edges = [0.0, ramp.duration, ramp.duration + ramp.hold]
    pieces = [(max(a, t_start), min(b, t_end)) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    return [(a, b) for a, b in pieces if b > a]


class _Tables:
    """The multiblade state equations of one segment, tabulated over time, for the right-hand side.

    With ``q = T(psi) z`` (:func:`_projection`), ``q. = T z. + Omega T' z`` and ``q.. = T z.. + 2 Omega T'
    z. + (Omega^2 T'' + Omega. T') z`` (``' = d/dpsi``), :func:`rotorabs.models.articulated_absorber.second_order`
    premultiplied by ``T^-1`` gives ``M_z z.. + C_z z. + K_z z = T^-1 f``, independent of ``psi`` for
    identical blades (evaluated at ``psi = 0``). Tabulated: ``A = [[0, I], [-M_z^-1 K_z, -M_z^-1 C_z]]``
    (1/s, 1/s^2), the load ``[0, M_z^-1 T^-1 f]`` and ``M_z^-1``; interpolated linearly in time. The azimuth
    integrates the linearly interpolated speed (exact for a linear ramp). ``t`` (s) the table times,
    ``psi, omega, alpha, jerk`` there (rad, rad/s, rad/s^2, rad/s^3).
    """

    def __init__(self, model, t, psi, omega, alpha, jerk):
        self.t, self.psi, self.omega = t, psi, omega
        M, C, K, f = aa.second_order(model, omega, 0.0, alpha, jerk)
        T, Tp, Tpp = _projection(0.0, model.n_blades)
        Ti = np.linalg.inv(T)
        w, a = omega[:, None, None], alpha[:, None, None]
        Mz = Ti @ M @ T
        Cz = Ti @ (2 * w * M @ Tp + C @ T)
        Kz = Ti @ (M @ (w**2 * Tpp + a * Tp) + w * C @ Tp + K @ T)
        n = M.shape[-1]
        self.n, self.n_blades = n, model.n_blades
        if model.n_blades > 4:
            raise ValueError("the blade transformation is affine in cos psi, sin psi only up to four blades")
        rows = [mbc.transform(p, model.n_blades) for p in (0.0, np.pi / 2, np.pi)]
        mean = (rows[0] + rows[2]) / 2
        self.blade_basis = np.stack([mean, (rows[0] - rows[2]) / 2, rows[1] - mean])
        self.inverse_weights = np.diag(mbc.inverse(0.0, model.n_blades) @ np.linalg.inv(rows[0].T))
        self.mass_inverse = np.linalg.inv(Mz)
        A = np.zeros((t.size, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n], A[:, n:, n:] = -self.mass_inverse @ Kz, -self.mass_inverse @ Cz
        self.A, self.dA = A, np.diff(A, axis=0)
        self.load = np.concatenate([np.zeros((t.size, n)), (self.mass_inverse @ Ti @ f[..., None])[..., 0]], axis=-1)
        self.dload = np.diff(self.load, axis=0)

    @classmethod
    def segment(cls, model, ramp, t0, t1, points):
        """The table of the ramp (``t1 <= ramp.duration``, ``points`` times) or of the hold (constant)."""
        if t1 <= ramp.duration:
            t = np.linspace(t0, t1, points)
            history = speed_history(ramp, t)
            history[2][-1], history[3][-1] = history[2][-2], history[3][-2]  # the ramp's own value at its end
            return cls(model, t, *history)
        t, zero = np.array([t0, t1]), np.zeros(2)
        return cls(model, t, speed_history(ramp, t)[0], zero + ramp.end, zero, zero)

    def _cell(self, t):
        j = min(max(int(np.searchsorted(self.t, t)) - 1, 0), self.t.size - 2)
        dt = t - self.t[j]
        return j, dt, dt / (self.t[j + 1] - self.t[j])

    def azimuth(self, t):
        """Azimuth ``psi`` (rad) of blade 0 at the time ``t`` (s)."""
        j, dt, w = self._cell(t)
        return self.psi[j] + self.omega[j] * dt + (self.omega[j + 1] - self.omega[j]) * dt * w / 2

    def blade_transform(self, psi):
        """``T(psi)`` of one degree of freedom (blades x multiblade coordinates) and ``dT/dpsi``, ``psi`` in rad.

        ``T^-1 = T^T diag(inverse_weights)`` (:func:`rotorabs.mbc.inverse`).
        """
        basis, c, s = self.blade_basis, math.cos(psi), math.sin(psi)
        return basis[0] + basis[1] * c + basis[2] * s, basis[2] * c - basis[1] * s

    def at(self, t):
        """``(A, load, M_z^-1, psi, Omega)`` at the time ``t`` (s)."""
        j, dt, w = self._cell(t)
        step = self.omega[j + 1] - self.omega[j]
        return (self.A[j] + w * self.dA[j], self.load[j] + w * self.dload[j], self.mass_inverse[j],
                self.psi[j] + self.omega[j] * dt + step * dt * w / 2, self.omega[j] + w * step)


@dataclass(frozen=True)
class Stops:
    """Absorber stops: stroke ``limit`` (m, about the static offset), contact ``stiffness`` (N/m), ``damping`` (N s/m).

    ``limit = inf``: no stops.
    """

    limit: float = np.inf
    stiffness: float = 0.0
    damping: float = 0.0


def default_stops(model: aa.AbsorberRotor, limit=STROKE_LIMIT) -> Stops:
    """:class:`Stops` at ``limit`` (m) with the study's contact stiffness and damping ratio for ``model``'s absorber."""
    k_a, m_a = float(model.blade("absorber_stiffness")[0]), float(model.blade("absorber_mass")[0])
    k = STOP_STIFFNESS_PER_SPRING * k_a
    return Stops(limit, k, 2 * STOP_DAMPING_RATIO * np.sqrt(k * m_a))


def stop_force(x, v, stops: Stops):
    """Stop force (N) on each absorber for slides ``x`` (m) and slide rates ``v`` (m/s); zero within the limit."""
    x, v = np.asarray(x, dtype=float), np.asarray(v, dtype=float)
    excess = np.abs(x) - stops.limit
    return -stops.stiffness * np.sign(x) * np.maximum(excess, 0.0) - stops.damping * v * (excess > 0)


def simulate(model: aa.AbsorberRotor, ramp: Ramp, stops: Stops = Stops(), initial=None, t_eval=None,
             rtol=1e-6, table_points=1001, load=False, t_start=0.0, t_end=None):
    """Time simulation of the rotor-body system along ``ramp`` with absorber ``stops``; identical blades.

    Integrated in multiblade coordinates (:class:`_Tables`; no 1/rev content, larger steps), the stop
    forces computed per blade; the output is in the rotating frame.

    Parameters
    ----------
    model : one rotor (no batch), identical blades.
    ramp : the rotor-speed history.
    stops : the absorber stops (default none).
    initial : rotating-frame state ``[q, q.]`` at ``t_start`` (rad, m; rad/s, m/s), default a hub
        displacement :data:`HUB_DISTURBANCE` with everything else at rest at the static offsets.
    t_eval : output times (s) in ``[t_start, end]``; default 100 per second.
    rtol : relative tolerance of LSODA (absolute tolerance ``rtol`` x the largest initial state component).
    table_points : time-table size of the ramp segment (:class:`_Tables`).
    load : include the load ``f`` of the reference motion (the spin-up's inertia and Coriolis
        torques on the blades, the absorbers' residual); ``False``: the disturbance alone.
    t_start : start time (s) within the ramp: the disturbance is applied there.
    t_end : end time (s), default the end of the hold.

    Returns
    -------
    ``(t, y, contacts)``: times (s), rotating-frame states ``(len(t), 4 N_b + 4)`` and, per absorber,
    the times (s) at which it enters a stop.
    """
    nb = model.n_blades
    n = 2 * nb + 2
    if initial is None:
        initial = np.zeros(2 * n)
        initial[n - 2] = HUB_DISTURBANCE
    total = ramp.duration + ramp.hold if t_end is None else t_end
    if t_eval is None:
        t_eval = np.linspace(t_start, total, int(round(100 * (total - t_start))) + 1)
    t_eval = np.asarray(t_eval, dtype=float)
    y = np.asarray(initial, dtype=float)
    scale = np.abs(y).max() or HUB_DISTURBANCE
    y = _to_multiblade(y, *speed_history(ramp, t_start)[:2], nb)
    times, states, contacts = [], [], [[] for _ in range(nb)]
    slides = slice(nb, 2 * nb)
    for t0, t1 in _segments(ramp, t_start, total):
        tables = _Tables.segment(model, ramp, t0, t1, table_points)

        def rhs(t, state, tables=tables):
            A, f, mass_inverse, psi, omega = tables.at(t)
            out = A @ state + f if load else A @ state
            if stops.stiffness:
                T, T_psi = tables.blade_transform(psi)
                x = T @ state[slides]
                if (np.abs(x) > stops.limit).any():
                    v = T @ state[n + nb:n + 2 * nb] + omega * (T_psi @ state[slides])
                    force = np.zeros(n)
                    force[slides] = (T.T * tables.inverse_weights[:, None]) @ stop_force(x, v, stops)
                    out[n:] += mass_inverse @ force
            return out

        cache = {}
        events = [_stop_event(tables, i, stops.limit, cache) for i in range(nb)] if np.isfinite(stops.limit) else None
        inside = t_eval[(t_eval >= t0) & (t_eval < t1)]
        def jacobian(t, state, tables=tables):  # the linear part; LSODA's Newton iteration converges with it
            return tables.at(t)[0]

        sol = solve_ivp(rhs, (t0, t1), y, method="LSODA", t_eval=np.append(inside, t1), rtol=rtol,
                        atol=rtol * scale, events=events, jac=jacobian)
        if not sol.success:
            raise RuntimeError(f"integration failed: {sol.message}")
        times.append(sol.t[:-1])
        states.append(sol.y[:, :-1].T)
        for i, hits in enumerate(sol.t_events or []):
            contacts[i] += list(hits)
        y = sol.y[:, -1]
    if t_eval.size and t_eval[-1] == total:
        times.append([total])
        states.append(y[None])
    t = np.concatenate(times)
    psi, omega = speed_history(ramp, t)[:2]
    return t, _to_rotating(np.concatenate(states), psi, omega, nb), [np.asarray(c) for c in contacts]


def _to_multiblade(y, psi, omega, n_blades):
    """Rotating-frame state ``[q, q.]`` at ``psi`` (rad), ``omega`` (rad/s) to the multiblade ``[z, z.]``."""
    n = y.shape[-1] // 2
    T, Tp, _ = _projection(psi, n_blades)
    z = np.linalg.solve(T, y[..., :n, None])[..., 0]
    z_dot = np.linalg.solve(T, y[..., n:, None] - omega * Tp @ z[..., None])[..., 0]
    return np.concatenate([z, z_dot], axis=-1)


def _to_rotating(w, psi, omega, n_blades):
    """Multiblade ``[z, z.]`` (``(..., 2 n)``) at ``psi`` (rad), ``omega`` (rad/s) to the rotating ``[q, q.]``."""
    n = w.shape[-1] // 2
    T, Tp, _ = _projection(psi, n_blades)
    z, z_dot = w[..., :n, None], w[..., n:, None]
    omega = np.asarray(omega, dtype=float)[..., None, None]
    return np.concatenate([(T @ z)[..., 0], (T @ z_dot + omega * Tp @ z)[..., 0]], axis=-1)


def _stop_event(tables, blade, limit, cache):
    """Event ``|x_blade| - limit`` (m) on the multiblade state, entering the stop; ``cache`` shares ``T(psi(t))``."""
    nb = tables.n_blades

    def event(t, state):
        if cache.get("t") != t:
            cache.update(t=t, T=tables.blade_transform(tables.azimuth(t))[0])
        return abs(cache["T"][blade] @ state[nb:2 * nb]) - limit

    event.terminal, event.direction = False, 1.0
    return event


def _projection(psi, n_blades):
    """``(T, dT/dpsi, d2T/dpsi2)`` of the multiblade transformation, identity (and zero) on the hub, ``(..., n, n)``."""
    n = 2 * n_blades + 2
    out = []
    for d in (0, 1, 2):
        T = np.zeros(np.shape(psi) + (n, n))
        for k in range(2):
            T[..., k * n_blades:(k + 1) * n_blades, k * n_blades:(k + 1) * n_blades] = mbc.transform(psi, n_blades, d)
        if d == 0:
            T[..., n - 2:, n - 2:] = np.eye(2)
        out.append(T)
    return out


def dampers(model: aa.AbsorberRotor):
    """Diagonal of the damper matrix ``D`` (N m s/rad, N s/m) in ``[zeta_i.., x_ai.., x, y]``."""
    return np.concatenate([model.blade("lag_damping"), model.blade("absorber_damping"),
                           [float(model.hub("hub_damping_x")), float(model.hub("hub_damping_y"))]])


def jacobi_energy(model: aa.AbsorberRotor, rotor_speed, t, y):
    """Multiblade energy ``H`` (J) and the damper power on it (W) along a constant-speed simulation.

    ``t`` (s) and states ``y`` (``(len(t), 4 N_b + 4)``) of :func:`simulate` at the constant
    ``rotor_speed`` (rad/s, ``psi = Omega t``); ``H = z'^T M_L z' / 2 + z^T K_L z / 2`` with the
    undamped system's constant ``M_L = T^T M T`` and ``K_L = T^T (M T'' + C T' + K T)`` (module
    docstring), and the power ``P = -(T z')^T D q'`` with ``dH/dt = P``. Identical blades.
    Returns ``(H, P)`` over ``t``.
    """
    n = 2 * model.n_blades + 2
    psi = rotor_speed * np.asarray(t, dtype=float)
    T = _projection(psi, model.n_blades)[0]
    M, C, K, _ = aa.second_order(undamped(model), rotor_speed, 0.0)
    T0, Tp, Tpp = _projection(0.0, model.n_blades)
    M_L = T0.T @ M @ T0
    K_L = T0.T @ (M @ Tpp * rotor_speed**2 + C @ Tp * rotor_speed + K @ T0)
    K_L = (K_L + K_L.T) / 2
    w = _to_multiblade(y, psi, rotor_speed, model.n_blades)
    z, z_dot = w[:, :n], w[:, n:]
    energy = 0.5 * np.einsum("ti,ij,tj->t", z_dot, M_L, z_dot) + 0.5 * np.einsum("ti,ij,tj->t", z, K_L, z)
    fixed_velocity = np.einsum("tij,tj->ti", T, z_dot)
    return energy, -np.einsum("ti,i,ti->t", fixed_velocity, dampers(model), y[:, n:])


ENVELOPE_SPEEDS = np.linspace(START_SPEED, OPERATING_SPEED, 80)
"""Common rotor-speed grid of the envelopes and the linear margin (rad/s)."""

DIRECTIONS = ("spin_up", "run_down")
"""Spin-up from :data:`START_SPEED` to :data:`OPERATING_SPEED`, run-down the reverse."""

CASES = ("absorbers", "dampers_only")
"""The degraded lag dampers with the absorbers (:func:`design`), and the same dampers alone (absorber mass 0)."""


def case_model(case: str) -> aa.AbsorberRotor:
    """The rotor of ``case`` (:data:`CASES`)."""
    return design() if case == "absorbers" else design(mass_ratio=0.0)


def ramp_for(direction: str, ramp_time: float, shape="linear", hold=0.0) -> Ramp:
    """The :class:`Ramp` of ``direction`` (:data:`DIRECTIONS`) over ``ramp_time`` (s)."""
    ends = (START_SPEED, OPERATING_SPEED) if direction == "spin_up" else (OPERATING_SPEED, START_SPEED)
    return Ramp(*ends, ramp_time, hold, shape)


EXIT_MARGIN = 5.0
"""The simulations end this far (rad/s) past the last linearly unstable range (or at the end of the ramp)."""


def band_speeds(direction: str, speed, max_real_part):
    """``(entry, exit)`` rotor speeds (rad/s) at which the ramp of ``direction`` enters its first and
    leaves its last linearly unstable range; ``speed`` (rad/s) and ``max_real_part`` (1/s) the linear
    margin. Without an unstable range: the ramp's start and end speeds.
    """
    ranges = unstable_ranges(speed, max_real_part)
    if direction == "spin_up":
        return (ranges[0][0], ranges[-1][1]) if ranges else (float(speed[0]), float(speed[-1]))
    return (ranges[-1][1], ranges[0][0]) if ranges else (float(speed[-1]), float(speed[0]))


def _time_at_speed(ramp: Ramp, speed: float) -> float:
    """Time (s) at which the monotonic ``ramp`` passes ``speed`` (rad/s)."""
    t = np.linspace(0.0, ramp.duration, 4001)
    omega = speed_history(ramp, t)[1]
    order = np.argsort(omega)
    return float(np.interp(speed, omega[order], t[order]))


def _bin_max(values, speed, grid):
    """Maximum of ``values`` over the samples whose ``speed`` falls in each cell around ``grid`` (``NaN`` if none)."""
    edges = np.concatenate([[-np.inf], (grid[1:] + grid[:-1]) / 2, [np.inf]])
    cell = np.digitize(speed, edges) - 1
    out = np.full(grid.size, np.nan)
    np.fmax.at(out, cell, values)
    return out


def _run(model, ramp, stops, margin_speed, margin, direction):
    """One simulation from the band entry: ``dict`` of the study's per-run results."""
    nb, n = model.n_blades, 2 * model.n_blades + 2
    entry, leave = band_speeds(direction, margin_speed, margin)
    beyond = leave + EXIT_MARGIN * np.sign(ramp.end - ramp.start)
    t_leave = _time_at_speed(ramp, beyond) if min(ramp.start, ramp.end) < beyond < max(ramp.start, ramp.end) \
        else ramp.duration
    t_kick = _time_at_speed(ramp, entry)
    t, y, contacts = simulate(model, ramp, stops, t_start=t_kick, t_end=t_leave)
    omega = speed_history(ramp, t)[1]
    hub = np.hypot(y[:, n - 2], y[:, n - 1])
    lag, stroke = np.abs(y[:, :nb]), np.abs(y[:, nb:2 * nb])
    growth = np.interp(omega, margin_speed, margin)
    predicted = np.concatenate([[0.0], np.cumsum(np.diff(t) * (growth[1:] + growth[:-1]) / 2)])
    first = min((c[0] for c in contacts if c.size), default=np.nan)
    return {
        "peak_absorber_stroke": stroke.max(axis=0), "peak_lag_angle": lag.max(axis=0),
        "peak_hub_displacement": hub.max(), "amplification": hub.max() / HUB_DISTURBANCE,
        "predicted_amplification": np.exp(predicted.max()),
        "stop_contacts": np.array([c.size for c in contacts]),
        "first_contact_time": first,
        "first_contact_speed": np.nan if np.isnan(first) else float(speed_history(ramp, first)[1]),
        "disturbance_speed": entry, "disturbance_time": t_kick,
        "hub_envelope": _bin_max(hub, omega, ENVELOPE_SPEEDS),
        "lag_envelope": _bin_max(lag.max(axis=1), omega, ENVELOPE_SPEEDS),
        "stroke_envelope": _bin_max(stroke.max(axis=1), omega, ENVELOPE_SPEEDS),
    }


_RUN_VARIABLES = {
    "peak_absorber_stroke": (("blade",), "m", "largest absorber slide from its static offset after the disturbance"),
    "peak_lag_angle": (("blade",), "rad", "largest lag angle after the disturbance"),
    "peak_hub_displacement": ((), "m", "largest hub displacement sqrt(x^2 + y^2) after the disturbance"),
    "amplification": ((), "1", "largest hub displacement / initial hub disturbance"),
    "predicted_amplification": ((), "1", "exp of the largest integral of the linear fixed-speed largest real part "
                                "along the ramp from the disturbance (quasi-static prediction)"),
    "stop_contacts": (("blade",), "1", "number of absorber stop contacts (entries beyond the stroke limit)"),
    "first_contact_time": ((), "s", "time of the first stop contact from the start of the ramp (NaN: none)"),
    "first_contact_speed": ((), "rad s-1", "rotor speed at the first stop contact (NaN: none)"),
    "disturbance_speed": ((), "rad s-1", "rotor speed at the disturbance: entry into the linearly unstable range"),
    "disturbance_time": ((), "s", "time of the disturbance from the start of the ramp"),
    "hub_envelope": (("rotor_speed",), "m", "largest hub displacement in each rotor-speed cell"),
    "lag_envelope": (("rotor_speed",), "rad", "largest lag angle of any blade in each rotor-speed cell"),
    "stroke_envelope": (("rotor_speed",), "m", "largest absorber slide of any blade in each rotor-speed cell"),
}


def spinup_study(ramp_times=RAMP_TIMES, cases=CASES, directions=DIRECTIONS, shape="linear",
                 stroke_limit=STROKE_LIMIT) -> xr.Dataset:
    """Spin-ups and run-downs of the :data:`CASES` through ground resonance, absorber stops at ``stroke_limit``.

    Parameters
    ----------
    ramp_times : ramp durations (s) from :data:`START_SPEED` to :data:`OPERATING_SPEED` or back.
    cases, directions : subsets of :data:`CASES` and :data:`DIRECTIONS`.
    shape : ``"linear"`` or ``"cosine"`` ramp (:class:`Ramp`).
    stroke_limit : absorber stroke limit about the static offset (m; :func:`default_stops`).

    Returns
    -------
    Dataset over ``case`` x ``direction`` x ``ramp_time`` (x ``blade``, x ``rotor_speed`` for the
    envelopes): the peaks after a hub disturbance :data:`HUB_DISTURBANCE` applied where the ramp
    enters the linearly unstable range (the state is zero before: the equations are linear and
    without the reference-motion load), the stop contacts, the amplification against the
    quasi-static prediction, the envelopes over :data:`ENVELOPE_SPEEDS` and the linear margin.
    """
    ramp_times = np.asarray(ramp_times, dtype=float)
    models = {c: case_model(c) for c in cases}
    margin = {c: aa.multiblade_eigenvalues(m, ENVELOPE_SPEEDS)[..., 0].real for c, m in models.items()}
    runs = {(c, d, T): _run(models[c], ramp_for(d, T, shape), default_stops(models[c], stroke_limit)
                             if c == "absorbers" else Stops(), ENVELOPE_SPEEDS, margin[c], d)
            for c in cases for d in directions for T in ramp_times}
    for (c, _, _), run in runs.items():
        if c != "absorbers":  # a massless absorber's slide means nothing
            run["peak_absorber_stroke"] = run["peak_absorber_stroke"] * np.nan
            run["stroke_envelope"] = run["stroke_envelope"] * np.nan
    lead = ("case", "direction", "ramp_time")
    data = {}
    for name, (dims, units, long_name) in _RUN_VARIABLES.items():
        values = np.array([[[runs[c, d, T][name] for T in ramp_times] for d in directions] for c in cases])
        data[name] = variable(values, lead + dims, units, long_name)
    stops = default_stops(design(), stroke_limit)
    data.update(
        max_real_part=variable(np.array([margin[c] for c in cases]), ("case", "rotor_speed"), "s-1",
                               "largest real part of the fixed-speed characteristic exponents"),
        stroke_limit=variable(stops.limit, (), "m", "absorber stroke limit about the static offset"),
        stop_stiffness=variable(stops.stiffness, (), "N m-1", "absorber stop contact stiffness"),
        stop_damping=variable(stops.damping, (), "N s m-1", "absorber stop contact damping"),
        hub_disturbance=variable(HUB_DISTURBANCE, (), "m", "initial hub displacement x at the disturbance"),
        lag_damper_fraction=variable(LAG_DAMPER_FRACTION, (), "1", "lag dampers / Hammond's lag dampers"),
    )
    coords = {
        "case": variable(list(cases), ("case",), "1", "rotor configuration"),
        "direction": variable(list(directions), ("direction",), "1", "spin-up or run-down"),
        "ramp_time": variable(ramp_times, ("ramp_time",), "s", "ramp duration"),
        "blade": variable(np.arange(4), ("blade",), "1", "blade index (azimuth 2 pi i / N_b)"),
        "rotor_speed": variable(ENVELOPE_SPEEDS, ("rotor_speed",), "rad s-1", "rotor speed"),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(ramp_shape=shape, absorber_design=str(DESIGN))
    return ds


def findings(ds: xr.Dataset) -> pd.DataFrame:
    """Report statements from a :func:`spinup_study` dataset; columns ``id, quantity, value, unit, note``."""
    speed, ramp_times = ds["rotor_speed"].values, ds["ramp_time"].values
    slow = ramp_times.max()
    rows = [dict(id="design", quantity="rotor of the study",
                 value=f"Hammond lag dampers x {float(ds['lag_damper_fraction']):g} + absorbers "
                       f"{ds.attrs['absorber_design']}; reference: the same dampers alone",
                 unit="1", note=(f"stops at +-{float(ds['stroke_limit']):g} m about the static offset, "
                                 f"{float(ds['stop_stiffness']):.3g} N/m; disturbance: hub x = "
                                 f"{float(ds['hub_disturbance']) * 1e3:g} mm where the ramp enters the "
                                 "unstable range"))]
    for case in ds["case"].values:
        growth = ds["max_real_part"].sel(case=case).values
        ranges = "; ".join(f"{a:.2f}-{b:.2f}" for a, b in unstable_ranges(speed, growth)) or "none"
        rows += [dict(id=f"{case}.unstable_ranges", quantity="linearly unstable rotor-speed ranges", value=ranges,
                      unit="rad s-1", note=f"peak largest real part {growth.max():.3g} 1/s"),
                 dict(id=f"{case}.operating_margin", quantity=f"largest real part at {speed[-1]:g} rad/s",
                      value=significant(growth[-1]), unit="s-1", note="stable at the operating speed if < 0")]
        for direction in ds["direction"].values:
            run = ds.sel(case=case, direction=direction)
            amp, pred = run["amplification"].values, run["predicted_amplification"].values
            key = f"{case}.{direction}"
            rows += [
                dict(id=f"{key}.amplification", quantity="largest hub displacement / disturbance, per ramp time",
                     value="; ".join(f"{T:g} s: {a:.3g}" for T, a in zip(ramp_times, amp, strict=True)), unit="1",
                     note="quasi-static prediction exp(max int sigma dt): "
                          + "; ".join(f"{p:.3g}" for p in pred)),
                dict(id=f"{key}.log_amplification_ratio",
                     quantity=f"ln(simulated) / ln(predicted) amplification, {slow:g} s ramp",
                     value=significant(np.log(amp[-1]) / np.log(pred[-1])), unit="1",
                     note="the simulated growth is the predicted one less the disturbance's share in the unstable "
                          "mode; stop contacts change it"),
                dict(id=f"{key}.peak_lag_angle", quantity=f"largest lag angle, {slow:g} s ramp",
                     value=significant(float(run["peak_lag_angle"].sel(ramp_time=slow).max())), unit="rad",
                     note=f"hub {float(run['peak_hub_displacement'].sel(ramp_time=slow)):.3g} m"),
            ]
            if case == "absorbers":
                contacts = run["stop_contacts"].sum("blade").values
                hit = ramp_times[contacts > 0]
                first = float(run["first_contact_speed"].sel(ramp_time=hit[0])) if hit.size else np.nan
                rows += [
                    dict(id=f"{key}.peak_stroke", quantity="largest absorber stroke, per ramp time",
                         value="; ".join(f"{T:g} s: {x:.3g}" for T, x in
                                         zip(ramp_times, run["peak_absorber_stroke"].max("blade").values,
                                             strict=True)), unit="m",
                         note=f"stroke limit {float(ds['stroke_limit']):g} m"),
                    dict(id=f"{key}.stop_contacts", quantity="stop contacts (all blades), per ramp time",
                         value="; ".join(f"{T:g} s: {int(c)}" for T, c in zip(ramp_times, contacts, strict=True)),
                         unit="1", note=(f"first contact at {first:.1f} rad/s in the {hit[0]:g} s ramp"
                                         if hit.size else "no contact")),
                ]
    return pd.DataFrame(rows, columns=["id", "quantity", "value", "unit", "note"])
