"""Study S5 part 2 and SD: aeroelastic response, propulsive trim, blade and hub loads (thesis 5.5-5.8,
Appendix D).

Plain-parameter functions returning :class:`xarray.Dataset` objects passed through
:func:`rotorabs.datasets.finalize`. The structural and aerodynamic models are
nondimensional (lengths by ``R``, time by ``1/Omega``); the datasets give deflections by
``R`` and the loads in the thesis' units (lbf, ft lbf) through the rotor's scales
``m0 Omega^2 R^2`` and ``m0 Omega^2 R^3`` (SI rotors converted with 1 lbf = 4.4482216 N,
1 ft lbf = 1.3558179 N m). Coordinates ``a``, ``zeta_a``, ``alpha_m`` (``alpha_m = 0`` is the
baseline blade, without absorber and with the full blade mass), ``psi`` (deg), ``r`` (/R),
``harmonic`` (per rev), ``force`` (``Fx, Fy, Fz``, lbf) and ``moment`` (``Mx, My, Mz``, ft lbf) in the
hub frame (X aft, Y to the advancing side, Z up);
:func:`rotorabs.datasets.side_by_side` puts them side by side over ``component`` as the thesis plots them.

* :func:`bo105_baseline_trim`, :func:`hart1_baseline_trim`: baseline propulsive trim (Tables
  5-2, 5-4); :func:`bo105_absorber_sweep`, :func:`hart1_absorber_sweep`: the absorber cases at
  the baseline controls and orientation (thesis Section 5.8.1), with the baseline.
* :func:`waterbed_frf`: Appendix D, frequency response of the blade with and without the
  absorber.
* Tables: :func:`table_5_2_frame`, :func:`table_5_4_frame`, :func:`percentages_frame`, and the
  claim rows :func:`claim_rows` (the S5 claims table is :func:`rotorabs.studies.s5.claims`).

Rotors: ``rotor`` is a package rotor name (default: the rotor of the function's name), a rotor
file path or a :class:`rotorabs.rotors.Rotor`. The HART I rotor has no airfoil data or fuselage
of its own: ``reference_rotor`` (default the BO-105-type rotor) lends its airfoil (Table C-2) and,
for the trim, the fuselage fractions of its radius and disk area (thesis Section 5.8). Loads are
converted to lbf and ft lbf from the rotor's units (``ft`` rotors are in slug-ft-s already, ``m``
rotors SI).

The absorber is tuned (``alpha_f = 1``) to the baseline blade's first rotating lag frequency
at the structural collective of the rotor file, has a 2.5 % R static offset (static spring)
and the blade mass is scaled by ``1 - alpha_m`` (thesis Section 5.8.1). The absorber's
centrifugal load is carried by the static spring (dynamic response about the offset).
"""

from __future__ import annotations

import logging
import time
from dataclasses import replace

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import failures, rotors
from rotorabs.claims import claim_row, load_thesis_claims, thesis_value
from rotorabs.datasets import complex_parts, finalize, side_by_side, variable
from rotorabs.models.blade import absorber, aero, beam, harmonic_balance, inflow, loads, modes, trim
from rotorabs.progress import Progress
from rotorabs.studies.s5_modes import STATIC_OFFSET

__all__ = ["TABLE_5_2", "TABLE_5_4", "HART1_WEIGHT_N", "COMPONENTS", "trim_values",
           "bo105_baseline_trim", "hart1_baseline_trim", "bo105_absorber_sweep", "hart1_absorber_sweep", "waterbed_frf",
           "table_5_2_frame", "table_5_4_frame", "percentages_frame", "claim_rows", "response"]

LOG = logging.getLogger("rotorabs.job")

TABLE_5_2 = {"theta_75": 9.7, "theta_1c": 2.0, "theta_1s": -7.9, "alpha_s": 4.7, "phi_s": -2.7,
             "theta_tr": 3.4}
"""Thesis Table 5-2, deg."""

TABLE_5_4 = {"theta_75": 6.0, "theta_1c": 2.3, "theta_1s": -6.45, "alpha_s": 5.0, "phi_s": -5.0,
             "T_tr": 220.0}
"""Thesis Table 5-4, deg (``T_tr`` lbf)."""

HART1_WEIGHT_N = 3300.0
"""Notional HART I gross weight, N (assumption): the thesis takes it "from the hover results in
[62]" without printing it; 3300 N is the nominal rotor thrust of the HART I tests
(Splettstoesser, Kube et al., JAHS 42(1), 1997); C_W about 0.0045."""

LBF, FT_LBF = 4.4482216152605, 1.3558179483314
"""N per lbf, N m per ft lbf."""

COMPONENTS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
"""Hub load components (hub frame X aft, Y advancing side, Z up)."""

REFERENCES = ("Bir, Chopra et al., UMARC Theory Manual, UM-AERO 92-02, 1992; Drees, Aircraft "
              "Engineering 21, 1949 (linear inflow); Prouty, Helicopter Performance, Stability, and "
              "Control, 1986, Table 4.3 (fuselage drag area, assumption); Splettstoesser, Kube et al., "
              "JAHS 42(1), 1997 (HART I thrust, assumption)")

LONG = {"theta_75": "collective pitch at 0.75 R", "theta_1c": "lateral cyclic pitch",
        "theta_1s": "longitudinal cyclic pitch", "alpha_s": "forward shaft tilt",
        "phi_s": "lateral shaft tilt (right side down positive)", "theta_tr": "tail rotor collective pitch",
        "T_tr": "tail rotor thrust"}

EQUATIONS = ("X", "Y", "Z", "L", "M", "N", "inflow")

ROOT_LOADS = {"drag_shear": ("v", "shear", "blade root drag (in-plane) shear", "lbf"),
              "vertical_shear": ("w", "shear", "blade root vertical shear", "lbf"),
              "radial_shear": ("u", "shear", "blade root radial shear", "lbf"),
              "lag_moment": ("lag", "moment", "blade root lag bending moment", "ft lbf"),
              "flap_moment": ("flap", "moment", "blade root flap bending moment", "ft lbf")}
SPANWISE = ("drag_shear", "vertical_shear", "radial_shear")


# --------------------------------------------------------------------------- rotor set-up

