"""HART I notional vehicle (thesis Table 5-4): the tail-rotor thrust against the main rotor's power balance.

The thesis trims the HART I model rotor with a notional fuselage and gives a tail-rotor thrust of
``T_tr = 220 lbf`` (978.6 N) at ``mu = 0.35`` with a forward shaft tilt ``alpha_s = 5.0 deg``. The tail
rotor balances the main-rotor torque, so ``T_tr l_tr Omega`` is the main rotor's shaft power
(``l_tr``: tail-rotor arm about the centre of gravity). Here that power is bounded from above with the
thesis' own numbers, independently of this package's trim model:

* parasite: in a propulsive trim the rotor's forward force balances the fuselage drag, about
  ``W tan(alpha_s)``, so ``P_p = W tan(alpha_s) V`` with the thesis' ``alpha_s`` and ``V = mu Omega R``;
* induced: ``kappa T^2 / (2 rho A V)`` (Glauert, high speed), ``T = W / cos(alpha_s)``;
* profile: ``k (sigma C_d0 / 8) (1 + 4.65 mu^2) rho A (Omega R)^3`` (Johnson, *Helicopter Theory*,
  Section 5.10; Leishman, *Principles of Helicopter Aerodynamics*, Eq. 5.27).

Stated before computing: the weight over the notional vehicle's bounds
(:data:`rotorabs.studies.identify_s5_trim.HART1_WEIGHT`, 2000-4500 N around the 3300 N hover thrust);
``kappa`` from 1.15 (nominal) to 2 and the profile factor ``k`` from 1 to 2 (config
``s5.response.hart1_tail_counterexample``), which also covers an air density up to twice its sea-level
value in the profile term; ``C_d0`` and the tail-rotor arm of the BO-105-type vehicle
(Tables C-2, C-3), whose fractions the thesis uses for the notional HART I fuselage (Section 5.8);
``R``, ``Omega`` and ``sigma`` of HART I (Table C-4). No trim is solved.

The largest bound is far below the thesis' thrust: the thesis' ``T_tr`` and ``alpha_s`` cannot both
hold for any weight within the bounds, which is a thesis inconsistency shown by a computed
counter-example, not an unstated input. The full trim of this package (rule ``s5_hart1_trim``) is
recorded beside it as a second method.

**The collective** (:func:`collective_counterexample`, rule ``s5_hart1_collective_counterexample``). The rotor
thrust at given controls depends on the blade's Lock number, mass, twist and cut-out, all printed (Tables
C-4, C-5), not on the unstated weight. With the thesis' own cyclic pitch, shaft tilts and ``mu`` of Table 5-4
held, the collective that lifts a weight ``W`` (thrust ``W cos(alpha_s) cos(phi_s)``, a lower bound: the
fuselage drag only adds to it) is solved with this package's elastic blade (harmonic balance, force
summation at the root, momentum inflow consistent with the thrust). The same calculation with Table 5-2's
controls and the BO-105-type vehicle's stated weight validates it against a collective the thesis prints
(``S5.table5-2.theta_75``). If even the lightest weight of the notional vehicle's bounds needs a collective
above the thesis' ``theta_75`` by more than its tolerance, the printed collective cannot lift the vehicle
with the printed cyclic and tilts: ``explained: thesis inconsistency`` (only while the validation reproduces
Table 5-2's collective).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import DIFFERS, REPRODUCED, default_tolerance, load_thesis_claims
from rotorabs.datasets import variable
from rotorabs.models.blade import aero, trim
from rotorabs.scenarios import THESIS_INCONSISTENCY
from rotorabs.studies import s5_response
from rotorabs.studies.identify_s5_trim import HART1_WEIGHT
from rotorabs.studies.s5_response import LBF

CLAIM = "S5.table5-4.T_tr"
"""The claim the counter-example is about."""
ALPHA_S, MU = "S5.table5-4.alpha_s", 0.35
"""The thesis' shaft tilt claim (deg, used as a stated input) and the advance ratio of Table 5-4."""
SEA_LEVEL_DENSITY = 1.225
"""kg/m^3, ISA sea level."""


