"""Study S3 (thesis Chapter 3, Appendix A): rotor-body ground resonance with radial absorbers.

The 8-degree-of-freedom multiblade model of :mod:`rotorabs.models.ground_resonance`
(AFDD rotor of Bousman, package rotor ``afdd``, :mod:`rotorabs.rotors`) swept over rotor speed, with
the absorber tuned to ``alpha_f = 1`` at ``tuning_rpm`` and ``alpha_f`` varying with
RPM (Eq. 3.84). Frequencies are fixed-frame, in Hz; decay rates ``-Re(s) Omega``
in 1/s (negative = unstable); ``a`` is the absorber's distance from the hinge
over ``R - e`` (the nondimensionalisation of Eq. 3.7 under which the legible
Appendix A entries hold).

Mode labels (``mode``): the branches are tracked along RPM by eigenvector
correlation and named once, at ``label_rpm``, by energy participation; within
each cyclic pair the lower frequency is the regressing mode. Points where the
absorber has statically diverged (``Omega^2 >= k_a / m_a``) carry NaN and the
flag ``diverged``.
"""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import xarray as xr

from rotorabs import rotors
from rotorabs.claims import claim_row, load_thesis_claims, not_covered_row, study_table, thesis_value
from rotorabs.datasets import complex_parts, variable
from rotorabs.models import ground_resonance as model
from rotorabs.studies.grid import coordinate, labelled_coordinate, parameter_grid

STABILITY_MODES = ("regressing_lag", "body_roll", "body_pitch", "regressing_absorber", "progressing_lag",
                   "regressing_flap", "progressing_flap", "progressing_absorber")


def rpm_sweep(rpm, a=0.0, zeta_a=0.0, alpha_m=0.0, tuning_rpm=750.0, label_rpm=500.0, s_beta_star=None,
              rotor="afdd") -> xr.Dataset:
    """Modes of the rotor-body system over ``rpm`` (RPM) for a grid of absorbers.

    ``a``, ``zeta_a``, ``alpha_m`` are scalars or 1-D sequences (dimensions in
    that order, then ``rpm`` and ``mode``); ``alpha_m = 0`` is the baseline
    rotor without absorber. ``rotor``: a package rotor name, a rotor file path,
    a rotor file mapping or a :class:`rotorabs.rotors.Rotor` (SI units, Table C-1
    layout), or the ``{name: value}`` dict of its parameters.

    Besides the modal variables, the scalar ``uniform_blade_flap_inertia`` (kg m^2): the flap inertia
    a uniform blade of the rotor's blade mass from the hinge to the tip would have (Table C-1's
    ``M_b`` and ``I_beta`` cannot both hold for one, see the rotor file's notes).
    """
    grid = parameter_grid(a=a, zeta_a=zeta_a, alpha_m=alpha_m)
    v = grid.values
    rpm = np.asarray(rpm, dtype=float)
    values = parameter_values(rotor)
    res = model.sweep(values, rpm, v["a"], v["zeta_a"], v["alpha_m"], tuning_rpm=tuning_rpm,
                      label_rpm=label_rpm, s_beta_star=s_beta_star)
    dims = grid.dims + ("rpm",)
    mdims = dims + ("mode",)
    diverged = np.broadcast_to(res.diverged, grid.shape + rpm.shape).astype("i1")
    # without an absorber (alpha_m = 0) its two modes are a meaningless massless limit: NaN
    absorber_mode = np.isin(np.array(model.MODES), ("regressing_absorber", "progressing_absorber"))
    mask = (~np.broadcast_to(res.has_absorber, grid.shape))[..., None, None] & absorber_mode
    mask = mask | diverged.astype(bool)[..., None]  # and nothing past the absorber's divergence

    def masked(x):
        return np.where(mask, complex(np.nan, np.nan) if np.iscomplexobj(x) else np.nan, x)

    data = {
        "frequency": variable(masked(res.frequency_hz), mdims, "Hz", "fixed-frame modal frequency"),
        "decay_rate": variable(masked(res.decay_rate), mdims, "s-1",
                               "modal decay rate -Re(s) Omega (negative: unstable)"),
        "damping_ratio": variable(masked(res.damping_ratio), mdims, "1", "modal damping ratio"),
        **complex_parts("eigenvalue", masked(res.eigenvalues), mdims, "1", "fixed-frame eigenvalue, per rev"),
        "alpha_f": variable(np.broadcast_to(res.alpha_f, grid.shape + rpm.shape), dims, "1",
                            "absorber rotating frequency / rotating lag frequency"),
        "diverged": variable(diverged, dims, "1", "absorber statically diverged (Omega^2 >= k_a/m_a)",
                             flag_values=np.array([0, 1], dtype="i1"), flag_meanings="stable diverged"),
        "nu_zeta": variable(res.nu_zeta, ("rpm",), "1", "rotating lag frequency, per rev"),
        "divergence_rpm": variable(res.divergence_rpm, (), "min-1",
                                   "rotor speed of the tuned absorber's static divergence"),
        "uniform_blade_flap_inertia": variable(model.uniform_blade_flap_inertia(values), (), "kg m2",
                                               "flap inertia of a uniform blade of the rotor's blade mass from "
                                               "the hinge to the tip, M_b (R - e)^2 / 3"),
    }
    coords = {**grid.coords, "rpm": coordinate("rpm", rpm),
              "mode": labelled_coordinate("mode", model.MODES, "mode label (tracked along rpm)"),
              "tuning_rpm": xr.Variable((), float(tuning_rpm), attrs={"units": "min-1",
                                                                    "long_name": "rotor speed where alpha_f = 1"})}
    return xr.Dataset(data, coords=coords)