class RotorSetup:
    """One rotor: blade data, aerodynamics, vehicle, unit scales and the baseline lag frequency.

    ``reference`` None: the rotor's own aerodynamics (Table C-2 layout); else the rotor's Lock
    number, solidity, blade count and root cut-out with the airfoil of ``reference``."""

    def __init__(self, rotor, n_elements, n_modes, reference=None):
        self.rotor = rotors.load(rotor)
        self.name = self.rotor.name
        self.data = rotors.blade_section(self.rotor)
        self.n_elements, self.n_modes = int(n_elements), int(n_modes)
        p = self.rotor.value
        d = self.data
        if reference is None:
            self.params = aero.AeroParameters.from_rotor(self.rotor)
        else:
            ref = aero.AeroParameters.from_rotor(rotors.load(reference))
            self.params = aero.AeroParameters(ref.airfoil, float(p("lock_number")), float(p("solidity")),
                                              int(p("n_blades")), float(p("root_cutout")) / d.radius)
        self.vehicle = None  # set by the trim functions
        units = self.rotor.parameters["radius"].units
        if units not in ("ft", "m"):
            raise ValueError(f"rotor radius in {units!r}: ft (slug-ft-s) or m (SI) expected")
        si = units == "m"
        self.force = d.m0 * d.omega**2 * d.radius**2 / (LBF if si else 1.0)  # lbf
        self.moment = d.m0 * d.omega**2 * d.radius**3 / (FT_LBF if si else 1.0)  # ft lbf
        # lbf per rotor coefficient unit, consistent with loads.hub_coefficient (m0 / (rho pi R^2)
        # = sigma / (N_b F)); differs from rho pi R^2 (Omega R)^2 with the rounded solidity
        self.disk = self.force * self.params.n_blades * self.params.factor / self.params.solidity
        bare = self.system(0.0)
        self.nu_lag = float(modes.analyse(bare).take("lag")[0][0])
        self.baseline = self.build(bare, 0.0)

    def system(self, alpha_m, a=0.5, zeta_a=0.3):
        d = self.data
        if not alpha_m:
            nodes = beam.mesh(self.n_elements, root=d.section.x[0])
            return absorber.attach(beam.assemble(d.section, nodes, collective=d.collective,
                                                 precone=d.precone), None)
        return absorber.blade_with_absorber(d.section, self.n_elements, a, zeta_a, alpha_m, 1.0, self.nu_lag,
                                            static_offset=STATIC_OFFSET, collective=d.collective,
                                            precone=d.precone)

    def build(self, system, alpha_m):
        n = min(self.n_modes + (1 if alpha_m else 0), system.M.shape[-1])
        return trim.Rotor.build(system, self.params, self.data.section, n_modes=n,
                                static_offset=STATIC_OFFSET if alpha_m else 0.0)


def bo105_vehicle(setup, flat_plate):
    """The BO-105-type vehicle of ``setup``'s rotor (:meth:`rotorabs.models.blade.trim.Vehicle.from_rotor`) with
    the equivalent flat-plate area ``flat_plate`` (f_e / A, nondimensional)."""
    return trim.Vehicle.from_rotor(setup.rotor, flat_plate=flat_plate)


def hart1_vehicle(setup, flat_plate, weight_n, reference):
    """Notional HART I fuselage: the fractions of radius and disk area of the ``reference`` rotor's
    vehicle (BO-105, thesis 5.8)."""
    bo = trim.Vehicle.from_rotor(rotors.load(reference), flat_plate=flat_plate)
    return replace(bo, weight=weight_n / LBF / setup.disk, thrust_unknown=True)


# --------------------------------------------------------------------------- trim

def _trim_dataset(setup, t, mu, names, thesis, title, cfg):
    """The trim as a dataset: the angle unknowns over ``quantity`` (``computed``, ``thesis``, degree) and,
    when the tail-rotor thrust is an unknown (HART I), ``tail_rotor_thrust`` and its thesis value (lbf)."""
    vals = np.degrees(t.values)
    angles = [k for k in names if k != "T_tr"]
    extra = {}
    if setup.vehicle.thrust_unknown:
        extra = {"tail_rotor_thrust": variable(t.values[names.index("T_tr")] * setup.disk, (), "lbf",
                                               "tail-rotor thrust T_tr, this model", quantity="T_tr"),
                 "tail_rotor_thrust_thesis": variable(thesis["T_tr"], (), "lbf",
                                                      f"tail-rotor thrust T_tr, {title.split('(')[-1].rstrip(')')}",
                                                      quantity="T_tr")}
    ds = xr.Dataset(
        {"computed": variable(vals[[names.index(k) for k in angles]], "quantity", "degree", "trim angle, this model"),
         "thesis": variable([thesis[k] for k in angles], "quantity", "degree",
                            f"trim angle, {title.split('(')[-1].rstrip(')')}"),
         **extra,
         "description": variable(np.array([LONG[k] for k in angles]), "quantity", "1", "trim unknown"),
         "residual": variable(t.residual, "equation", "1",
                              "final trim residual (force/moment coefficients; inflow ratio)"),
         "max_residual": variable(np.abs(t.residual).max(), (), "1", "largest trim residual"),
         "iterations": variable(t.iterations, (), "1", "Newton iterations of the trim"),
         "mu_inf": variable(mu, (), "1", "flight speed V / (Omega R)"),
         "advance_ratio": variable(t.flight.mu, (), "1", "rotor advance ratio mu_inf cos alpha_s"),
         "induced_inflow": variable(t.induced, (), "1", "mean induced inflow lambda_0"),
         "thrust_coefficient": variable(t.hub_force[2], (), "1", "rotor thrust coefficient C_T"),
         "vehicle_weight_coefficient": variable(setup.vehicle.weight, (), "1", "C_W"),
         "hub_force_coefficient": variable(t.hub_force, "axis", "1", "steady hub force coefficient"),
         "hub_moment_coefficient": variable(t.hub_moment, "axis", "1", "steady hub moment coefficient (by R)"),
         "nu_lag": variable(setup.nu_lag, (), "1", "baseline first rotating lag frequency, per rev")},
        coords={"quantity": variable(np.array(angles), "quantity", "1", "trim unknown (an angle)"),
                "equation": variable(np.array(EQUATIONS), "equation", "1", "trim equation"),
                "axis": variable(np.array(["X", "Y", "Z"]), "axis", "1", "hub frame axis")})
    return finalize(ds, title=title, study="s5", config=cfg, references=REFERENCES)