def shaft_power(weight_n, alpha_s_deg, mu, radius_m, omega, solidity, cd0, induced_factor, profile_factor,
                density=SEA_LEVEL_DENSITY):
    """Main-rotor shaft power (W) in level flight at advance ratio ``mu``: parasite ``W tan(alpha_s) V``,
    induced ``kappa T^2 / (2 rho A V)`` with ``T = W / cos(alpha_s)``, profile
    ``k (sigma C_d0 / 8) (1 + 4.65 mu^2) rho A (Omega R)^3``. Arrays broadcast. Returns
    ``(parasite, induced, profile)`` in W."""
    alpha = np.radians(alpha_s_deg)
    area, tip = np.pi * radius_m**2, omega * radius_m
    speed = mu * tip
    thrust = np.asarray(weight_n, dtype=float) / np.cos(alpha)
    parasite = np.asarray(weight_n, dtype=float) * np.tan(alpha) * speed
    induced = induced_factor * thrust**2 / (2.0 * density * area * speed)
    profile = profile_factor * solidity * cd0 / 8.0 * (1.0 + 4.65 * mu**2) * density * area * tip**3
    return parasite, induced, profile


def _notional_weights(weights_n) -> np.ndarray:
    """``weights_n`` (N) as an array, refused unless every one lies within the notional vehicle's bounds
    (:data:`rotorabs.studies.identify_s5_trim.HART1_WEIGHT`)."""
    weights = np.asarray(weights_n, dtype=float)
    if np.any(weights < HART1_WEIGHT.lower) or np.any(weights > HART1_WEIGHT.upper):
        raise ValueError(f"weights must lie within the notional vehicle's bounds {HART1_WEIGHT.lower}-"
                         f"{HART1_WEIGHT.upper} N")
    return weights


def tail_thrust_counterexample(thesis_claims, hart1_trim, rotor="hart1", reference="bo105",
                               weights_n=(HART1_WEIGHT.lower, 3300.0, HART1_WEIGHT.upper),
                               induced_factors=(1.15, 2.0), profile_factors=(1.0, 2.0)) -> xr.Dataset:
    """Bounds on the HART I tail-rotor thrust from the main rotor's power balance (module docstring).

    ``hart1_trim``: the stated run's HART I trim dataset (its ``tail_rotor_thrust``, lbf, is recorded as a
    second method). ``weights_n`` (N) within the notional vehicle's bounds; ``induced_factors`` and
    ``profile_factors``: the nominal and the largest factor of each power term. Returns over ``weight``
    and ``case`` (``nominal``, ``upper``): the three powers and their sum (W), the torque (N m) and the
    tail-rotor thrust (lbf); the thesis' thrust, the power it needs (W) and the largest bound; over
    ``claim`` (:data:`CLAIM`): ``thesis_value``, ``bound_value`` (the largest bound), ``tolerance``
    (lbf) and ``status`` (``explained: thesis inconsistency`` when the thesis' value exceeds the largest
    bound by more than its tolerance, else ``differs``).
    """
    printed = load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
    hart, bo = rotors.load(rotor), rotors.load(reference)
    weights = _notional_weights(weights_n)
    radius, omega = float(hart.value("radius", "m")), float(hart.value("rotor_speed", "rad/s"))
    solidity, cd0 = float(hart.value("solidity")), float(bo.value("cd0"))
    arm = (float(bo.value("tail_x_over_R")) - float(bo.value("cg_x"))) * radius
    alpha_s = float(printed[ALPHA_S])
    kappa = np.array([induced_factors[0], induced_factors[-1]], dtype=float)
    k = np.array([profile_factors[0], profile_factors[-1]], dtype=float)
    parasite, induced, profile = shaft_power(weights[:, None], alpha_s, MU, radius, omega, solidity, cd0,
                                             kappa[None, :], k[None, :])
    parasite = np.broadcast_to(parasite, induced.shape)
    profile = np.broadcast_to(profile, induced.shape)
    power = parasite + induced + profile
    torque = power / omega
    thrust_lbf = torque / arm / LBF
    thesis_lbf = float(printed[CLAIM])
    needed = thesis_lbf * LBF * arm * omega
    bound = float(thrust_lbf.max())
    tol = default_tolerance(str(printed[CLAIM]))
    status = THESIS_INCONSISTENCY if thesis_lbf > bound + tol else DIFFERS
    WC, C = ("weight", "case"), ("claim",)
    return xr.Dataset(
        {"parasite_power": variable(parasite, WC, "W", "parasite power W tan(alpha_s) V at the thesis' shaft tilt"),
         "induced_power": variable(induced, WC, "W", "induced power kappa T^2 / (2 rho A V)"),
         "profile_power": variable(profile, WC, "W",
                                   "profile power k (sigma C_d0 / 8) (1 + 4.65 mu^2) rho A (Omega R)^3"),
         "shaft_power": variable(power, WC, "W", "main-rotor shaft power, the sum of the three"),
         "main_rotor_torque": variable(torque, WC, "N m", "main-rotor torque, shaft power / Omega"),
         "tail_rotor_thrust": variable(thrust_lbf, WC, "lbf", "tail-rotor thrust balancing that torque"),
         "induced_factor": variable(kappa, ("case",), "1", "induced power factor kappa"),
         "profile_factor": variable(k, ("case",), "1", "profile power factor k"),
         "power_for_thesis_thrust": variable(needed, (), "W", "main-rotor shaft power the thesis' T_tr balances"),
         "trim_model_tail_rotor_thrust": variable(float(hart1_trim["tail_rotor_thrust"]), (), "lbf",
                                                  "tail-rotor thrust of the full trim (rule s5_hart1_trim)"),
         "tail_arm": variable(arm, (), "m", "tail-rotor arm about the centre of gravity"),
         "thesis_value": variable([thesis_lbf], C, "lbf", "tail-rotor thrust, thesis Table 5-4"),
         "bound_value": variable([bound], C, "lbf", "largest tail-rotor thrust of the power balance"),
         "tolerance": variable([tol], C, "lbf", "claims tolerance"),
         "status": variable(np.array([status]), C, "1", "explained: thesis inconsistency, or differs")},
        coords={"weight": variable(weights, ("weight",), "N", "notional HART I gross weight"),
                "case": variable(np.array(["nominal", "upper"]), ("case",), "1", "power factors: nominal or largest"),
                "claim": variable(np.array([CLAIM]), C, "1", "thesis claim id"),
                "alpha_s": variable(alpha_s, (), "degree", "forward shaft tilt, thesis Table 5-4 (stated input)"),
                "mu": variable(MU, (), "1", "advance ratio")},
    )