def parameter_values(rotor) -> dict:
    """``{name: value}`` of a rotor's parameters; a dict without ``parameters`` already is that."""
    if isinstance(rotor, dict) and "parameters" not in rotor:
        return rotor
    loaded = rotors.load(rotor)
    loaded.value("precone", "rad")  # the ground-resonance model reads its angles in radians
    return loaded.values()


def _least_stable(ds: xr.Dataset, rpm_window=None):
    """Smallest decay rate over rpm (optionally a window) and mode, NaN skipped, and where it occurs."""
    decay = ds["decay_rate"]
    if rpm_window is not None:
        decay = decay.sel(rpm=slice(*rpm_window))
    stacked = decay.stack(point=("rpm", "mode"))
    index = stacked.fillna(np.inf).argmin("point")
    return stacked.min("point"), stacked["rpm"][index], stacked["mode"][index]


def stability_table(sweep: xr.Dataset, baseline: xr.Dataset) -> pd.DataFrame:
    """For every absorber case: the least-stable decay rate over the sweep, its RPM and mode,
    and whether the baseline instability is removed (least-stable decay rate >= 0)."""
    base_min, base_rpm, base_mode = _least_stable(baseline)
    case_min, case_rpm, case_mode = _least_stable(sweep)
    frame = pd.DataFrame({
        "a": case_min["a"].broadcast_like(case_min).values.ravel(),
        "zeta_a": case_min["zeta_a"].broadcast_like(case_min).values.ravel(),
        "alpha_m": case_min["alpha_m"].broadcast_like(case_min).values.ravel(),
        "min_decay_rate_per_s": np.round(case_min.values.ravel(), 4),
        "rpm_at_min": case_rpm.values.ravel(),
        "mode_at_min": case_mode.values.ravel(),
    })
    frame["unstable"] = frame["min_decay_rate_per_s"] < 0
    frame["baseline_min_decay_rate_per_s"] = round(float(base_min), 4)
    frame["baseline_rpm_at_min"] = float(base_rpm)
    frame["instability_removed"] = (float(base_min) < 0) & ~frame["unstable"]
    frame["reduction_of_worst_instability_per_s"] = np.round(frame["min_decay_rate_per_s"] - float(base_min), 4)
    window = coalescence_window(baseline)
    if window is not None:
        near, _, _ = _least_stable(sweep, window)
        frame[f"min_decay_rate_{window[0]:g}_{window[1]:g}_rpm_per_s"] = np.round(near.values.ravel(), 4)
    return frame


def coalescence_window(baseline: xr.Dataset, margin_rpm=100.0):
    """The baseline's unstable RPM range widened by ``margin_rpm`` each side (None if stable)."""
    unstable = baseline["rpm"].where(baseline["decay_rate"].min("mode") < 0)
    if int(unstable.count()) == 0:
        return None
    return float(unstable.min()) - margin_rpm, float(unstable.max()) + margin_rpm


def _instability(ds: xr.Dataset):
    """Onset RPM (first unstable point), least-stable decay rate and its RPM, per leading case."""
    lag_roll = ds["decay_rate"].min("mode")
    unstable = lag_roll < 0
    onset = ds["rpm"].where(unstable).min("rpm")
    return onset, lag_roll.min("rpm"), lag_roll.idxmin("rpm")


