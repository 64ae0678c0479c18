"""Coupled propulsive trim of the rotor-fuselage in steady level flight (thesis Section 5.5.2, Eq. 5.36).

Unknowns: ``theta_75, theta_1c, theta_1s`` (main-rotor controls), ``alpha_s`` (forward shaft
tilt, nose down), ``phi_s`` (lateral shaft tilt, right side down positive), ``theta_tr``
(tail-rotor collective), all rad; plus the mean induced inflow ``lambda_0`` solved with them
(its momentum-theory residual, Eq. B.2). Newton's method on the residuals with a
finite-difference Jacobian, the periodic rotor response (harmonic balance, warm-started)
and the hub loads (force summation at the root, summed over the blades) inside.

Equilibrium (derived here; Eq. 5.36 is illegible), in the hub (shaft) frame ``X`` aft,
``Y`` right (advancing side), ``Z`` up, forces by ``rho pi R^2 (Omega R)^2``, moments also by
``R``, about the centre of gravity at ``(x_cg, y_cg, 0)``, hub at ``(0, 0, h)``:

    X:  C_HX + C_D cos a - C_W sin a                                    = 0
    Y:  C_HY + C_Ttr + C_D sin a sin f + C_W cos a sin f                = 0
    Z:  C_HZ + C_Lht - C_D sin a cos f - C_W cos a cos f                = 0
    L:  C_MX - h C_HY - z_tr C_Ttr - y_cg (C_HZ + C_Lht)                = 0   (roll, about +X)
    M:  C_MY + h C_HX - (x_ht - x_cg) C_Lht + x_cg C_HZ                  = 0   (pitch, about +Y)
    N:  C_MZ + (x_tr - x_cg) C_Ttr - x_cg C_HY + y_cg C_HX                = 0   (yaw, about +Z)

(``a = alpha_s``, ``f = phi_s``; ``C_H*``, ``C_M*`` the steady rotor hub loads on the
fuselage). Gravity in the hub frame is ``W (-sin a, cos a sin f, -cos a cos f)``, the
fuselage drag ``D = 1/2 rho V^2 f_e`` acts along the free stream (``(cos a, sin a sin f,
-sin a cos f)``) at the centre of gravity: ``C_D = 1/2 mu_inf^2 f_e / A``. Horizontal tail
at ``x_ht`` aft, no incidence, no rotor downwash: ``C_Lht = 1/2 mu_inf^2 (S_ht / A) a_ht
(-alpha_s)``, along ``Z``. Tail rotor at ``(x_tr, z_tr)``, thrust along ``+Y`` (it balances the
rotor torque of a rotor turning anticlockwise seen from above), untwisted, uniform inflow
with Glauert momentum theory at its edgewise advance ratio:
``C_T,tr = sigma_tr a_tr / 2 (theta_tr / 3 - lambda_tr / 2)`` in its own units, converted
by ``(R_tr / R)^4 (Omega_tr / Omega)^2``. Rotor advance ratio ``mu = mu_inf cos alpha_s``,
free-stream inflow ``mu tan alpha_s`` (the small lateral wind component due to ``phi_s`` is
neglected). ``mu_inf = V / (Omega R)`` is the flight-speed parameter (the thesis' ``mu``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rotorabs.models.blade import aero as aero_mod
from rotorabs.models.blade import harmonic_balance as hb
from rotorabs.models.blade import inflow as inflow_mod
from rotorabs.models.blade import loads as loads_mod
from rotorabs.models.blade import modes

__all__ = ["UNKNOWNS", "SEA_LEVEL_DENSITY", "FLAT_PLATE_AREA", "Vehicle", "tail_rotor_thrust",
           "vehicle_residuals", "inflow_residual", "Rotor", "TrimResult", "trim"]

UNKNOWNS = ("theta_75", "theta_1c", "theta_1s", "alpha_s", "phi_s", "theta_tr")
"""Trim unknowns (rad), in the order of :attr:`TrimResult.values`."""

SEA_LEVEL_DENSITY = 0.002377
"""slug/ft^3, ISA sea level (assumption: the thesis gives no flight altitude)."""

FLAT_PLATE_AREA = 0.011
"""Fuselage equivalent flat-plate drag area over disk area ``f_e / A`` (assumption, not in the
thesis): Prouty, *Helicopter Performance, Stability, and Control* (1986), Table 4.3, gives
total drag areas of 5.0 ft^2 on 550 ft^2 of disk (OH-6A, 2550 lb, 0.009) and 19.5 ft^2 on
1520 ft^2 (UH-1B, 9500 lb, 0.013); the 5800 lb BO-105 is taken between them."""


@dataclass(frozen=True)
class Vehicle:
    """Fuselage, horizontal tail and tail rotor (thesis Table C-3), nondimensional.

    weight : ``C_W = W / (rho pi R^2 (Omega R)^2)``; flat_plate : ``f_e / A``;
    htail_area : ``S_ht / A``; htail_slope : 1/rad; x_ht : tail arm /R (aft of the c.g.);
    hub_height : h /R; x_tr, z_tr : tail-rotor position /R (aft, up); tr_solidity,
    tr_slope (1/rad), tr_radius (``R_tr / R``), tr_speed (``Omega_tr / Omega``); x_cg, y_cg /R.
    """

    weight: float
    flat_plate: float
    htail_area: float
    htail_slope: float
    x_ht: float
    hub_height: float
    x_tr: float
    z_tr: float
    tr_solidity: float
    tr_slope: float
    tr_radius: float
    tr_speed: float
    x_cg: float = 0.0
    y_cg: float = 0.0
    thrust_unknown: bool = False
    """Trim on the tail-rotor thrust coefficient itself (HART I, thesis Section 5.8.2): the
    sixth unknown is then ``C_Ttr`` (main-rotor units) instead of ``theta_tr``."""

    @classmethod
    def from_rotor(cls, rotor, flat_plate=FLAT_PLATE_AREA, density=SEA_LEVEL_DENSITY):
        """From a rotor file (Table C-3); ``density`` in the rotor's units (slug/ft^3)."""
        p = rotor.value
        R, omega = float(p("radius")), float(p("rotor_speed"))
        cw = float(p("weight")) / (density * np.pi * R**2 * (omega * R) ** 2)
        return cls(cw, flat_plate, float(p("htail_area_over_disk")), float(p("htail_lift_curve_slope")),
                   float(p("htail_x_over_R")), float(p("hub_height_over_R")), float(p("tail_x_over_R")),
                   float(p("tail_z_over_R")), float(p("tail_solidity")), float(p("tail_lift_curve_slope")),
                   float(p("tail_radius")) / R, float(p("tail_speed_ratio")), float(p("cg_x")),
                   float(p("cg_y")))