def bo105_baseline_trim(mu=0.35, n_elements=6, n_modes=8, n_harmonics=5, flat_plate=trim.FLAT_PLATE_AREA,
                        rotor="bo105"):
    """Baseline BO-105-type propulsive trim against thesis Table 5-2.

    Dataset with coordinate ``quantity`` (the six unknowns), ``computed`` and ``thesis`` (deg),
    the residuals over ``equation``, ``iterations``, and the flight state (``mu_inf``,
    ``induced_inflow``) that :func:`bo105_absorber_sweep` reads.
    """
    setup = RotorSetup(rotor, n_elements, n_modes)
    setup.vehicle = bo105_vehicle(setup, flat_plate)
    t = trim.trim(setup.baseline, setup.vehicle, mu, n_harmonics=n_harmonics)
    names = list(trim.UNKNOWNS)
    cfg = {"mu": mu, "n_elements": n_elements, "n_modes": n_modes, "n_harmonics": n_harmonics,
           "flat_plate": flat_plate}
    return _trim_dataset(setup, t, mu, names, TABLE_5_2,
                         "S5 baseline BO-105-type propulsive trim (Table 5-2)", cfg)


def hart1_baseline_trim(mu=0.35, n_elements=20, n_modes=8, n_harmonics=5, flat_plate=trim.FLAT_PLATE_AREA,
                        weight_n=HART1_WEIGHT_N, rotor="hart1", reference_rotor="bo105"):
    """Baseline HART I propulsive trim with the tail-rotor thrust as sixth unknown (Table 5-4).

    Notional fuselage: the BO-105 fractions of radius and disk area (thesis Section 5.8),
    weight ``weight_n`` (N, :data:`HART1_WEIGHT_N`), airfoil of Table C-2 (``reference_rotor``),
    root cut-out ``r_a / R`` of Table C-4. Same layout as :func:`bo105_baseline_trim`, ``T_tr`` in lbf.
    """
    setup = RotorSetup(rotor, n_elements, n_modes, reference=reference_rotor)
    setup.vehicle = hart1_vehicle(setup, flat_plate, weight_n, reference_rotor)
    t = trim.trim(setup.baseline, setup.vehicle, mu, n_harmonics=n_harmonics)
    names = list(trim.UNKNOWNS[:5]) + ["T_tr"]
    cfg = {"mu": mu, "n_elements": n_elements, "n_modes": n_modes, "n_harmonics": n_harmonics,
           "flat_plate": flat_plate, "weight_n": weight_n}
    return _trim_dataset(setup, t, mu, names, TABLE_5_4,
                         "S5 baseline HART I propulsive trim (Table 5-4)", cfg)


# --------------------------------------------------------------------------- response

TABLE_UNITS = {"degree": "deg"}
"""Dataset units -> the units of the thesis tables and the claims table (the rest are the same)."""


def trim_values(trim_ds):
    """``[(quantity, computed, thesis, units), ...]`` of every trim unknown of a trim dataset (the
    angles in degree, then the HART I tail-rotor thrust in lbf)."""
    rows = [(str(q), float(c), float(t), "degree")
            for q, c, t in zip(trim_ds["quantity"].values, trim_ds["computed"].values, trim_ds["thesis"].values)]
    if "tail_rotor_thrust" in trim_ds:
        rows.append(("T_tr", float(trim_ds["tail_rotor_thrust"]), float(trim_ds["tail_rotor_thrust_thesis"]), "lbf"))
    return rows


def trim_state(trim_ds):
    """Controls (rad), shaft tilt ``alpha_s`` (rad), advance ratio ``mu_inf`` and induced inflow (both
    nondimensional, by tip speed) of a trim dataset (:func:`bo105_baseline_trim`)."""
    deg = {str(q): float(v) for q, v in zip(trim_ds["quantity"].values, trim_ds["computed"].values)}
    controls = aero.Controls(*np.radians([deg["theta_75"], deg["theta_1c"], deg["theta_1s"]]))
    return controls, np.radians(deg["alpha_s"]), float(trim_ds["mu_inf"]), float(trim_ds["induced_inflow"])


def response_case(setup, rot, controls, flight, n_harmonics, psi, r):
    """Response, root and spanwise loads, hub loads of one blade system ``rot`` of ``setup`` at fixed controls
    (:func:`trim_state`), azimuths ``psi`` (rad) and stations ``r`` (r/R); loads in the rotor's units."""
    res = rot.respond(controls, flight, n_harmonics)
    bl = loads.force_summation(rot.system, rot.aero, rot.section, res, controls, flight, psi, r=r,
                               static_offset=rot.static_offset)
    q = res.physical(psi)
    b = rot.system.beam
    out = {"tip_lag": q[:, np.flatnonzero(b.free == b.dof("lag", 0, -1))[0]],
           "tip_flap": q[:, np.flatnonzero(b.free == b.dof("flap", 0, -1))[0]],
           "absorber": q[:, -1] if rot.system.absorber is not None else np.zeros(len(psi))}
    for name, (key, kind, _, _) in ROOT_LOADS.items():
        table = bl.shear if kind == "shear" else bl.moment
        scale = setup.force if kind == "shear" else setup.moment
        out[name] = scale * table[key]  # (psi, r)
    root = {**{k: v[:, :1] for k, v in bl.shear.items()}}
    root_m = {k: v[:, :1] for k, v in bl.moment.items()}
    nb = setup.params.n_blades
    F, M = loads.hub_loads(loads.BladeLoads(psi, r[:1], root, root_m), psi, nb, x_root=float(r[0]))
    cF, cM = loads.fourier(F, psi, nb), loads.fourier(M, psi, nb)
    hub = np.concatenate([setup.force * cF, setup.moment * cM], axis=-1)  # (2 nb + 1, 6)
    out["hub"] = np.stack([hub[0], np.hypot(hub[2 * nb - 1], hub[2 * nb])])
    out["hub_all"] = hub
    out["hb_residual"] = res.residual
    return out