COLLECTIVE_CLAIM, COLLECTIVE_VALIDATION = "S5.table5-4.theta_75", "S5.table5-2.theta_75"
"""The collective claim the second counter-example is about, and the BO-105-type collective that validates it."""


def collective_for_thrust(setup, cyclic_deg, alpha_s_deg, thrust_lbf, mu_inf=MU, n_harmonics=5):
    """Collective ``theta_75`` (deg) at which ``setup``'s baseline blade
    (:class:`rotorabs.studies.s5_response.RotorSetup`) at the cyclic ``(theta_1c, theta_1s)`` (deg), forward shaft
    tilt ``alpha_s`` (deg) and flight-speed parameter ``mu_inf`` produces the rotor thrust ``thrust_lbf`` (lbf,
    along the shaft), the mean induced inflow solved with it by momentum theory (as the trim does); and that
    inflow ``lambda_0`` (by tip speed). Each evaluation is one harmonic balance, warm-started from the last."""
    from scipy.optimize import root  # here: importing the module must not cost scipy.optimize

    alpha = np.radians(alpha_s_deg)
    target = thrust_lbf / setup.disk
    last = {}

    def residuals(x):
        theta_75, induced = x
        controls = aero.Controls(theta_75, *np.radians(cyclic_deg))
        flight = setup.baseline.flight(mu_inf, alpha, induced)
        last["response"] = setup.baseline.respond(controls, flight, n_harmonics, last.get("response"))
        thrust = float(setup.baseline.hub(last["response"], controls, flight)[0][2])
        return [thrust - target, trim.inflow_residual(induced, thrust, flight)]

    sol = root(residuals, [np.radians(8.0), 0.005], method="hybr", options={"xtol": 1e-12})
    if not sol.success:
        raise RuntimeError(f"collective for {thrust_lbf:.1f} lbf: {sol.message}")
    return float(np.degrees(sol.x[0])), float(sol.x[1])


def _printed_controls(printed, table):
    """Cyclic ``(theta_1c, theta_1s)``, ``alpha_s`` and ``phi_s`` (deg) of thesis Table ``table`` (``5-2``, ``5-4``),
    and ``cos(alpha_s) cos(phi_s)``: the share of the weight the thrust along the shaft carries (a lower bound
    on the thrust, the fuselage drag only adds to it)."""
    value = {q: float(printed[f"S5.table{table}.{q}"]) for q in ("theta_1c", "theta_1s", "alpha_s", "phi_s")}
    share = np.cos(np.radians(value["alpha_s"])) * np.cos(np.radians(value["phi_s"]))
    return (value["theta_1c"], value["theta_1s"]), value["alpha_s"], value["phi_s"], share