def tail_rotor_thrust(theta_tr, mu_inf, vehicle, tol=1e-14):
    """Tail-rotor thrust in main-rotor units ``T_tr / (rho pi R^2 (Omega R)^2)``.

    Blade-element thrust with uniform inflow from momentum theory, iterated (Newton) on
    ``lambda_tr = C_T / (2 sqrt(mu_tr^2 + lambda_tr^2))``, ``mu_tr = mu_inf / (tr_speed tr_radius)``.
    """
    s, a = vehicle.tr_solidity, vehicle.tr_slope
    mu = mu_inf / (vehicle.tr_speed * vehicle.tr_radius)
    lam = 0.01
    for _ in range(100):
        ct = 0.5 * s * a * (theta_tr / 3.0 - lam / 2.0)
        sq = np.hypot(mu, lam)
        g = lam - ct / (2.0 * sq)
        dg = 1.0 + 0.25 * s * a / (2.0 * sq) + ct * lam / (2.0 * sq**3)
        step = g / dg
        lam -= step
        if abs(step) < tol:
            break
    ct = 0.5 * s * a * (theta_tr / 3.0 - lam / 2.0)
    return ct * vehicle.tr_radius**4 * vehicle.tr_speed**2


def vehicle_residuals(hub_force, hub_moment, alpha_s, phi_s, theta_tr, mu_inf, vehicle):
    """The six equilibrium residuals (module docstring) from the steady hub force and moment
    coefficients ``(X, Y, Z)`` of the rotor on the fuselage (``theta_tr`` is the tail-rotor
    thrust coefficient when ``vehicle.thrust_unknown``)."""
    v = vehicle
    ca, sa, cf, sf = np.cos(alpha_s), np.sin(alpha_s), np.cos(phi_s), np.sin(phi_s)
    cd = 0.5 * mu_inf**2 * v.flat_plate
    lht = 0.5 * mu_inf**2 * v.htail_area * v.htail_slope * (-alpha_s)
    ttr = theta_tr if v.thrust_unknown else tail_rotor_thrust(theta_tr, mu_inf, v)
    FX, FY, FZ = hub_force
    MX, MY, MZ = hub_moment
    h = v.hub_height
    fz_total = FZ + lht
    return np.array([
        FX + cd * ca - v.weight * sa,
        FY + ttr + cd * sa * sf + v.weight * ca * sf,
        FZ + lht - cd * sa * cf - v.weight * ca * cf,
        MX - h * FY - v.z_tr * ttr - v.y_cg * fz_total,
        MY + h * FX - (v.x_ht - v.x_cg) * lht + v.x_cg * FZ,
        MZ + (v.x_tr - v.x_cg) * ttr - v.x_cg * FY + v.y_cg * FX,
    ])