def _sweep(setup, trim_ds, a, zeta_a, alpha_m, n_harmonics, n_psi, n_r, title):
    cfg = {"a": list(np.atleast_1d(a)), "zeta_a": list(np.atleast_1d(zeta_a)),
           "alpha_m": list(np.atleast_1d(alpha_m)), "n_elements": setup.n_elements, "n_modes": setup.n_modes,
           "n_harmonics": n_harmonics, "n_psi": n_psi, "n_r": n_r,
           "trim": [value for _, value, _, _ in trim_values(trim_ds)]}
    controls, alpha_s, mu_inf, induced = trim_state(trim_ds)
    flight = setup.baseline.flight(mu_inf, alpha_s, induced)
    nb = setup.params.n_blades
    if n_psi % nb:
        raise ValueError("n_psi must be a multiple of the number of blades")
    psi = 2.0 * np.pi * np.arange(n_psi) / n_psi
    r = np.linspace(float(setup.data.section.x[0]), 1.0, n_r)
    a_, z_, m_ = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (a, zeta_a, alpha_m))
    m_ = m_[m_ > 0]
    masses = np.concatenate([[0.0], m_])
    n_cases = len(a_) * len(z_) * len(m_) + 1
    start = time.perf_counter()
    progress = Progress(n_cases, f"{setup.name} case")
    base = response_case(setup, setup.baseline, controls, flight, n_harmonics, psi, r)
    progress.step("baseline blade")
    shape = (len(a_), len(z_), len(masses))
    store = {k: np.empty(shape + np.shape(v)) for k, v in base.items()}
    ratio = np.full(shape, np.nan)
    for i, ai in enumerate(a_):
        for j, zj in enumerate(z_):
            for k in range(len(masses)):
                store_k = base
                if k:
                    with failures.case(f"{setup.name} absorber sweep", a=ai, zeta_a=zj, alpha_m=masses[k]):
                        system = setup.system(masses[k], ai, zj)
                        store_k = response_case(setup, setup.build(system, masses[k]), controls, flight,
                                                n_harmonics, psi, r)
                    progress.step(f"a={ai:g} zeta_a={zj:g} alpha_m={masses[k]:g}")
                    ab = system.absorber
                    ratio[i, j, k] = float(absorber.static_stiffness(ab.station, ab.mass, STATIC_OFFSET)
                                           / ab.stiffness)
                for key, v in store_k.items():
                    store[key][i, j, k] = v
    D = ("a", "zeta_a", "alpha_m")
    P = D + ("psi",)
    PR = D + ("psi", "r")
    data = {
        "tip_flap": variable(store["tip_flap"], P, "1", "blade tip flap deflection w / R"),
        "tip_lag": variable(store["tip_lag"], P, "1", "blade tip lag deflection v / R (lead positive)"),
        "absorber_displacement": variable(store["absorber"], P, "1",
                                          "absorber dynamic displacement x / R about its static offset"),
        "absorber_static_offset": variable(np.where(masses > 0, STATIC_OFFSET, 0.0), "alpha_m", "1",
                                           "absorber static offset x_s / R (static spring)"),
        "stiffness_ratio": variable(ratio, D, "1", "static / dynamic absorber spring stiffness"),
        "nu_lag": variable(setup.nu_lag, (), "1",
                           "baseline first rotating lag frequency (tuning), per rev"),
        "hub_forces": variable(store["hub"][..., :3], D + ("harmonic", "force"), "lbf",
                               "hub forces: steady value and N_b/rev amplitude"),
        "hub_moments": variable(store["hub"][..., 3:], D + ("harmonic", "moment"), "ft lbf",
                                "hub moments: steady value and N_b/rev amplitude"),
        "hub_forces_fourier": variable(store["hub_all"][..., :3], D + ("coefficient", "force"), "lbf",
                                       "hub force Fourier coefficients [0, 1c, 1s, ...] up to N_b/rev"),
        "hub_moments_fourier": variable(store["hub_all"][..., 3:], D + ("coefficient", "moment"), "ft lbf",
                                        "hub moment Fourier coefficients [0, 1c, 1s, ...] up to N_b/rev"),
        "harmonic_balance_residual": variable(store["hb_residual"], D, "1",
                                              "max-norm of the projected harmonic balance residual"),
        "force_scale": variable(setup.force, (), "lbf", "m0 Omega^2 R^2"),
        "moment_scale": variable(setup.moment, (), "ft lbf", "m0 Omega^2 R^3"),
    }
    for name, (_, _, long, unit) in ROOT_LOADS.items():
        data[name] = variable(store[name], PR, unit, long.replace("blade root ", "") + " (force summation)")
        data[f"root_{name}"] = variable(store[name][..., 0], P, unit, long + f" at r/R = {r[0]:g}")
    labels = harmonic_balance.harmonic_labels(nb)
    ds = xr.Dataset(data, coords={
        "a": variable(a_, "a", "1", "absorber radial position a / R"),
        "zeta_a": variable(z_, "zeta_a", "1", "absorber damping ratio"),
        "alpha_m": variable(masses, "alpha_m", "1", "absorber mass / blade mass (0: baseline blade)"),
        "psi": variable(np.degrees(psi), "psi", "degree", "blade azimuth"),
        "r": variable(r, "r", "1", "span station r / R"),
        "harmonic": variable([0, nb], "harmonic", "1", "harmonic number of the hub loads (per rev)"),
        "coefficient": variable(np.array(labels), "coefficient", "1", "Fourier coefficient label"),
        "force": variable(np.array(COMPONENTS[:3]), "force", "1",
                          "hub force component (X aft, Y advancing side, Z up)"),
        "moment": variable(np.array(COMPONENTS[3:]), "moment", "1",
                           "hub moment component (about X aft, Y advancing side, Z up)")})
    ds = ds.assign({f"trim_{q}": variable(v, (), u, f"baseline trim {q} held for all cases")
                    for q, v, _, u in trim_values(trim_ds)})
    LOG.info("%d cases (%s) in %.1f s", n_cases, setup.name, time.perf_counter() - start)
    return finalize(ds, title=title, study="s5", config=cfg, references=REFERENCES)