def collective_counterexample(thesis_claims, rotor="hart1", reference="bo105",
                              weights_n=(HART1_WEIGHT.lower, 3300.0, HART1_WEIGHT.upper), n_elements=20, n_modes=8,
                              n_harmonics=5, validation_n_elements=6) -> xr.Dataset:
    """Table 5-4's HART I collective against the collective that lifts the notional vehicle (module docstring).

    ``rotor`` (HART I, ``n_elements``) with the airfoil of ``reference`` (the BO-105-type rotor, as the HART I
    trim), ``weights_n`` (N) within the notional vehicle's bounds; the validation flies ``reference`` itself
    (``validation_n_elements``) at Table 5-2's cyclic and tilts and its stated weight. Returns over ``weight``:
    ``collective`` (deg) and ``induced_inflow``; ``validation_collective`` against ``validation_thesis`` (deg)
    with ``validation_status``; over ``claim`` (:data:`COLLECTIVE_CLAIM`): ``thesis_value``, ``bound_value`` (the
    collective of the lightest weight), ``tolerance`` (deg) and ``status``.
    """
    printed = load_thesis_claims(thesis_claims).set_index("id")["thesis_value"]
    weights = _notional_weights(weights_n)
    hart = s5_response.RotorSetup(rotor, n_elements, n_modes, reference=reference)
    cyclic, alpha_s, phi_s, share = _printed_controls(printed, "5-4")
    solved = [collective_for_thrust(hart, cyclic, alpha_s, w / LBF * share, n_harmonics=n_harmonics) for w in weights]
    collective, induced = np.array(solved).T
    bo = s5_response.RotorSetup(reference, validation_n_elements, n_modes)
    bo_cyclic, bo_alpha, _, bo_share = _printed_controls(printed, "5-2")
    validation, _ = collective_for_thrust(bo, bo_cyclic, bo_alpha, float(bo.rotor.value("weight", "lbf")) * bo_share,
                                          n_harmonics=n_harmonics)
    bo_thesis = float(printed[COLLECTIVE_VALIDATION])
    validated = abs(validation - bo_thesis) <= default_tolerance(str(printed[COLLECTIVE_VALIDATION]))
    thesis = float(printed[COLLECTIVE_CLAIM])
    tol = default_tolerance(str(printed[COLLECTIVE_CLAIM]))
    bound = float(collective[np.argmin(weights)])
    status = THESIS_INCONSISTENCY if validated and thesis < bound - tol else DIFFERS
    W, C = ("weight",), ("claim",)
    return xr.Dataset(
        {"collective": variable(collective, W, "degree", "collective theta_75 lifting the weight at Table 5-4's "
                                "cyclic and shaft tilts"),
         "induced_inflow": variable(induced, W, "1", "mean induced inflow lambda_0 (by tip speed) at that collective"),
         "validation_collective": variable(validation, (), "degree", "collective of the BO-105-type rotor lifting its "
                                           "weight at Table 5-2's cyclic and shaft tilts"),
         "validation_thesis": variable(bo_thesis, (), "degree", "collective theta_75, thesis Table 5-2"),
         "validation_status": variable(REPRODUCED if validated else DIFFERS, (), "1",
                                       "the validation collective within the claim's tolerance"),
         "thesis_value": variable([thesis], C, "degree", "collective theta_75, thesis Table 5-4"),
         "bound_value": variable([bound], C, "degree", "collective lifting the lightest weight of the bounds"),
         "tolerance": variable([tol], C, "degree", "claims tolerance"),
         "status": variable(np.array([status]), C, "1", "explained: thesis inconsistency, or differs")},
        coords={"weight": variable(weights, W, "N", "notional HART I gross weight"),
                "claim": variable(np.array([COLLECTIVE_CLAIM]), C, "1", "thesis claim id"),
                "theta_1c": variable(cyclic[0], (), "degree", "lateral cyclic, thesis Table 5-4 (stated input)"),
                "theta_1s": variable(cyclic[1], (), "degree", "longitudinal cyclic, thesis Table 5-4 (stated input)"),
                "alpha_s": variable(alpha_s, (), "degree", "forward shaft tilt, thesis Table 5-4 (stated input)"),
                "phi_s": variable(phi_s, (), "degree", "lateral shaft tilt, thesis Table 5-4 (stated input)"),
                "mu": variable(MU, (), "1", "advance ratio")},
    )