@dataclass(frozen=True)
class Rotor:
    """Everything the trim needs of the rotor: a single-case BladeSystem, its strip
    aerodynamics (physical dofs), its beam Section, the modal reduction and the absorber's
    static offset."""

    system: object
    aero: aero_mod.StripAero
    section: object
    reduced: modes.Reduced
    static_offset: float = 0.0

    @classmethod
    def build(cls, system, params, section, n_modes=8, static_offset=0.0, n_gauss=6):
        a = aero_mod.strip(system, params, section, n_gauss)
        return cls(system, a, section, modes.reduce(system, n_modes), static_offset)

    def flight(self, mu_inf, alpha_s, induced):
        mu = mu_inf * np.cos(alpha_s)
        lam = mu * np.tan(alpha_s) + induced
        kx, ky = inflow_mod.drees(mu, lam)
        return aero_mod.Flight(float(mu), inflow_mod.Inflow(float(mu * np.tan(alpha_s)), float(induced),
                                                            float(kx), float(ky)))

    def respond(self, controls, flight, n_harmonics=5, initial=None):
        red = self.reduced
        prob = hb.modal_problem(red, self.aero.modal(red.phi), controls, flight, hb.dynamic_load(self.system))
        return hb.solve(prob, red.phi, n_harmonics, initial=initial)

    def hub(self, response, controls, flight, n_psi=None):
        """Steady hub force and moment coefficients ``(3,), (3,)`` on the fuselage."""
        nb = self.aero.params.n_blades
        n_psi = 12 * nb if n_psi is None else n_psi
        psi = 2.0 * np.pi * np.arange(n_psi) / n_psi
        root = loads_mod.force_summation(self.system, self.aero, self.section, response, controls, flight,
                                         psi, r=np.array([self.section.x[0]]),
                                         static_offset=self.static_offset)
        F, M = loads_mod.hub_loads(root, psi, nb, x_root=float(self.section.x[0]))
        p = self.aero.params
        return loads_mod.hub_coefficient(F.mean(0), p), loads_mod.hub_coefficient(M.mean(0), p)


@dataclass(frozen=True)
class TrimResult:
    """values : ``(6,)`` rad in :data:`UNKNOWNS` order; induced : ``lambda_0``; residual :
    ``(7,)`` final residuals (six equilibrium, inflow); iterations; response : Response;
    controls, flight; hub_force, hub_moment : steady coefficients."""

    values: np.ndarray
    induced: float
    residual: np.ndarray
    iterations: int
    response: object
    controls: aero_mod.Controls
    flight: aero_mod.Flight
    hub_force: np.ndarray
    hub_moment: np.ndarray

    def degrees(self):
        """``{name: value in deg}``."""
        return dict(zip(UNKNOWNS, np.degrees(self.values).tolist()))


def inflow_residual(induced, thrust_coefficient, flight):
    """Momentum-theory residual of the mean induced inflow (Eq. B.2): ``lambda_0 - C_T / (2 sqrt(mu^2 +
    lambda^2))`` with ``mu`` and the mean total inflow ``lambda`` of ``flight`` (:meth:`Rotor.flight` of
    ``induced``); all nondimensional by tip speed."""
    return induced - thrust_coefficient / (2.0 * np.hypot(flight.mu, flight.inflow.mean))


def trim(rotor, vehicle, mu_inf, initial=None, n_harmonics=5, tol=1e-9, max_iter=25, step=1e-6):
    """Propulsive trim (Newton on the six equilibrium residuals and the inflow residual).

    Parameters
    ----------
    rotor : :class:`Rotor`; vehicle : :class:`Vehicle`; mu_inf : ``V / (Omega R)``;
    initial : ``(6,)`` rad starting values (default: 8, 0, -5, 3, 0, 5 deg; with
        ``vehicle.thrust_unknown`` the sixth is ``C_Ttr``, default ``0.05 C_W``);
    tol : on the max-norm of the residuals (force and moment coefficients).
    """
    if initial is None:
        x = np.radians([8.0, 0.0, -5.0, 3.0, 0.0, 5.0])
        if vehicle.thrust_unknown:
            x[5] = 0.05 * vehicle.weight
    else:
        x = np.asarray(initial, float)
    z = np.concatenate([x, [np.sqrt(vehicle.weight / 2.0) * 0.3]])
    state = {"response": None}

    def evaluate(z):
        controls = aero_mod.Controls(*z[:3])
        flight = rotor.flight(mu_inf, z[3], z[6])
        res = rotor.respond(controls, flight, n_harmonics, state["response"])
        F, M = rotor.hub(res, controls, flight)
        r = np.concatenate([vehicle_residuals(F, M, z[3], z[4], z[5], mu_inf, vehicle),
                            [inflow_residual(z[6], F[2], flight)]])
        return r, res, controls, flight, F, M

    it = 0
    while True:
        r, res, controls, flight, F, M = evaluate(z)
        state["response"] = res
        if np.abs(r).max() < tol:
            break
        if it >= max_iter:
            raise RuntimeError(f"trim: no convergence in {max_iter} iterations (residual {np.abs(r).max():.2e})")
        it += 1
        J = np.empty((7, 7))
        for j in range(7):
            dz = np.zeros(7)
            dz[j] = step
            J[:, j] = (evaluate(z + dz)[0] - r) / step
        z = z - np.linalg.solve(J, r)
    return TrimResult(z[:6], float(z[6]), r, it, res, controls, flight, F, M)