def bo105_absorber_sweep(a=(0.3, 0.5, 0.7), zeta_a=(0.3, 0.5, 0.7), alpha_m=(0.01, 0.03, 0.05), *, trim,
                         n_elements=6, n_modes=8, n_harmonics=5, n_psi=72, n_r=41, rotor="bo105"):
    """BO-105-type absorber cases at the baseline trim of ``trim`` (a :func:`bo105_baseline_trim`
    dataset, the workflow input) with the baseline as ``alpha_m = 0``.

    Variables over ``(a, zeta_a, alpha_m, psi)``: ``tip_flap``, ``tip_lag``,
    ``absorber_displacement`` (/R), ``root_drag_shear``, ``root_vertical_shear``,
    ``root_radial_shear`` (lbf), ``root_lag_moment``, ``root_flap_moment`` (ft lbf); over
    ``(..., psi, r)`` the same loads along the span; ``hub_loads`` over ``(..., harmonic,
    component)`` (steady and 4/rev amplitude); ``stiffness_ratio`` over ``(a, zeta_a, alpha_m)``.
    One harmonic balance per case (the strip aerodynamics is single-case), about 0.1 s each (27 cases + baseline: 3 s).
    """
    return _sweep(RotorSetup(rotor, n_elements, n_modes), trim, a, zeta_a, alpha_m, n_harmonics, n_psi, n_r,
                  "S5 BO-105-type absorber sweep: response, blade and hub loads (Figs 5-6...5-113)")


def hart1_absorber_sweep(a=0.5, zeta_a=0.3, alpha_m=(0.01, 0.03, 0.05), *, trim, n_elements=20, n_modes=8,
                         n_harmonics=5, n_psi=72, n_r=41, rotor="hart1", reference_rotor="bo105"):
    """HART I absorber cases (``a = 0.5``, ``zeta_a = 0.3``) at the baseline trim of ``trim``
    (a :func:`hart1_baseline_trim` dataset); layout of :func:`bo105_absorber_sweep`; the airfoil
    of ``reference_rotor``."""
    return _sweep(RotorSetup(rotor, n_elements, n_modes, reference=reference_rotor), trim, a, zeta_a, alpha_m,
                  n_harmonics, n_psi, n_r,
                  "S5 HART I absorber sweep: response, blade and hub loads (Figs 5-114...5-125)")


# --------------------------------------------------------------------------- Appendix D

def _hover_matrices(setup, system):
    """Aerodynamic damping and stiffness of the undeformed blade in hover at the structural
    collective, uniform momentum inflow (iterated on the strip thrust)."""
    st = aero.strip(system, setup.params, setup.data.section)
    controls = aero.Controls(setup.data.collective)
    lam = 0.05
    for _ in range(50):
        flight = aero.Flight(0.0, inflow.uniform_inflow(lam))
        ct = float(st.thrust(0.0, 0.0, np.zeros(1), controls, flight)[0])
        new = np.sqrt(max(ct, 0.0) / 2.0)
        if abs(new - lam) < 1e-13:
            break
        lam = 0.5 * (lam + new)
    _, C_A, K_A = st.matrices(np.zeros(1), controls, aero.Flight(0.0, inflow.uniform_inflow(lam)))
    return C_A[0], K_A[0], lam


def waterbed_frf(a=0.7, zeta_a=0.3, alpha_m=0.05, frequency_max=25.0, n_frequency=2501, n_fine=801,
                 fine_max=2.0, n_elements=6, aerodynamics=True, rotor="bo105"):
    """Frequency response of the BO-105-type blade with and without the absorber (Appendix D).

    A harmonic force ``F e^{i omega psi}`` at the blade tip, in-plane (``input = lag``) or
    vertical (``flap``); outputs the tip lag and flap deflections. Linear structural model
    (the absorber tuned as in the sweep) plus, with ``aerodynamics``, the quasi-steady
    aerodynamic damping and stiffness of the undeformed blade in hover at the structural
    collective (the thesis does not state the excitation, the output or the aerodynamics of
    Figs D-1, D-2). Frequencies ``0 ... frequency_max`` /rev (``n_frequency`` points), refined on
    ``0 ... fine_max`` and at every damped natural frequency so the peaks are resolved.

    Variables: ``frf_real``, ``frf_imag``, ``frf_magnitude`` over ``(alpha_m, output, input,
    frequency)`` (units R per ``m0 Omega^2 R^2``, nondimensional), the ``natural_frequency`` and
    ``damping_ratio`` of the lag/flap/absorber modes over ``(alpha_m, mode)``.
    """
    setup = RotorSetup(rotor, n_elements, 8)
    systems = [setup.system(0.0), setup.system(alpha_m, a, zeta_a)]
    freqs = [np.linspace(0.0, frequency_max, n_frequency), np.linspace(0.0, fine_max, n_fine)]
    mode_names = ["lag1", "flap1", "lag2", "flap2", "absorber"]
    nat = np.full((2, len(mode_names)), np.nan)
    zeta = np.full_like(nat, np.nan)
    mats = []
    for s_i, system in enumerate(systems):
        M, C, K = system.M, system.C.copy(), system.K.copy()
        if aerodynamics:
            C_A, K_A, _ = _hover_matrices(setup, system)
            C, K = C + C_A, K + K_A
        mats.append((M, C, K))
        md = modes.analyse(replace(system, C=C, K=K))
        for kind, count, names in (("lag", 2, ["lag1", "lag2"]), ("flap", 2, ["flap1", "flap2"])):
            f, z, _ = md.take(kind, count)
            for n, fi, zi in zip(names, f, z):
                nat[s_i, mode_names.index(n)] = fi
                zeta[s_i, mode_names.index(n)] = zi
        if system.absorber is not None:
            f, z, _ = md.take("absorber")
            nat[s_i, -1], zeta[s_i, -1] = f[0], z[0]
        # damped natural frequencies of all modes as extra points
        damped = md.damping_ratio > 1e-9  # undamped modes: singular at their frequency, skipped
        freqs.append(np.abs(md.result.damped_frequency[damped]).ravel())
    w = np.unique(np.concatenate(freqs))
    w = w[(w >= 0.0) & (w <= frequency_max)]
    out = np.empty((2, 2, 2, len(w)), complex)
    for s_i, (system, (M, C, K)) in enumerate(zip(systems, mats)):
        b = system.beam
        idx = [int(np.flatnonzero(b.free == b.dof(d, 0, -1))[0]) for d in ("lag", "flap")]
        n = M.shape[-1]
        Z = K[None] - w[:, None, None] ** 2 * M[None] + 1j * w[:, None, None] * C[None]
        F = np.zeros((n, 2))
        F[idx, [0, 1]] = 1.0
        X = np.linalg.solve(Z, np.broadcast_to(F, (len(w), n, 2)))  # (w, n, input)
        out[s_i] = np.moveaxis(X[:, idx, :], 0, -1)  # (output, input, w)
    dims = ("alpha_m", "output", "input", "frequency")
    unit = "1"
    ds = xr.Dataset(
        {**complex_parts("frf", out, dims, unit, "tip deflection / tip force (R per m0 Omega^2 R^2)"),
         "frf_magnitude": variable(np.abs(out), dims, unit, "magnitude of tip deflection / tip force"),
         "natural_frequency": variable(nat, ("alpha_m", "mode"), "1", "damped modal frequency, per rev"),
         "damping_ratio": variable(zeta, ("alpha_m", "mode"), "1", "modal damping ratio")},
        coords={"alpha_m": variable([0.0, float(alpha_m)], "alpha_m", "1", "absorber mass ratio (0: baseline)"),
                "output": variable(np.array(["lag", "flap"]), "output", "1", "tip deflection measured"),
                "input": variable(np.array(["lag", "flap"]), "input", "1", "tip force direction"),
                "frequency": variable(w, "frequency", "1", "excitation frequency, per rev"),
                "mode": variable(np.array(mode_names), "mode", "1", "mode label")})
    cfg = {"a": a, "zeta_a": zeta_a, "alpha_m": alpha_m, "frequency_max": frequency_max,
           "n_frequency": n_frequency, "n_fine": n_fine, "fine_max": fine_max, "n_elements": n_elements,
           "aerodynamics": aerodynamics}
    ds = ds.assign(a=variable(a, (), "1", "absorber radial position a / R"),
                   zeta_a=variable(zeta_a, (), "1", "absorber damping ratio"))
    return finalize(ds, title="SD waterbed effect: blade FRF with and without the absorber (Figs D-1, D-2)",
                    study="sd", config=cfg, references=REFERENCES)