def baseline_sensitivity(rpm, factors, label_rpm=500.0, rotor="afdd") -> xr.Dataset:
    """How the baseline instability moves with the three assumed blade values.

    Each of ``flap_frequency_nonrotating``, ``lag_frequency_nonrotating`` and
    ``lag_damping`` is multiplied by each of ``factors`` in turn (the others at
    their rotor-file values; ``rotor`` as in :func:`rpm_sweep`). Variables over ``(parameter, factor)``: ``onset_rpm``
    (first unstable speed, NaN if stable), ``min_decay_rate`` (1/s) and
    ``rpm_at_min``.
    """
    names = ("flap_frequency_nonrotating", "lag_frequency_nonrotating", "lag_damping")
    factors = np.asarray(factors, dtype=float)
    out = {k: np.full((len(names), factors.size), np.nan) for k in ("onset", "depth", "where")}
    log = logging.getLogger("rotorabs.job")
    values = parameter_values(rotor)
    for i, name in enumerate(names):
        for j, f in enumerate(factors):  # a few small sweeps, each batched over rpm
            log.info("sensitivity %d/%d: %s x %g", i * factors.size + j + 1, len(names) * factors.size, name, f)
            varied = {**values, name: values[name] * f}
            onset, depth, where = _instability(rpm_sweep(rpm, label_rpm=label_rpm, rotor=varied))
            out["onset"][i, j], out["depth"][i, j], out["where"][i, j] = float(onset), float(depth), float(where)
    dims = ("parameter", "factor")
    return xr.Dataset(
        {"onset_rpm": variable(out["onset"], dims, "min-1", "first rotor speed with an unstable mode"),
         "min_decay_rate": variable(out["depth"], dims, "s-1", "least-stable decay rate over the sweep"),
         "rpm_at_min": variable(out["where"], dims, "min-1", "rotor speed of the least-stable point")},
        coords={"parameter": labelled_coordinate("parameter", names, "assumed rotor value varied"),
                "factor": xr.Variable(("factor",), factors,
                                      attrs={"units": "1", "long_name": "multiplier on the assumed value"})},
    )


def claims(sweep: xr.Dataset, baseline: xr.Dataset, thesis_claims) -> pd.DataFrame:
    """The S3 rows of the thesis claims from the sweep and baseline datasets (``thesis_claims``: the
    claims CSV path or frame, :func:`rotorabs.claims.load_thesis_claims`)."""
    thesis_claims = load_thesis_claims(thesis_claims)
    table = stability_table(sweep, baseline)
    rows = []
    _, base_rpm, _ = _least_stable(baseline)
    rows.append(claim_row("S3.baseline.instability_rpm", thesis_value(thesis_claims, "S3.baseline.instability_rpm"),
                          float(base_rpm), "RPM", note="least-stable point of the baseline sweep "
                          f"(decay rate {table['baseline_min_decay_rate_per_s'].iloc[0]:.3f} 1/s)"))
    complete = len(table) == 18
    if complete:
        removed = int(table["instability_removed"].sum())
        rows.append(claim_row("S3.cases_stabilized", thesis_value(thesis_claims, "S3.cases_stabilized"),
                              removed, "count", tolerance=0,
                              note="cases whose least-stable decay rate over the non-diverged sweep is >= 0"))
        kept = table[~table["instability_removed"]]
        value = " ".join(f"{r.a:g} {r.zeta_a:g} {r.alpha_m:g}" for r in kept.itertuples()) or "none"
        near = [c for c in table.columns if c.startswith("min_decay_rate_") and c.endswith("_rpm_per_s")]
        column = near[0] if near else "min_decay_rate_per_s"
        closest = table.sort_values(column).iloc[0]
        note = (f"least margin {'near the coalescence (' + column + ')' if near else 'over the sweep'}: "
                f"a = {closest.a:g}, zeta_a = {closest.zeta_a:g}, alpha_m = {closest.alpha_m:g} "
                f"({closest[column]:.3f} 1/s); the model removes the instability in every case. The count "
                "depends on the assumed blade mass distribution (docs/models/ground_resonance.md)")
        rows.append(claim_row("S3.unstabilized_case", thesis_value(thesis_claims, "S3.unstabilized_case"), value, "-",
                              note=note))
    else:
        for cid in ("S3.cases_stabilized", "S3.unstabilized_case"):
            rows.append(not_covered_row(thesis_claims, cid, "the configured grid is not the 18 cases of Table 3-5"))
    alpha_f = sweep["alpha_f"].isel({d: 0 for d in ("a", "zeta_a", "alpha_m") if d in sweep["alpha_f"].dims})
    for rpm, cid in ((540.0, "S3.alpha_f.at_540rpm"), (830.0, "S3.alpha_f.at_830rpm")):
        rows.append(claim_row(cid, thesis_value(thesis_claims, cid), float(alpha_f.interp(rpm=rpm)), "1",
                              note=f"Eq. 3.84 with tuning at {float(sweep['tuning_rpm']):g} RPM and the assumed "
                                   "non-rotating lag frequency; the thesis' 1.5-0.5 range implies a lag "
                                   "frequency that varies faster with RPM"))
    return study_table(rows, thesis_claims, "S3")
