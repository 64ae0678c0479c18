"""Study S6 (thesis Chapter 6): device concepts for the radial absorber.

Three parts, each a study function returning an :class:`xarray.Dataset`:

* :func:`fluid_elastic` -- the radial fluid-elastic absorber of Section 6.1
  (Eq. 6.2, model :mod:`rotorabs.models.fluid_elastic`): lag and device modes
  over the tuning-mass ratio ``mu_t = m_at / m_ap`` and the tuning-port area
  ratio ``G``, nondimensional as Chapter 2;
* :func:`nonlinear_spring` -- the piecewise spring of Section 6.2.1
  (Eqs. 6.3-6.5, :mod:`rotorabs.models.nonlinear_spring`), dimensional, on the
  BO-105-type rotor of Table C-2: time histories from rest with the centrifugal
  load on and a lag impulse after the start-up transient, damping by
  logarithmic decrement, static displacement;
* :func:`euler_spring` -- the post-buckled (Euler) spring of Sections
  6.2.2-6.2.3 (Eq. 6.6, :mod:`rotorabs.models.euler_spring`): force-displacement
  family over rotor speed (Fig. 6-7) and lag damping over a spin-up.

Mode labels ``lag`` / ``absorber`` by energy share as in :mod:`rotorabs.studies.s2`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import linear, rotors
from rotorabs.claims import claim_row, load_thesis_claims, not_covered_row, study_table, thesis_value
from rotorabs.datasets import variable
from rotorabs.models import euler_spring as euler
from rotorabs.models import fluid_elastic as fe
from rotorabs.models import nonlinear_spring as ns
from rotorabs.models import rigid_blade_radial
from rotorabs.studies.grid import labelled_coordinate, parameter_grid, scalar_coordinates
from rotorabs.studies.two_dof import MODES, labelled_modes, modal_variables

FT_TO_IN = 12.0
STATIC_LIMIT = 0.017
"""Static displacement /R of the piecewise spring (Section 6.2.1): the device target, and the chosen
``x_static`` of Eq. 6.4 (the thesis states only this result; Eq. 6.4 makes it the equilibrium)."""
MU_T_MAX = 0.1
"""Largest tuning-mass ratio counted as a practical fluid-elastic device (assumption, see docs)."""


# --------------------------------------------------------------------------- fluid-elastic absorber

def default_mu_t(n=61):
    """Tuning-mass ratios ``mu_t``: ``n`` log-spaced points on [1e-3, 1] (fluid mass up to the primary mass)."""
    return np.geomspace(1e-3, 1.0, n)


def default_G(n=99):
    """Port area ratios ``G``: ``n`` points on [1, 50]."""
    return np.linspace(1.0, 50.0, n)


def fluid_elastic(a, zeta_a, alpha_m, alpha_f, mu_t, G, nu_zeta=0.7, zeta_L=0.0,
                  spring=fe.SPRING_CONVENTIONS) -> xr.Dataset:
    """Radial fluid-elastic absorber (Eq. 6.2): modes over ``mu_t`` and ``G``.

    Parameters are scalars or 1-D sequences (dimensions in the order ``a,
    zeta_a, alpha_m, alpha_f, mu_t, G, nu_zeta, zeta_L``); ``spring`` lists the
    spring conventions (dimension ``spring``): ``"retuned"`` (``alpha_f``,
    ``zeta_a`` of the device's own mode with its effective mass) and
    ``"chapter2"`` (the Chapter-2 spring and damper of the primary mass).

    Variables: the labelled modal variables (``damping_ratio``, ``frequency``
    /rev, ...) over ``mode``; ``static_offset`` (x_s / R of the primary mass
    under the centrifugal load; negative: pushed inboard; NaN or huge near a
    static divergence); ``coupling_factor`` ``(m_ap - (G-1) m_at)/m_ap`` and
    ``effective_mass_factor`` ``(m_ap + (G-1)^2 m_at)/m_ap``.
    """
    g = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f, mu_t=mu_t, G=G,
                       nu_zeta=nu_zeta, zeta_L=zeta_L)
    v = g.values
    args = tuple(v[k] for k in ("a", "zeta_a", "alpha_m", "alpha_f", "nu_zeta", "zeta_L", "mu_t", "G"))
    springs = list(spring)
    mats = [fe.matrices(*args, spring=s) for s in springs]
    M, C, K = (np.stack([m[k] for m in mats]) for k in range(3))
    W = np.stack([fe.energy_weights(*args, spring=s) for s in springs])
    result, share = labelled_modes(M, C, K, W)
    dims = ("spring",) + g.dims
    offset = np.stack([fe.static_offset(v["a"], v["alpha_f"], v["nu_zeta"], v["mu_t"], v["G"], s)
                       for s in springs])
    data = {
        **modal_variables(result, share, dims + ("mode",)),
        "static_offset": variable(offset, dims, "1", "static offset of the primary mass / R"),
        "coupling_factor": variable(fe.coupling_factor(v["mu_t"], v["G"]), g.dims, "1",
                                    "Coriolis coupling left, (m_ap - (G-1) m_at) / m_ap"),
        "effective_mass_factor": variable(fe.effective_mass_factor(v["mu_t"], v["G"]), g.dims, "1",
                                          "effective radial inertia (m_ap + (G-1)^2 m_at) / m_ap"),
    }
    coords = {**g.coords,
              "spring": labelled_coordinate("spring", springs, "spring and damper convention"),
              "mode": labelled_coordinate("mode", MODES, "mode label by energy participation")}
    return xr.Dataset(data, coords=coords)


def fluid_elastic_best(ds: xr.Dataset, static_limit=STATIC_LIMIT, mu_t_max=MU_T_MAX, spring="retuned") -> dict:
    """Largest stable lag damping (percent) over the grid, unconstrained and for a practical device.

    Practical: ``|x_s| <= static_limit`` (the purpose of the device) and
    ``mu_t <= mu_t_max`` (a fluid column lighter than the primary mass).

    Returns ``{"best", "best_constrained", "at", "at_constrained"}``; ``at``
    maps each swept coordinate to its value at the optimum.
    """
    case = ds.sel(spring=spring)
    lag = 100.0 * case["damping_ratio"].sel(mode="lag")
    stable = (case["damping_ratio"] > 0).all("mode")
    lag = lag.where(stable)

    def where(da):
        idx = da.argmax(...)
        return float(da.isel(idx)), {k: float(da[k].isel({k: i})) for k, i in idx.items()}

    best, at = where(lag.fillna(-np.inf))
    constrained = lag.where((np.abs(case["static_offset"]) <= static_limit) & (case["mu_t"] <= mu_t_max))
    best_c, at_c = where(constrained.fillna(-np.inf))
    return {"best": best, "at": at, "best_constrained": best_c, "at_constrained": at_c}


# --------------------------------------------------------------------------- piecewise nonlinear spring

def rotor_system(rotor, a, alpha_m, zeta_a, nu_zeta, alpha_f=1.0):
    """Dimensional 2-dof system (:func:`rotorabs.models.nonlinear_spring.two_dof`) of ``rotor`` and the rotor."""
    r = rotors.load(rotor)
    m, R, Omega = (float(r.value(k)) for k in ("mass_per_length", "radius", "rotor_speed"))
    return ns.two_dof(m, R, Omega, a, alpha_m, zeta_a, alpha_f=alpha_f, nu_zeta=nu_zeta), r


NONLINEAR_CASES = ("piecewise", "piecewise_inboard_kink", "constant_tuned")


def nonlinear_spring(rotor="bo105", a=0.3, alpha_m=0.05, zeta_a=0.3, nu_zeta=0.7, x_static=STATIC_LIMIT,
                     t_end=10.0, t_impulse=5.0, impulse_lag_deg=1.0, kink_fraction=0.9, n_cycles=3,
                     n_out=4001, force_range=(0.0, 2.0), n_force=401, mean_window=1.0,
                     stations=(0.3, 0.5, 0.7)) -> xr.Dataset:
    """Section 6.2.1: the piecewise spring on the 2-dof blade (Eq. 6.3), time simulation from rest.

    Parameters (plain): ``rotor`` (uniform blade: mass per length, radius,
    rotor speed) is a package rotor name, a path to a rotor YAML or a loaded
    Rotor; absorber ``a`` (/R), ``alpha_m``,
    ``zeta_a``; ``nu_zeta`` the rotating lag frequency (/rev) of the 2-dof
    model; ``x_static`` the chosen static displacement (/R, Eq. 6.4);
    ``t_end``, ``t_impulse`` (s); ``impulse_lag_deg`` sizes the lag impulse
    ``H = I_eff omega_zeta * impulse_lag_deg`` (the lag amplitude it would give
    an undamped lag oscillator, deg); ``kink_fraction`` places the kink of the
    validation case; ``n_cycles`` peaks for the log decrement;
    ``force_range`` (ft) and ``n_force`` for the force-displacement curve;
    ``mean_window`` (s) the stretch before the impulse averaged for
    ``settled_displacement``; ``stations`` (a / R) where the constant tuned
    spring's static deflection is given (Section 5.8.1.2 quotes a = 0.3, 0.5, 0.7).

    Cases (dimension ``case``): ``piecewise`` (Eqs. 6.4, 6.5 as printed; the
    static equilibrium is the kink itself), ``piecewise_inboard_kink`` (kink
    at ``kink_fraction * x_static``; equilibrium on the tuned branch, the
    linear reference for small motion) and ``constant_tuned`` (Chapter 2's
    constant tuned spring).

    Variables: ``lag`` (deg) and ``absorber`` (ft) over ``case, elapsed_time`` (s from the start of the simulation);
    ``log_decrement_damping`` (1) per case; ``static_displacement`` (ft,
    the closed-form equilibrium of the spring under the centrifugal load) and
    ``settled_displacement`` (ft, mean of the simulated absorber displacement
    over ``mean_window`` before the impulse) per case;
    ``constant_spring_static_displacement`` (ft, over ``station``: the static
    balance of the constant spring tuned to ``alpha_f = 1``,
    :func:`rotorabs.models.rigid_blade_radial.static_offset` times R);
    ``eigen_damping`` (1, lag and absorber modes of the linear system about
    the equilibrium on the tuned branch, the same for every case);
    ``spring_force`` and ``centrifugal_force`` (lbf) over ``displacement`` (ft).
    """
    system, r = rotor_system(rotor, a, alpha_m, zeta_a, nu_zeta)
    R = system.R
    springs = {
        "piecewise": ns.PiecewiseSpring.thesis(system, x_static * R),
        "piecewise_inboard_kink": ns.PiecewiseSpring.thesis(system, x_static * R, kink_fraction),
        "constant_tuned": None,
    }
    H = system.M[0, 0] * system.omega_zeta * np.radians(impulse_lag_deg)
    lag, absorber, decay, static, settled = [], [], [], [], []
    for name in NONLINEAR_CASES:
        t, q, _ = ns.simulate(system, springs[name], t_end, t_impulse, H, n_out=n_out)
        settled.append(q[(t >= t_impulse - mean_window) & (t < t_impulse), 1].mean())
        lag.append(np.degrees(q[:, 0]))
        absorber.append(q[:, 1])
        decay.append(ns.log_decrement(t, q[:, 0], t_impulse, n_cycles)[0])
        sp = springs[name]
        static.append(system.f_static[1] / system.K[1, 1] if sp is None else ns.static_equilibrium(system, sp))
    modes = linear.modal_analysis(system.M, system.C, system.K)
    weights = np.array([system.M[0, 0], system.m_a]) * np.array([1.0, 1.0])
    labelled = linear.label_modes(modes, weights * np.array([1.0, R**2]) / system.I_b, [[0], [1]])
    disp = np.linspace(*force_range, n_force)
    pw = springs["piecewise"]
    data = {
        "lag": variable(np.array(lag), ("case", "elapsed_time"), "degree", "blade lag angle"),
        "absorber": variable(np.array(absorber), ("case", "elapsed_time"), "ft", "absorber radial displacement"),
        "log_decrement_damping": variable(np.array(decay), ("case",), "1",
                                          f"lag damping ratio from the log decrement of {n_cycles} cycles "
                                          "after the impulse"),
        "static_displacement": variable(np.array(static), ("case",), "ft",
                                        "absorber static displacement under the centrifugal load"),
        "constant_spring_static_displacement": variable(
            rigid_blade_radial.static_offset(stations, 1.0, nu_zeta) * R, ("station",), "ft",
            "absorber static displacement under the centrifugal load with the constant spring tuned to "
            "alpha_f = 1"),
        "settled_displacement": variable(np.array(settled), ("case",), "ft",
                                         f"mean simulated absorber displacement over {mean_window:g} s before "
                                         "the impulse"),
        "eigen_damping": variable(labelled.damping_ratio, ("mode",), "1",
                                  "modal damping ratio of the linear system on the tuned branch"),
        "eigen_frequency": variable(labelled.frequency / (2 * np.pi), ("mode",), "Hz",
                                    "modal frequency (undamped) of the linear system on the tuned branch"),
        "spring_force": variable(pw.force(disp), ("displacement",), "lbf", "piecewise spring force (Fig. 6-3)"),
        "tuned_spring_force": variable(system.k_a * disp, ("displacement",), "lbf",
                                       "constant tuned spring force"),
        "centrifugal_force": variable(system.m_a * system.Omega**2 * (system.a + disp), ("displacement",),
                                      "lbf", "centrifugal force on the absorber"),
        "k_static": variable(pw.k_static, (), "lbf/ft", "static-branch stiffness (Eq. 6.4)"),
        "k_dynamic": variable(pw.k_dynamic, (), "lbf/ft", "tuned-branch stiffness (Eq. 6.5)"),
        "x_static": variable(x_static * R, (), "ft", "chosen static displacement (kink of Eq. 6.4)"),
        "lag_impulse": variable(H, (), "lbf ft s", "lag moment impulse"),
        "absorber_mass": variable(system.m_a, (), "slug", "absorber mass"),
    }
    coords = {
        "case": labelled_coordinate("case", NONLINEAR_CASES, "absorber spring"),
        "elapsed_time": xr.Variable(("elapsed_time",), t,
                                    attrs={"units": "s", "long_name": "time from the start of the simulation"}),
        "mode": labelled_coordinate("mode", MODES, "mode label by energy participation"),
        "station": xr.Variable(("station",), np.asarray(stations, dtype=float),
                               attrs={"units": "1", "long_name": "absorber station a / R"}),
        "displacement": xr.Variable(("displacement",), disp, attrs={"units": "ft",
                                                                      "long_name": "absorber displacement"}),
        **scalar_coordinates(dict(a=a, alpha_m=alpha_m, zeta_a=zeta_a, nu_zeta=nu_zeta),
                             kink_fraction=(kink_fraction, "1", "kink / x_static of the inboard-kink case"),
                             t_impulse=(t_impulse, "s", "time of the lag impulse"),
                             radius=(R, "ft", "rotor radius")),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs["rotor"] = r.name
    return ds


# --------------------------------------------------------------------------- Euler spring

EULER_DESIGNS = ("linear", "euler_fixed_length", "euler_variable_length")


def euler_spring(rotor="bo105", a=0.3, alpha_m=0.05, zeta_a=0.3, nu_zeta=0.7, rpm_fraction=None,
                 curve_rpm_fraction=(0.4, 0.6, 0.8, 1.0), margin=0.99, x_static=STATIC_LIMIT,
                 displacement_max=0.4, n_displacement=401) -> xr.Dataset:
    """Sections 6.2.2-6.2.3: Euler spring, force-displacement over RPM (Fig. 6-7) and spin-up damping.

    ``rotor`` (uniform blade: mass per length, radius, rotor speed) is a
    package rotor name, a path to a rotor YAML or a loaded Rotor.
    The lag frequency ``omega_zeta = nu_zeta Omega_0`` is constant over speed
    (hub-hinge 2-dof model, spring-restrained hinge without centrifugal
    stiffening); the damper ``c_a`` is the full-speed one. Designs (dimension
    ``design``):

    * ``linear`` -- Chapter 2's constant spring, tuned at full speed;
    * ``euler_fixed_length`` -- column designed at full speed (``P_cr0 =
      margin * F_cf``, post-buckled slope = Eq. 6.5), same column at every
      speed: below the speed at which the centrifugal load reaches ``P_cr0`` the
      column is not buckled and the absorber sits on the stiff branch;
    * ``euler_variable_length`` -- the column shortened with speed so that
      ``P_cr = margin * F_cf`` at every speed (Fig. 6-8).

    The pre-buckled stiffness is the Eq. 6.4 static stiffness for
    ``x_static`` (/R) at full speed (assumption). Variables over ``design,
    rpm_fraction``: ``damping_ratio`` (``mode``), ``frequency`` (Hz),
    ``tangent_stiffness`` (lbf/ft), ``alpha_f`` (NaN where the net absorber
    stiffness is negative: static divergence), ``critical_load`` (lbf);
    over ``curve_rpm_fraction, displacement``: ``spring_force`` and
    ``centrifugal_force`` (lbf, Fig. 6-7).
    """
    system, r = rotor_system(rotor, a, alpha_m, zeta_a, nu_zeta)
    R, Om0, m_a, a_d = system.R, system.Omega, system.m_a, system.a
    w_z = system.omega_zeta
    frac = np.linspace(0.3, 1.1, 161) if rpm_fraction is None else np.asarray(rpm_fraction, dtype=float)
    Om = frac * Om0
    k_t = ns.tuned_stiffness(m_a, w_z, Om0)
    k_pre = ns.static_stiffness(m_a, Om0, a_d, x_static * R)
    P0 = margin * m_a * Om0**2 * a_d  # design critical load (equilibrium offsets are small vs a)
    L0 = P0 / (2.0 * k_t)
    EI = P0 * L0**2 / np.pi**2

    def tangent(P, L, Omega):
        """Spring slope at the equilibrium: post-buckled once the load at ``x_cr`` exceeds ``P_cr``.

        A post-buckled slope below ``m_a Omega^2`` leaves no stable equilibrium near ``x_cr``
        (static divergence); it is kept, so the absorber mode shows the instability.
        """
        buckled = m_a * Omega**2 * (a_d + P / k_pre) > P
        return np.where(buckled, euler.post_buckled_stiffness(P, L), k_pre)

    P_var = margin * m_a * Om**2 * a_d
    L_var = np.sqrt(np.pi**2 * EI / P_var)
    designs = {
        "linear": (np.full_like(Om, np.inf), np.full_like(Om, k_t)),
        "euler_fixed_length": (np.full_like(Om, P0), np.full_like(Om, L0)),
        "euler_variable_length": (P_var, L_var),
    }
    k_loc, P_cr = [], []
    for name in EULER_DESIGNS:
        P, L = designs[name]
        if name == "linear":
            k_loc.append(np.full_like(Om, k_t))
            P_cr.append(np.full_like(Om, np.nan))
            continue
        k_loc.append(tangent(P, L, Om))
        P_cr.append(P)
    k_loc = np.array(k_loc)
    nu = w_z / Om
    M, C, K = rigid_blade_radial.matrices(a, 0.0, alpha_m, 1.0, nu, 0.0)
    M, C, K = (np.broadcast_to(X, k_loc.shape + (2, 2)).copy() for X in (M, C, K))
    C[..., 1, 1] = system.c_a / (m_a * Om)
    K[..., 1, 1] = k_loc / (m_a * Om**2) - 1.0
    weights = np.stack(np.broadcast_arrays(M[..., 0, 0], 3.0 * alpha_m), axis=-1)
    result, share = labelled_modes(M, C, K, weights)
    with np.errstate(invalid="ignore"):
        alpha_f = np.sqrt(K[..., 1, 1]) / nu
    dims = ("design", "rpm_fraction")
    disp = np.linspace(0.0, displacement_max, n_displacement)
    cf = np.asarray(curve_rpm_fraction, dtype=float)
    P_c = margin * m_a * (cf * Om0) ** 2 * a_d
    L_c = np.sqrt(np.pi**2 * EI / P_c)
    curves = np.array([euler.force(disp, p, L, k_pre) for p, L in zip(P_c, L_c, strict=True)])
    data = {
        "damping_ratio": variable(result.damping_ratio, dims + ("mode",), "1", "modal damping ratio"),
        "frequency": variable(result.frequency * Om[:, None] / (2 * np.pi), dims + ("mode",), "Hz",
                              "modal frequency (undamped, |s|)"),
        "lag_energy_share": variable(share, dims + ("mode",), "1", "share of modal kinetic energy in the lag angle"),
        "tangent_stiffness": variable(k_loc, dims, "lbf/ft", "absorber spring slope at the equilibrium"),
        "alpha_f": variable(alpha_f, dims, "1", "absorber rotating frequency / lag frequency (NaN: divergent)"),
        "critical_load": variable(np.array(P_cr), dims, "lbf", "critical load of the Euler column (Eq. 6.6)"),
        "spring_force": variable(curves, ("curve_rpm_fraction", "displacement"), "lbf",
                                 "Euler spring force, column length following the speed (Fig. 6-7)"),
        "centrifugal_force": variable(m_a * (cf[:, None] * Om0) ** 2 * (a_d + disp[None, :]),
                                      ("curve_rpm_fraction", "displacement"), "lbf",
                                      "centrifugal force on the absorber"),
        "column_length_full_speed": variable(L0, (), "ft", "Euler column length at full speed"),
        "column_EI": variable(EI, (), "lbf ft2", "Euler column bending stiffness"),
        "k_pre": variable(k_pre, (), "lbf/ft", "pre-buckled (static) stiffness"),
        "k_tuned": variable(k_t, (), "lbf/ft", "tuned stiffness at full speed (Eq. 6.5)"),
    }
    coords = {
        "design": labelled_coordinate("design", EULER_DESIGNS, "absorber spring design"),
        "rpm_fraction": xr.Variable(("rpm_fraction",), frac, attrs={"units": "1",
                                                                      "long_name": "rotor speed / full speed"}),
        "mode": labelled_coordinate("mode", MODES, "mode label by energy participation"),
        "curve_rpm_fraction": xr.Variable(("curve_rpm_fraction",), cf,
                                          attrs={"units": "1", "long_name": "rotor speed / full speed"}),
        "displacement": xr.Variable(("displacement",), disp, attrs={"units": "ft",
                                                                      "long_name": "absorber displacement"}),
        "margin": xr.Variable((), float(margin), attrs={"units": "1",
                                                        "long_name": "critical load / centrifugal load"}),
    }
    ds = xr.Dataset(data, coords=coords)
    ds.attrs["rotor"] = r.name
    return ds


# --------------------------------------------------------------------------- claims

def claims(fluid: xr.Dataset, nonlinear: xr.Dataset, thesis_claims,
           static_limit=STATIC_LIMIT, mu_t_max=MU_T_MAX) -> pd.DataFrame:
    """The S6 rows of the thesis claims from the :func:`fluid_elastic` and :func:`nonlinear_spring` datasets
    (``thesis_claims``: the claims CSV path or frame)."""
    thesis_claims = load_thesis_claims(thesis_claims)
    rows = []
    best = fluid_elastic_best(fluid, static_limit, mu_t_max)
    at = ", ".join(f"{k} = {v:.4g}" for k, v in best["at"].items())
    at_c = ", ".join(f"{k} = {v:.4g}" for k, v in best["at_constrained"].items())
    ranges = ", ".join(f"{d} in [{float(fluid[d].min()):g}, {float(fluid[d].max()):g}]"
                       for d in ("mu_t", "G") if d in fluid.dims)
    cid = "S6.fluid_elastic.max_damping"
    rows.append(claim_row(
        cid, thesis_value(thesis_claims, cid), best["best_constrained"], "%",
        note=(f"retuned device, best lag damping among practical devices (static offset at most "
              f"{static_limit:g} R, the Section 6.2.1 target; mu_t <= {mu_t_max:g}) over {ranges}: at {at_c}. "
              f"Unconstrained the "
              f"best is {best['best']:.2f} % at {at} (the Chapter-2 limit: a vanishing or co-moving tuning "
              "mass, or a fluid mass acting as the absorber). The thesis does not state its ranges; "
              "the value depends on these two practical limits")))
    pw = nonlinear.sel(case="piecewise")
    ref = nonlinear.sel(case="piecewise_inboard_kink")
    const = nonlinear.sel(case="constant_tuned")
    eig = 100.0 * float(nonlinear["eigen_damping"].sel(mode="lag"))
    cid = "S6.nonlinear_spring.lag_damping"
    rows.append(claim_row(
        cid, thesis_value(thesis_claims, cid), 100.0 * float(pw["log_decrement_damping"]), "%",
        note=(f"Eqs. 6.4/6.5 as printed put the static equilibrium exactly at the kink: the absorber bounces "
              f"on the stiff branch and the lag decays slowly. With the kink just inboard of the equilibrium "
              f"(tuned branch) the same simulation and log decrement give "
              f"{100 * float(ref['log_decrement_damping']):.1f} %, the constant tuned spring "
              f"{100 * float(const['log_decrement_damping']):.1f} % (the thesis' ~12 %); the eigen-analysis "
              f"lag mode is {eig:.1f} % (log decrement of the lag angle mixes the two close modes)")))
    R = float(nonlinear["radius"])
    cid = "S6.nonlinear_spring.static"
    rows.append(not_covered_row(thesis_claims, cid, (
        f"an input, not a result: Eq. 6.4 sets k_static so that the spring alone balances the centrifugal "
        f"load at the chosen x_static, so the static equilibrium is x_static by construction; the thesis "
        f"states no other quantity (stiffness, kink) that fixes it, and its 0.017 R is used here as that "
        f"input (x_static = {float(nonlinear['x_static']) / R:.4g} R). Computed for that spring: equilibrium "
        f"{float(pw['static_displacement']) / R:.4g} R ({FT_TO_IN * float(pw['static_displacement']):.2f} in, "
        f"thesis 3.3 in); mean of the simulated start-up before the impulse "
        f"{float(pw['settled_displacement']) / R:.4g} R (the bilinear transient has not fully decayed)")))
    cid = "S6.constant_spring.static"
    rows.append(claim_row(cid, thesis_value(thesis_claims, cid), float(const["static_displacement"]), "ft",
                          note="constant tuned spring: x = a R / nu_zeta^2 (nu_zeta = 0.7)"))
    return study_table(rows, thesis_claims, "S6")