# --------------------------------------------------------------------------- tables and claims

def _trim_frame(trim_ds, thesis_claims, prefix):
    thesis_claims = load_thesis_claims(thesis_claims)
    rows = []
    for q, c, _, u in trim_values(trim_ds):
        cid = f"{prefix}.{q}"
        t = float(thesis_value(thesis_claims, cid))
        rows.append({"quantity": q, "description": LONG[q], "unit": TABLE_UNITS.get(u, u), "thesis": t,
                     "computed": round(c, 2), "difference": round(c - t, 2)})
    return pd.DataFrame(rows)


def table_5_2_frame(trim, thesis_claims):
    """Table 5-2: thesis value / computed / difference (deg); ``thesis_claims`` the claims CSV path or frame."""
    return _trim_frame(trim, thesis_claims, "S5.table5-2")


def table_5_4_frame(trim, thesis_claims):
    """Table 5-4: thesis value / computed / difference (deg, T_tr lbf)."""
    return _trim_frame(trim, thesis_claims, "S5.table5-4")


def _p2p(da):
    return da.max("psi") - da.min("psi")


def _change(ds, name):
    """Percent change of the peak-to-peak value over the baseline (alpha_m = 0), absorber cases only."""
    p = _p2p(ds[name])
    return 100.0 * (p.sel(alpha_m=ds["alpha_m"][1:]) / p.sel(alpha_m=0.0) - 1.0)


def _hub_change(ds, harmonic, components):
    h = side_by_side(ds, ["hub_forces", "hub_moments"], "component").sel(harmonic=harmonic,
                                                                         component=list(components))
    return 100.0 * (h.sel(alpha_m=ds["alpha_m"][1:]) / h.sel(alpha_m=0.0) - 1.0)


def _case_of(da, fun):
    idx = getattr(np, fun)(da.values)
    loc = np.unravel_index(idx, da.shape)
    return {d: float(da[d].values[i]) for d, i in zip(da.dims, loc) if d in ("a", "zeta_a", "alpha_m")} | {
        d: str(da[d].values[i]) for d, i in zip(da.dims, loc) if d == "component"}


def _fmt(case):
    return ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in case.items())


