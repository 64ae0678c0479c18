"""Study S7 (thesis Section 7.2.3): energy dissipated by the absorber damper, available for harvesting.

Eq. 7.1: over one cycle of harmonic absorber motion ``x = X cos(omega t)`` the
damper ``c_a`` dissipates

    E_D = closed integral of c_a x' dx = pi c_a omega X^2 ,

with ``omega = Omega`` (1/rev forcing, one cycle = one revolution).

How the inputs are obtained (BO-105-type rotor, Table C-2, by default the package rotor
``bo105``; ``rotor`` takes any :func:`rotorabs.rotors.load` argument): uniform blade of mass per length ``m`` from the
hub to ``R`` (blade mass ``m R``, ``I_b = m R^3 / 3``), absorber mass
``m_a = alpha_m m R``; damper ``c_a = 2 zeta_a m_a omega_a`` with
``omega_a = alpha_f nu_zeta Omega`` (the Chapter-2 definitions); absorber
amplitude ``X`` = the 1/rev amplitude of the 2-dof frequency response under a
harmonic lag moment (:func:`rotorabs.studies.two_dof.stroke_per_lag`, %R per
degree of lag) times the lag amplitude (1 deg) times ``R``.

Independent check (:func:`energy`): the dimensional 2-dof equations
(:func:`rotorabs.models.nonlinear_spring.two_dof`, constant tuned spring) are
integrated with scipy from rest under a lag moment ``M_0 cos(Omega t)`` sized
for the lag amplitude, until the transient has died out; over the last
revolution the damper work ``integral c_a x'^2 dt`` and the work of the lag
moment ``integral M zeta' dt`` are computed (they must agree: no other
dissipation with ``zeta_L = 0``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import claim_row, load_thesis_claims, study_table, thesis_value
from rotorabs.datasets import variable
from rotorabs.models import nonlinear_spring as ns
from rotorabs.models import rigid_blade_radial
from rotorabs.studies.grid import parameter_grid, scalar_coordinates
from rotorabs.studies.two_dof import stroke_per_lag

FT_LBF_TO_J = 1.3558179483314004
"""Joule per foot-pound-force."""
WATT_PER_HP = 745.69987158227
THESIS_FREQUENCY_HZ = 6.6
"""The rotor frequency Section 7.2.3 quotes for the power (Table C-2's 40.12 rad/s is 6.39 Hz)."""


def rotor_scales(rotor):
    """The :class:`rotorabs.rotors.Rotor` of ``rotor`` and its scales ``(m, R, Omega)``: mass per length,
    radius and rotor speed in the rotor file's units (slug/ft, ft, rad/s for the BO-105-type rotor)."""
    r = rotors.load(rotor)
    return r, tuple(float(r.value(k)) for k in ("mass_per_length", "radius", "rotor_speed"))


def closed_form(m, R, Omega, a, zeta_a, alpha_m, alpha_f, nu_zeta=0.7, lag_amplitude_deg=1.0):
    """Eq. 7.1 with the 2-dof FRF amplitude, broadcast over the absorber parameters.

    Returns ``(X, c_a, E_D)``: absorber amplitude (length), damper constant and
    energy per revolution (force x length), in the rotor's units.
    """
    M, C, K = rigid_blade_radial.matrices(a, zeta_a, alpha_m, alpha_f, nu_zeta, 0.0)
    X = stroke_per_lag(M, C, K) / 100.0 * lag_amplitude_deg * R
    m_a = np.asarray(alpha_m) * m * R
    c_a = 2.0 * np.asarray(zeta_a) * m_a * np.asarray(alpha_f) * np.asarray(nu_zeta) * Omega
    return X, c_a, np.pi * c_a * Omega * X**2


def simulate_cycle(system, lag_amplitude_deg=1.0, n_revolutions=30, n_per_rev=400):
    """Steady 1/rev response by time integration from rest; work per revolution over the last one.

    Returns ``(t, x, xdot, zeta, moment, E_damper, E_input)`` for the last
    revolution (``t`` from 0), the works in force x length.
    """
    M, C, K = system.M, system.C, system.K
    Om = system.Omega
    # moment amplitude for the requested lag amplitude, from the steady harmonic solution
    Z = K - Om**2 * M + 1j * Om * C
    q_unit = np.linalg.solve(Z, np.array([1.0, 0.0]))
    M0 = np.radians(lag_amplitude_deg) / abs(q_unit[0])
    Minv = np.linalg.inv(M)

    def rhs(t, y):
        f = np.array([M0 * np.cos(Om * t), 0.0])
        return np.concatenate([y[2:], Minv @ (f - C @ y[2:] - K @ y[:2])])

    from scipy.integrate import solve_ivp  # here: the power map and the claims do not integrate

    T = 2 * np.pi / Om
    t_last = np.linspace((n_revolutions - 1) * T, n_revolutions * T, n_per_rev + 1)
    sol = solve_ivp(rhs, (0.0, n_revolutions * T), np.zeros(4), method="DOP853", t_eval=t_last,
                    rtol=1e-10, atol=1e-12)
    zeta, x, zdot, xdot = sol.y
    moment = M0 * np.cos(Om * t_last)
    E_damper = np.trapezoid(system.c_a * xdot**2, t_last)
    E_input = np.trapezoid(moment * zdot, t_last)
    return t_last - t_last[0], x, xdot, zeta, moment, E_damper, E_input


def energy(rotor="bo105", a=0.7, alpha_m=0.05, zeta_a=0.3, alpha_f=1.0, nu_zeta=0.7, lag_amplitude_deg=1.0,
           power_frequency_hz=THESIS_FREQUENCY_HZ, n_revolutions=30, n_per_rev=400) -> xr.Dataset:
    """Section 7.2.3: energy per cycle and power for one absorber, closed form and time integration.

    Plain parameters: ``rotor`` (package rotor name, rotor file path or Rotor), absorber ``a``, ``alpha_m``,
    ``zeta_a``, ``alpha_f``; ``nu_zeta`` (/rev) of the 2-dof model; lag
    amplitude (deg); ``power_frequency_hz`` (the thesis' 6.6 Hz) for the
    quoted power; time-integration length and resolution.

    Variables (scalars unless noted): ``absorber_amplitude`` (ft and %R),
    ``damper_constant`` (lbf s/ft), ``energy_per_cycle`` (closed form, ft lbf),
    ``energy_per_cycle_simulated`` (damper work, time integration),
    ``energy_input_simulated`` (work of the lag moment), ``power_rotor_frequency``
    (W, at ``Omega / 2 pi``), ``power_thesis_frequency`` (W, at
    ``power_frequency_hz``), ``energy_per_cycle_c_at_1rev`` (the closed form
    with ``c_a = 2 zeta_a m_a Omega``, see the docs); over ``elapsed_time`` (s) the last
    simulated revolution: ``absorber`` (ft), ``absorber_velocity``, ``damper_force``
    (lbf), ``lag`` (deg).
    """
    r, (m, R, Om) = rotor_scales(rotor)
    X, c_a, E = closed_form(m, R, Om, a, zeta_a, alpha_m, alpha_f, nu_zeta, lag_amplitude_deg)
    system = ns.two_dof(m, R, Om, a, alpha_m, zeta_a, alpha_f=alpha_f, nu_zeta=nu_zeta)
    t, x, xdot, zeta, _, E_sim, E_in = simulate_cycle(system, lag_amplitude_deg, n_revolutions, n_per_rev)
    c_1rev = 2.0 * zeta_a * system.m_a * Om
    f_rotor = Om / (2 * np.pi)
    scalars = {
        "absorber_amplitude": (float(X), "ft", "1/rev absorber amplitude for the lag amplitude (2-dof FRF)"),
        "absorber_amplitude_percent_R": (100 * float(X) / R, "percent", "absorber amplitude / R"),
        "simulated_absorber_amplitude": (0.5 * float(x.max() - x.min()), "ft",
                                         "absorber amplitude over the last simulated revolution"),
        "damper_constant": (float(c_a), "lbf s/ft", "absorber damper c_a = 2 zeta_a m_a omega_a"),
        "absorber_mass": (system.m_a, "slug", "absorber mass alpha_m m R"),
        "blade_mass": (m * R, "slug", "blade mass m R (uniform blade, Table C-2)"),
        "energy_per_cycle": (float(E), "ft lbf", "energy dissipated per revolution, Eq. 7.1 closed form"),
        "energy_per_cycle_simulated": (E_sim, "ft lbf", "damper work over one simulated steady revolution"),
        "energy_input_simulated": (E_in, "ft lbf", "work of the lag moment over the same revolution"),
        "power_rotor_frequency": (float(E) * f_rotor * FT_LBF_TO_J, "W",
                                  "dissipated power at the rotor frequency Omega / 2 pi"),
        "power_thesis_frequency": (float(E) * power_frequency_hz * FT_LBF_TO_J, "W",
                                   "dissipated power at power_frequency_hz"),
        "energy_per_cycle_c_at_1rev": (np.pi * c_1rev * Om * float(X) ** 2, "ft lbf",
                                       "Eq. 7.1 with c_a = 2 zeta_a m_a Omega (damping referenced to 1/rev)"),
    }
    data = {k: variable(v, (), u, ln) for k, (v, u, ln) in scalars.items()}
    data |= {
        "absorber": variable(x, ("elapsed_time",), "ft", "absorber displacement (dynamic part)"),
        "absorber_velocity": variable(xdot, ("elapsed_time",), "ft/s", "absorber velocity"),
        "damper_force": variable(system.c_a * xdot, ("elapsed_time",), "lbf", "damper force c_a x'"),
        "lag": variable(np.degrees(zeta), ("elapsed_time",), "degree", "blade lag angle"),
    }
    coords = {
        "elapsed_time": xr.Variable(("elapsed_time",), t,
                                    attrs={"units": "s", "long_name": "time within the last revolution"}),
        **scalar_coordinates(dict(a=a, alpha_m=alpha_m, zeta_a=zeta_a, alpha_f=alpha_f, nu_zeta=nu_zeta),
                             lag_amplitude=(lag_amplitude_deg, "degree", "lag amplitude"),
                             power_frequency=(power_frequency_hz, "Hz", "frequency used for power_thesis_frequency"),
                             rotor_frequency=(f_rotor, "Hz", "rotor frequency Omega / 2 pi")),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs["rotor"] = r.name
    return ds


def power_map(a, zeta_a, alpha_m, alpha_f, rotor="bo105", nu_zeta=0.7, lag_amplitude_deg=1.0) -> xr.Dataset:
    """Energy per revolution and power available over the S2 grid (closed form, Eq. 7.1), vectorized.

    Variables over ``a, zeta_a, alpha_m, alpha_f``: ``absorber_amplitude``
    (ft), ``energy_per_cycle`` (ft lbf), ``power`` (W at the rotor frequency).
    """
    r, (m, R, Om) = rotor_scales(rotor)
    g = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f, nu_zeta=nu_zeta)
    v = g.values
    X, _, E = closed_form(m, R, Om, v["a"], v["zeta_a"], v["alpha_m"], v["alpha_f"], v["nu_zeta"],
                          lag_amplitude_deg)
    data = {
        "absorber_amplitude": variable(X, g.dims, "ft", "1/rev absorber amplitude for the lag amplitude"),
        "energy_per_cycle": variable(E, g.dims, "ft lbf", "energy dissipated per revolution (Eq. 7.1)"),
        "power": variable(E * Om / (2 * np.pi) * FT_LBF_TO_J, g.dims, "W", "dissipated power at the rotor frequency"),
    }
    coords = {**g.coords, "lag_amplitude": xr.Variable((), float(lag_amplitude_deg),
                                                       attrs={"units": "degree", "long_name": "lag amplitude"})}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs["rotor"] = r.name
    return ds


def claims(energy_ds: xr.Dataset, thesis_claims) -> pd.DataFrame:
    """The S7 rows of the thesis claims from the :func:`energy` dataset (``thesis_claims``: the claims
    CSV path or frame)."""
    thesis_claims = load_thesis_claims(thesis_claims)
    e = float(energy_ds["energy_per_cycle"])
    alt = float(energy_ds["energy_per_cycle_c_at_1rev"])
    sim = float(energy_ds["energy_per_cycle_simulated"])
    X = float(energy_ds["absorber_amplitude"])
    rows = [claim_row(
        "S7.energy_per_cycle", thesis_value(thesis_claims, "S7.energy_per_cycle"), e, "ft-lb",
        note=(f"pi c_a Omega X^2 with X = {X:.3f} ft ({float(energy_ds['absorber_amplitude_percent_R']):.2f} %R, "
              f"2-dof FRF at 1/rev), c_a = 2 zeta_a m_a omega_a = {float(energy_ds['damper_constant']):.3f} lbf s/ft; "
              f"time integration {sim:.2f} ft-lb. With c_a = 2 zeta_a m_a Omega (damping referenced to 1/rev "
              f"instead of the absorber frequency) the same formula gives {alt:.1f} ft-lb, the thesis' ~120: "
              "the thesis probably used that damper constant"))]
    p = float(energy_ds["power_thesis_frequency"])
    rows.append(claim_row(
        "S7.power", thesis_value(thesis_claims, "S7.power"), p, "W",
        note=(f"computed energy x {float(energy_ds['power_frequency']):g} Hz ({p / WATT_PER_HP:.2f} hp); at the "
              f"Table C-2 rotor frequency {float(energy_ds['rotor_frequency']):.2f} Hz: "
              f"{float(energy_ds['power_rotor_frequency']):.0f} W; the thesis' 120 ft-lb x 6.6 Hz = "
              f"{120 * 6.6 * FT_LBF_TO_J:.0f} W")))
    return study_table(rows, thesis_claims, "S7")
