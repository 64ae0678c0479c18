"""Study S2 (thesis Chapter 2): rigid blade with a radial absorber, two degrees of freedom.

All quantities are nondimensional as in :mod:`rotorabs.models.rigid_blade_radial`:
time ``psi = Omega t`` (frequencies in /rev), lengths by ``R``, lag angle in
rad. Each function takes every parameter as a scalar or a 1-D sequence and
returns an :class:`xarray.Dataset` whose dimensions are the swept parameters
(keyword order), plus ``mode`` or ``frequency`` where relevant.

Mode labels: ``lag`` and ``absorber`` are assigned at every grid point to the
mode with the larger share of modal kinetic energy in the lag angle or the
absorber displacement respectively (:func:`rotorabs.linear.label_modes`);
where the two modes exchange character (near ``alpha_f = 1`` for strong
coupling) the labels swap at the point where the shares cross.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import linear
from rotorabs.claims import claim_row, load_thesis_claims, study_table, thesis_value
from rotorabs.datasets import complex_parts, variable
from rotorabs.models import rigid_blade_radial as model
from rotorabs.studies.grid import labelled_coordinate, parameter_grid
from rotorabs.studies.two_dof import MODES, labelled_modes, modal_variables, percent_r_per_degree


def _matrices(v):
    args = (v["a"], v["zeta_a"], v["alpha_m"], v["alpha_f"], v["nu_zeta"], v["zeta_L"])
    return model.matrices(*args), model.energy_weights(*args)


def modal_sweep(a, zeta_a, alpha_m, alpha_f, nu_zeta=0.7, zeta_L=0.0) -> xr.Dataset:
    """Lag and absorber modes over any grid of the six S2 parameters.

    Returns a Dataset with, per grid point and ``mode`` (``lag``, ``absorber``):
    ``frequency`` (undamped, ``|s|``, /rev), ``damped_frequency`` (``Im s``),
    ``damping_ratio`` (``-Re s / |s|``), ``eigenvalue_real/imag`` (1/rev),
    ``lag_energy_share`` (share of modal kinetic energy in the lag angle) and
    the eigenvectors ``eigenvector_real/imag`` over ``coordinate``.
    """
    grid = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f,
                          nu_zeta=nu_zeta, zeta_L=zeta_L)
    (M, C, K), weights = _matrices(grid.values)
    result, share = labelled_modes(M, C, K, weights)
    dims = grid.dims + ("mode",)
    data = {
        **modal_variables(result, share, dims),
        **complex_parts("eigenvector", np.swapaxes(result.eigenvectors, -1, -2),
                        dims + ("coordinate",), "1",
                        "eigenvector (lag in rad, absorber in R; unit norm)"),
    }
    coords = {
        **grid.coords,
        "mode": labelled_coordinate("mode", MODES, "mode label by energy participation"),
        "coordinate": labelled_coordinate("coordinate", model.COORDINATES, "generalized coordinate"),
    }
    return xr.Dataset(data, coords=coords)


def _response(grid, frequency):
    (M, C, K), _ = _matrices(grid.values)
    return linear.frequency_response(M, C, K, frequency, [1.0, 0.0])


def frequency_response(a, zeta_a, alpha_m, alpha_f, frequency, nu_zeta=0.7, zeta_L=0.0) -> xr.Dataset:
    """Response to a unit harmonic lag moment ``gamma M_zeta = e^{i omega psi}`` (Section 2.5.2).

    ``frequency`` (/rev) is the excitation grid. ``alpha_m = 0`` gives the
    blade without absorber. Variables: complex ``lag_response`` (rad per unit
    nondimensional moment) and ``absorber_response`` (R per unit moment), their
    magnitudes, and ``absorber_per_lag``, the absorber amplitude in %R per
    degree of lag amplitude.
    """
    grid = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f,
                          nu_zeta=nu_zeta, zeta_L=zeta_L)
    freq = np.asarray(frequency, dtype=float)
    q = _response(grid, freq)
    dims = grid.dims + ("frequency",)
    data = {
        **complex_parts("lag_response", q[..., 0], dims, "rad", "lag response to a unit lag moment"),
        **complex_parts("absorber_response", q[..., 1], dims, "1",
                        "absorber response (/R) to a unit lag moment"),
        "lag_amplitude": variable(np.abs(q[..., 0]), dims, "rad",
                                  "lag amplitude per unit nondimensional lag moment"),
        "absorber_amplitude": variable(np.abs(q[..., 1]), dims, "1",
                                       "absorber amplitude / R per unit nondimensional lag moment"),
        "absorber_per_lag": variable(percent_r_per_degree(q), dims, "percent/degree",
                                     "absorber amplitude per degree of lag amplitude, in percent of R"),
    }
    coords = {**grid.coords, "frequency": xr.Variable(
        ("frequency",), freq, attrs={"units": "1", "long_name": "excitation frequency, per rev"})}
    return xr.Dataset(data, coords=coords)


def absorber_amplitude_1rev(a, zeta_a, alpha_m, alpha_f, nu_zeta=0.7, zeta_L=0.0) -> xr.Dataset:
    """1/rev absorber amplitude per degree of lag (Figs 2-16 ... 2-24), %R/deg.

    Also gives the phase of the absorber motion relative to the lag motion.
    """
    grid = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m, alpha_f=alpha_f,
                          nu_zeta=nu_zeta, zeta_L=zeta_L)
    q = _response(grid, [1.0])[..., 0, :]
    data = {
        "absorber_per_lag": variable(percent_r_per_degree(q), grid.dims, "percent/degree",
                                     "1/rev absorber amplitude per degree of lag amplitude, in percent of R"),
        "phase": variable(np.degrees(np.angle(q[..., 1] / q[..., 0])), grid.dims, "degree",
                          "phase of the absorber motion relative to the lag motion at 1/rev"),
    }
    return xr.Dataset(data, coords=grid.coords)


def table_5_3_cases(thesis_claims) -> pd.DataFrame:
    """The 27 rigid-blade rows of Table 5-3 from the thesis claims (CSV path or frame), as a tidy frame.

    Columns ``id, a, zeta_a, alpha_m, thesis`` (thesis damping in percent).
    """
    claims = load_thesis_claims(thesis_claims)
    rows = claims[claims["id"].str.startswith("S2.table5-3.rigid.")].copy()
    params = rows["id"].str.extract(r"a=([\d.]+)\.zeta_a=([\d.]+)\.alpha_m=([\d.]+)").astype(float)
    return pd.DataFrame({
        "id": rows["id"].to_numpy(),
        "a": params[0].to_numpy(), "zeta_a": params[1].to_numpy(), "alpha_m": params[2].to_numpy(),
        "thesis": rows["thesis_value"].astype(float).to_numpy(),
    })


def case_damping(cases: pd.DataFrame, nu_zeta):
    """Lag damping (percent) of each case row for each ``nu_zeta``: shape ``(n_nu, n_cases)``."""
    nu = np.atleast_1d(np.asarray(nu_zeta, dtype=float))[:, None]
    a, za, am = (cases[k].to_numpy()[None, :] for k in ("a", "zeta_a", "alpha_m"))
    args = (a, za, am, 1.0, nu, 0.0)
    result, _ = labelled_modes(*model.matrices(*args), model.energy_weights(*args))
    return 100.0 * result.damping_ratio[..., 0]


def identify_nu_zeta(cases: pd.DataFrame, bounds=(0.6, 0.85)) -> float:
    """Least-squares ``nu_zeta`` that best reproduces the thesis rigid-blade column.

    This is an identification of the one rotor parameter the thesis leaves
    unstated for Table 5-3 (the elastic blade's first lag frequency), not a
    tuning of the model: the value is reported next to its residuals.
    """
    thesis = cases["thesis"].to_numpy()
    from scipy.optimize import minimize_scalar  # here: only this job needs scipy.optimize

    res = minimize_scalar(lambda nu: np.sum((case_damping(cases, nu)[0] - thesis) ** 2),
                          bounds=bounds, method="bounded", options={"xatol": 1e-6})
    return float(res.x)


def table_5_3(cases: pd.DataFrame, nu_zeta: dict[str, float]) -> xr.Dataset:
    """Rigid-blade lag damping at ``alpha_f = 1`` for the Table 5-3 cases at several ``nu_zeta``.

    ``nu_zeta`` maps a role (e.g. ``scored``, ``justified``) to a
    value in /rev. Dimensions ``case`` and ``nu_zeta``; variables ``computed``
    and ``thesis`` (damping ratios, fractions of critical: the thesis' percentages / 100),
    ``difference`` (computed - thesis, fraction) and ``nu_zeta_role``.
    """
    roles = list(nu_zeta)
    nu = np.array([nu_zeta[r] for r in roles], dtype=float)
    damping = case_damping(cases, nu).T / 100.0
    thesis = cases["thesis"].to_numpy() / 100.0
    dims = ("case", "nu_zeta")
    case_attrs = {"a": "absorber radial position / rotor radius", "zeta_a": "absorber damping ratio",
                  "alpha_m": "absorber mass / blade mass"}
    coords = {
        "case": xr.Variable(("case",), cases["id"].to_numpy().astype(str),
                            attrs={"units": "1", "long_name": "thesis claim id"}),
        "nu_zeta": xr.Variable(("nu_zeta",), nu, attrs={"units": "1", "long_name": "rotating lag frequency, per rev"}),
        **{k: xr.Variable(("case",), cases[k].to_numpy(), attrs={"units": "1", "long_name": ln})
           for k, ln in case_attrs.items()},
    }
    data = {
        "computed": variable(damping, dims, "1", "lag-mode damping ratio, rigid blade, alpha_f = 1"),
        "thesis": variable(thesis, ("case",), "1", "lag-mode damping ratio, rigid blade (thesis Table 5-3)"),
        "difference": variable(damping - thesis[:, None], dims, "1",
                               "computed minus thesis lag-mode damping ratio"),
        "nu_zeta_role": variable(np.array(roles, dtype=str), ("nu_zeta",), "1", "why this nu_zeta is used"),
    }
    return xr.Dataset(data, coords=coords)


def table_5_3_study(thesis_claims, nu_zeta: float = 0.7, bounds=(0.6, 0.85)) -> xr.Dataset:
    """Table 5-3 rigid column at the scored ``nu_zeta`` and at the least-squares one.

    ``nu_zeta`` (/rev) is the lag frequency the Table 5-3 claims are scored at (role ``scored``): the
    Chapter-2 value 0.7 as stated; the reconciled scenario sets the value identified on part of the
    table (:mod:`rotorabs.studies.identify_s2`). The least-squares value over all 27 rows
    (:func:`identify_nu_zeta`, role ``justified``) stands for the first lag frequency of the thesis'
    elastic BO-105-type blade, which the thesis does not print; S5 takes its root offset from it.
    ``thesis_claims``: the claims CSV path or frame.
    """
    cases = table_5_3_cases(thesis_claims)
    return table_5_3(cases, {"scored": nu_zeta, "justified": identify_nu_zeta(cases, bounds)})


def table_5_3_frame(table: xr.Dataset) -> pd.DataFrame:
    """Table 5-3 as printed: one row per case, thesis and computed damping at each ``nu_zeta``."""
    out = pd.DataFrame({k: table[k].values for k in ("a", "zeta_a", "alpha_m")})
    out["thesis_rigid_percent"] = 100 * table["thesis"].values
    for j, nu in enumerate(table["nu_zeta"].values):
        role = str(table["nu_zeta_role"].values[j])
        out[f"computed_percent_nu{nu:.4f}_{role}"] = np.round(100 * table["computed"].values[:, j], 2)
        out[f"difference_points_nu{nu:.4f}_{role}"] = np.round(100 * table["difference"].values[:, j], 2)
    return out


def claims(modal: xr.Dataset, amplitude: xr.Dataset, table: xr.Dataset, thesis_claims) -> pd.DataFrame:
    """The S2 rows of the thesis claims, each computed from the S2 datasets.

    ``table`` is the :func:`table_5_3_study` dataset; its Table 5-3 rows are taken at
    the ``nu_zeta`` marked ``scored`` (``nu_zeta_role``), with the value at
    the least-squares ``nu_zeta`` of all rows in the note. ``thesis_claims``: the claims CSV path or frame.
    """
    thesis_claims = load_thesis_claims(thesis_claims)
    rows = []
    lag = 100.0 * modal["damping_ratio"].sel(mode="lag")
    extra_dims = [d for d in lag.dims if d not in ("a", "zeta_a", "alpha_m", "alpha_f")]
    lag = lag.isel({d: 0 for d in extra_dims})
    for zeta_a in lag["zeta_a"].values:
        cid = f"S2.ceiling.zeta_a={zeta_a:g}"
        if cid in set(thesis_claims["id"]):
            peak = lag.sel(zeta_a=zeta_a)
            rows.append(claim_row(cid, thesis_value(thesis_claims, cid), float(peak.max()), "%",
                                  note=f"ceiling zeta_a/2 = {50 * zeta_a:g} %; max over a, alpha_m, alpha_f"))
    if 0.3 in lag["zeta_a"].values:
        ref = lag.sel(zeta_a=0.3)
        where = ref.argmax(...)
        at = float(ref["alpha_f"][where["alpha_f"]])
        per_case = lag.idxmax("alpha_f")
        rows.append(claim_row(
            "S2.peak_alpha_f", thesis_value(thesis_claims, "S2.peak_alpha_f"), at, "1",
            note=(f"alpha_f of the largest lag damping at zeta_a = 0.3 (Figs 2-4...2-6); the per-case peak "
                  f"ranges over {float(per_case.min()):.3f}-{float(per_case.max()):.3f} across the grid: "
                  "weakly coupled, heavily damped absorbers peak below alpha_f = 1")))
    amp = amplitude["absorber_per_lag"]
    amp = amp.isel({d: 0 for d in amp.dims if d not in ("a", "zeta_a", "alpha_m", "alpha_f")})
    for cid, value in (("S2.amp_1rev.min", float(amp.min())), ("S2.amp_1rev.max", float(amp.max()))):
        rows.append(claim_row(cid, thesis_value(thesis_claims, cid), value, "%R/deg",
                              note="over the modal grid's a, zeta_a, alpha_m and alpha_f range"))
    role = table["nu_zeta_role"].values.tolist()
    scored = table.isel(nu_zeta=role.index("scored"))
    nu_s = float(scored["nu_zeta"])
    nu_j = float(table["nu_zeta"][role.index("justified")])
    for i, cid in enumerate(table["case"].values):
        note = (f"nu_zeta = {nu_s:.4f} /rev (s2.table_5_3.nu_zeta); at the least-squares nu_zeta of all 27 rows, "
                f"{nu_j:.4f} /rev: {100 * float(table['computed'][i, role.index('justified')]):.2f} %")
        rows.append(claim_row(str(cid), thesis_value(thesis_claims, str(cid)), 100 * float(scored["computed"][i]),
                              "%", tolerance=0.3, note=note + "; tolerance 0.3 points as in the issue"))
    return study_table(rows, thesis_claims, "S2")