def thesis_percentages(bo, hart=None):
    """Every percentage of Sections 5.8.1-5.8.2 recomputed: list of dicts."""
    out = []

    def add(key, text, thesis, value, unit, case=None, claim=None, kind="value", detail=""):
        out.append({"key": key, "thesis_statement": text, "thesis": thesis, "computed": float(value),
                    "unit": unit, "case": _fmt(case) if case else "", "claim": claim or "", "kind": kind,
                    "detail": detail})

    ratio = bo["stiffness_ratio"].sel(alpha_m=bo["alpha_m"][1:])
    add("stiffness_ratio_min", "k_static / k_dynamic from 9", 9, ratio.min(), "1", _case_of(ratio, "argmin"),
        "S5.stiffness_ratio.min")
    add("stiffness_ratio_max", "... to 20", 20, ratio.max(), "1", _case_of(ratio, "argmax"), "S5.stiffness_ratio.max")
    amp = 100 * 0.5 * _p2p(bo["absorber_displacement"]).sel(alpha_m=bo["alpha_m"][1:])
    add("absorber_amp_min", "absorber dynamic amplitude from +/-0.3 % R", 0.3, amp.min(), "%R",
        _case_of(amp, "argmin"), "S5.absorber_amp.min")
    add("absorber_amp_max", "... to +/-3.1 % R at a=0.7, zeta_a=0.3, alpha_m=0.05", 3.1,
        amp.sel(a=0.7, zeta_a=0.3, alpha_m=0.05), "%R", {"a": 0.7, "zeta_a": 0.3, "alpha_m": 0.05},
        "S5.absorber_amp.max")
    add("absorber_amp_argmax", "largest amplitude occurs at a=0.7, zeta_a=0.3, alpha_m=0.05", 3.1, amp.max(),
        "%R", _case_of(amp, "argmax"))
    lag = _change(bo, "tip_lag")
    inner = lag.sel(a=[v for v in lag["a"].values if v < 0.69])
    add("tip_lag_p2p_inboard_max", "tip lag p2p increase < 5 % for inboard/mid-span absorbers", 5,
        inner.max(), "%", _case_of(inner, "argmax"), kind="upper bound")
    add("tip_lag_p2p_max", "largest tip lag p2p increase at a=0.7, zeta_a=0.3, alpha_m=0.05", np.nan,
        lag.max(), "%", _case_of(lag, "argmax"))
    flap = _change(bo, "tip_flap")
    add("tip_flap_p2p_max_increase", "peak-to-peak flap increase at most 0.7 %", 0.7, flap.max(), "%",
        _case_of(flap, "argmax"), "S5.flap_p2p.max_increase")
    add("tip_flap_p2p_outboard_005", "outboard, alpha_m=0.05: flap p2p decreases slightly", 0.0,
        flap.sel(a=0.7, alpha_m=0.05).max(), "%", {"a": 0.7, "alpha_m": 0.05}, kind="upper bound")
    drag = _change(bo, "root_drag_shear")
    add("root_drag_shear_case", "root drag shear p2p +32 % at a=0.7, zeta_a=0.3, alpha_m=0.05", 32,
        drag.sel(a=0.7, zeta_a=0.3, alpha_m=0.05), "%", {"a": 0.7, "zeta_a": 0.3, "alpha_m": 0.05},
        "S5.root_drag_shear.increase.a=0.7.zeta_a=0.3.alpha_m=0.05")
    add("root_drag_shear_median", "root drag shear p2p increase mostly < 5 %", 5, drag.median(), "%",
        kind="upper bound (median over the 27 cases)")
    lagm = _change(bo, "root_lag_moment")
    add("root_lag_moment_median", "root lag moment: mostly < 5 % increase", 5, lagm.median(), "%",
        kind="upper bound (median over the 27 cases)")
    add("root_lag_moment_max", "root lag moment: larger increases for an outboard absorber", np.nan, lagm.max(),
        "%", _case_of(lagm, "argmax"))
    vert = np.maximum(np.abs(_change(bo, "root_vertical_shear")), np.abs(_change(bo, "root_flap_moment")))
    add("root_vertical_flap_max", "root vertical shear and flap moment p2p within 10 %", 10, vert.max(), "%",
        _case_of(vert, "argmax"), "S5.root_vertical_shear.max_change", kind="upper bound")
    add("root_vertical_flap_median", "... most within 4 %", 4, vert.median(), "%",
        kind="upper bound (median over the 27 cases)")
    rad = np.abs(_change(bo, "root_radial_shear"))
    within = int((rad < 10.0).sum())
    add("root_radial_shear_median", "root radial shear p2p change < 10 % for most cases", 10, rad.median(), "%",
        claim="S5.root_radial_shear.max_change", kind="upper bound",
        detail=f"{within} of {rad.size} cases within 10 %; the largest, {float(rad.max()):.1f} %, at "
               f"{_fmt(_case_of(rad, 'argmax'))}")
    add("root_radial_shear_max", "... the largest increases for the outboard absorber with low damping", np.nan,
        rad.max(), "%", _case_of(rad, "argmax"))
    h4 = _hub_change(bo, 4, COMPONENTS)
    absh = np.abs(h4)
    add("hub_4p_median_change", "4/rev hub load changes on the order of 1-5 %", 5, absh.median(), "%",
        kind="upper bound (median over cases and components)")
    fo = h4.sel(a=0.7, component=["Fx", "Fy"])
    add("hub_4p_outboard_force_decrease", "outboard absorber: Fx, Fy 4/rev decrease up to 10 %", 10,
        -fo.min(), "%", _case_of(fo, "argmin"), "S5.hub_4p.outboard_decrease")
    mo = h4.sel(a=0.7, component=["Mx", "My"])
    add("hub_4p_outboard_moment_decrease", "outboard absorber: Mx, My 4/rev decrease up to 10 %", 10, -mo.min(),
        "%", _case_of(mo, "argmin"))
    mz = h4.sel(a=0.7, component="Mz")
    add("hub_4p_outboard_mz_decrease", "outboard absorber: Mz 4/rev decrease up to 17 %", 17, -mz.min(), "%",
        _case_of(mz, "argmin"))
    if 0.5 in bo["a"].values and 0.3 in bo["zeta_a"].values:
        mid = h4.sel(a=0.5, zeta_a=0.3, component=["Fx", "Fy"])
        add("hub_4p_midspan_force_change", "mid-span (Fig 5-106): Fx, Fy 4/rev little change", 0.0,
            np.abs(mid).max(), "%", {"a": 0.5, "zeta_a": 0.3})
    st = np.abs(_hub_change(bo, 0, COMPONENTS))
    add("hub_steady_median_change", "steady hub loads do not change significantly", 0.0, st.median(), "%",
        kind="median over cases and components")
    if hart is not None:
        sel = {"a": float(hart["a"][0]), "zeta_a": float(hart["zeta_a"][0])}
        hamp = 100 * 0.5 * _p2p(hart["absorber_displacement"]).sel(**sel)
        add("hart_absorber_amp_005", "HART I absorber amplitude +/-0.9 % R at alpha_m=0.05", 0.9,
            hamp.sel(alpha_m=0.05), "%R", {"alpha_m": 0.05}, "S5.hart.absorber_amp.alpha_m=0.05")
        hd = _change(hart, "root_drag_shear").sel(**sel)
        add("hart_root_drag_shear_005", "HART I root drag shear p2p +18 % at alpha_m=0.05", 18,
            hd.sel(alpha_m=0.05), "%", {"alpha_m": 0.05}, "S5.hart.root_drag_shear.increase.alpha_m=0.05")
        hl = _change(hart, "root_lag_moment").sel(**sel)
        add("hart_root_lag_moment_005", "HART I root lag moment p2p +18 % at alpha_m=0.05", 18,
            hl.sel(alpha_m=0.05), "%", {"alpha_m": 0.05})
        hf = np.abs(_change(hart, "tip_flap").sel(**sel))
        add("hart_tip_flap_max", "HART I flap p2p within 4 %", 4, hf.max(), "%", kind="upper bound")
        hv = np.maximum(np.abs(_change(hart, "root_vertical_shear")), np.abs(_change(hart, "root_flap_moment")))
        add("hart_vertical_flap_max", "HART I vertical shear, flap moment within about 5 %", 5,
            hv.sel(**sel).max(), "%", kind="upper bound")
        hr = np.abs(_change(hart, "root_radial_shear").sel(**sel))
        add("hart_radial_max", "HART I radial shear within 4 %", 4, hr.max(), "%", kind="upper bound")
        h4h = _hub_change(hart, 4, COMPONENTS).sel(**sel)
        add("hart_hub_4p_mean_change", "HART I 4/rev hub loads decrease slightly", 0.0, h4h.mean(), "%",
            kind="mean over alpha_m and components (negative: decrease)")
    return out


def percentages_frame(bo105_sweep, hart1_sweep=None):
    """The percentages of thesis Sections 5.8.1.2-5.8.2.2 recomputed in one table: statement,
    thesis value (as stated in the text), computed value, difference, the case where the extreme
    occurs, the claim id."""
    rows = thesis_percentages(bo105_sweep, hart1_sweep)
    frame = pd.DataFrame(rows)
    frame["computed"] = frame["computed"].round(2)
    frame["difference"] = (frame["computed"] - frame["thesis"]).round(2)
    return frame[["key", "thesis_statement", "thesis", "computed", "difference", "unit", "case", "kind", "claim"]]


def _bound_row(cid, thesis, computed, unit, note):
    row = claim_row(cid, thesis, computed, unit, note=note)
    ok = float(computed) <= float(thesis) + float(row["tolerance"])
    row["status"] = "reproduced" if ok else "differs"
    row["note"] = ("upper-bound claim ('within'): reproduced when computed <= thesis + tolerance; " + note)
    return row


_NOTES = {
    "S5.absorber_amp.min": "half peak-to-peak of the absorber dynamic displacement, smallest of the 27 cases",
    "S5.absorber_amp.max": "half peak-to-peak at a=0.7, zeta_a=0.3, alpha_m=0.05",
    "S5.flap_p2p.max_increase": "largest increase of the tip flap peak-to-peak over the 27 cases",
    "S5.root_drag_shear.increase.a=0.7.zeta_a=0.3.alpha_m=0.05": "peak-to-peak root drag shear over the baseline",
    "S5.root_radial_shear.max_change": ("'for most cases examined ... small (less than 10 %)': the median absolute "
                                        "peak-to-peak change over the 27 cases, the reading of the section's "
                                        "other 'mostly' statements (root drag shear, root lag moment)"),
    "S5.hub_4p.outboard_decrease": "largest decrease of the Fx, Fy 4/rev amplitude over the a=0.7 cases",
    "S5.hart.absorber_amp.alpha_m=0.05": "HART I, a=0.5, zeta_a=0.3, half peak-to-peak",
    "S5.hart.root_drag_shear.increase.alpha_m=0.05": "HART I peak-to-peak root drag shear",
}

_REASONS = {
    "trim": ("nothing fitted; alpha_s set by the assumed fuselage flat-plate area (f_e/A = 0.011, Prouty), "
             "theta_tr by the untwisted uniform-inflow tail rotor, the controls by the assumed root cut-out "
             "(0.22 R) and twist; the thesis' fuselage drag and tail-rotor model are not given"),
    "hart_trim": ("nothing fitted; notional HART I fuselage from the BO-105 fractions, weight 3300 N "
                  "(assumption: the thesis' hover weight from [62] is not printed), airfoil of Table C-2, "
                  "f_e/A = 0.011; the thesis' notional fuselage values are not given"),
    "response": ("controls held at this model's baseline trim (which differs from Table 5-2); the peak-to-peak "
                 "changes depend on the lag damping transferred (Table 5-3 elastic column, where the "
                 "inboard/mid-span cases are higher than the thesis) and on the undocumented blade root "
                 "and cut-out"),
}


def claim_rows(bo105_trim, bo105_sweep, hart1_trim, hart1_sweep, thesis_claims) -> list[dict]:
    """The S5 claim rows of the trim, responses and loads, for :func:`rotorabs.studies.s5.claims`:
    Tables 5-2, 5-4 and the percentages of Section 5.8 (the stiffness ratios are claims of the
    structure, :func:`rotorabs.studies.s5_modes.claim_rows`). ``thesis_claims``: CSV path or frame."""
    thesis_claims = load_thesis_claims(thesis_claims)
    rows = []
    ids = set(thesis_claims["id"])
    for ds, prefix, why in ((bo105_trim, "S5.table5-2", "trim"), (hart1_trim, "S5.table5-4", "hart_trim")):
        for q, c, _, u in trim_values(ds):
            cid = f"{prefix}.{q}"
            if cid not in ids:
                continue
            row = claim_row(cid, thesis_value(thesis_claims, cid), c, TABLE_UNITS.get(u, u),
                            note=f"baseline propulsive trim, mu = {float(ds['mu_inf']):g}, residual "
                                 f"{float(ds['max_residual']):.1e}")
            if row["status"] == "differs":
                row["note"] += "; " + _REASONS[why]
            rows.append(row)
    quantities = thesis_percentages(bo105_sweep, hart1_sweep)
    for qd in quantities:
        cid = qd["claim"]
        if not cid or cid not in ids or cid.startswith("S5.stiffness_ratio"):
            continue
        unit = thesis_claims.set_index("id").loc[cid, "unit"]
        note = (_NOTES.get(cid, qd["thesis_statement"]) + (f" ({qd['case']})" if qd["case"] else "")
                + (f"; {qd['detail']}" if qd["detail"] else ""))
        if qd["kind"] == "upper bound":
            row = _bound_row(cid, thesis_value(thesis_claims, cid), qd["computed"], unit, note)
        else:
            row = claim_row(cid, thesis_value(thesis_claims, cid), qd["computed"], unit, note=note)
        if row["status"] == "differs":
            row["note"] += "; " + _REASONS["response"]
        rows.append(row)
    return rows


# --------------------------------------------------------------------------- earlier API

def response(a=0.7, zeta_a=0.3, alpha_m=0.0, mu=0.35, n_elements=6, n_modes=8, n_harmonics=5, n_psi=72, n_r=21,
             flat_plate=trim.FLAT_PLATE_AREA, rotor="bo105"):
    """Convenience for Python users: trim the BO-105-type baseline, then one absorber case (and the
    baseline) at those controls, i.e. :func:`bo105_absorber_sweep` for a single ``(a, zeta_a, alpha_m)``."""
    t = bo105_baseline_trim(mu, n_elements, n_modes, n_harmonics, flat_plate, rotor=rotor)
    return bo105_absorber_sweep(a, zeta_a, alpha_m, trim=t, n_elements=n_elements, n_modes=n_modes,
                                n_harmonics=n_harmonics, n_psi=n_psi, n_r=n_r, rotor=rotor)
