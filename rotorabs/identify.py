"""Identification of unstated model inputs: bounded weighted least squares with an identifiability verdict.

Usable on any model. The three inputs are

* :class:`Targets`: the quantities to reproduce, each with a value and a standard uncertainty
  ``sigma`` (a thesis' printed number, a measured frequency or damping ratio, ...);
* :class:`Parameter` s: the free inputs, each with physical bounds stated *before* fitting and
  an optional initial guess;
* a *batch model*: a callable mapping parameter vectors of shape ``(k, p)`` to predicted
  targets of shape ``(k, m)`` (:func:`batched` wraps a one-vector model). Every Jacobian
  (bound-aware finite differences) and a one-parameter profile are one model call.

:func:`identify` minimises ``sum(((pred - target) / sigma)^2)`` with
:func:`scipy.optimize.least_squares` from a seeded Latin-hypercube or Sobol set of starts inside
the bounds (:mod:`scipy.stats.qmc`), keeps the distinct minima, and reports the covariance
``(J^T J)^-1`` of the weighted Jacobian ``J`` (unless ``absolute_sigma``, inflated by ``chi^2/dof``,
the squared Birge ratio, when that exceeds 1), standard errors, correlations, the singular values
of ``J`` taken with respect to the parameters in units of their bound widths, a profile (cost
against each parameter, the others refitted) and a verdict: *not identifiable* when

1. ``J`` is rank-deficient or has a near-flat direction: condition number above
   ``max_condition``, or a direction whose standard error exceeds the whole bound range;
   the direction is named as a combination of the parameters;
2. several distinct minima have statistically equal cost: ``delta chi^2`` (scaled like the
   covariance) below the ``confidence`` quantile of chi-square with ``p`` degrees of freedom,
   i.e. another minimum lies inside the joint confidence region of the best one;
3. a parameter sits on its bound (then the data push it past what the bounds allow).

:class:`Identification` names, for each unstated input, the claim ids it is fitted to and the
disjoint claim ids that then test it (:func:`check_disjoint`); :func:`score_validation` scores the
prediction on them. Units: whatever the caller's model uses; ``sigma`` is in the target's unit,
the cost and chi-square are dimensionless.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal

import numpy as np
import pandas as pd
import xarray as xr
from scipy import special

from rotorabs.claims import DIFFERS, default_tolerance
from rotorabs.datasets import variable
from rotorabs.scenarios import FITTED, REPRODUCED_ON_VALIDATION

BatchModel = Callable[[np.ndarray], np.ndarray]
"""``model(theta)`` with ``theta`` of shape ``(k, p)`` returns predictions of shape ``(k, m)``."""



def chi2_quantile(q, dof):
    """Quantile ``q`` of the chi-square distribution with ``dof`` degrees of freedom (as
    ``scipy.stats.chi2.ppf``, from :mod:`scipy.special`: importing scipy.stats costs 0.5 s)."""
    return 2.0 * special.gammaincinv(0.5 * np.asarray(dof, dtype=float), q)


def chi2_survival(x, dof):
    """Survival function ``P(X > x)`` of the chi-square distribution with ``dof`` degrees of freedom (as
    ``scipy.stats.chi2.sf``)."""
    return special.chdtrc(dof, x)


# ---------------------------------------------------------------- inputs


@dataclass(frozen=True)
class Parameter:
    """A free model input with physical bounds ``lower < upper`` (stated before fitting), in ``units``."""

    name: str
    lower: float
    upper: float
    initial: float | None = None
    units: str = "1"

    def __post_init__(self):
        object.__setattr__(self, "lower", float(self.lower))
        object.__setattr__(self, "upper", float(self.upper))
        if not (np.isfinite(self.lower) and np.isfinite(self.upper) and self.lower < self.upper):
            raise ValueError(f"{self.name}: bounds must be finite with lower < upper, got {self.lower}, {self.upper}")
        if self.initial is not None and not self.lower <= self.initial <= self.upper:
            raise ValueError(f"{self.name}: initial guess {self.initial} outside [{self.lower}, {self.upper}]")


@dataclass(frozen=True)
class Targets:
    """Target quantities: ``names``, ``values`` and standard uncertainties ``sigma`` (> 0), same units.

    ``units`` is one unit string for all targets or one per target.
    """

    names: tuple[str, ...]
    values: np.ndarray
    sigma: np.ndarray
    units: str | tuple[str, ...] = "1"

    def __post_init__(self):
        names = tuple(str(n) for n in self.names)
        values = np.asarray(self.values, dtype=float).reshape(-1)
        sigma = np.broadcast_to(np.asarray(self.sigma, dtype=float), values.shape).copy()
        if len(names) != values.size or len(set(names)) != len(names):
            raise ValueError("targets need one unique name per value")
        if not np.all(sigma > 0):
            raise ValueError("every sigma must be positive")
        units = (self.units,) * len(names) if isinstance(self.units, str) else tuple(self.units)
        if len(units) != len(names):
            raise ValueError("give one unit string, or one per target")
        for name, value in (("names", names), ("values", values), ("sigma", sigma), ("units", units)):
            object.__setattr__(self, name, value)

    @classmethod
    def from_printed(cls, names: Sequence[str], printed: Sequence[str], units: str | tuple[str, ...] = "1",
                     scale: float = 1.0, sigma: str = "rounding"):
        """Targets from numbers as printed; values and sigma times ``scale`` (e.g. 0.01 for percentages
        printed, fractions fitted). ``sigma`` (:data:`SIGMA_MODELS`): ``"rounding"``, the printed precision
        alone (:func:`rounding_sigma`); ``"tolerance"``, the claims tolerance (:func:`tolerance_sigma`)."""
        if sigma not in SIGMA_MODELS:
            raise ValueError(f"sigma must be one of {sorted(SIGMA_MODELS)}, got {sigma!r}")
        return cls(tuple(names), scale * np.array([float(v) for v in printed]),
                   scale * np.array([SIGMA_MODELS[sigma](v) for v in printed]), units)


def rounding_sigma(printed: str) -> float:
    """Standard uncertainty of a number known only as printed: half a unit of the last digit, uniform.

    A value printed to ``N`` decimals lies anywhere in ``+-0.5 * 10^-N``; the standard deviation of
    that uniform distribution is ``0.5 * 10^-N / sqrt(3)`` (``"14.1"``: 0.0289). Same unit as the value.
    Right when the model could reproduce the number exactly and only the printing blurs it.
    """
    exponent = Decimal(str(printed).strip()).as_tuple().exponent
    return 0.5 * 10.0 ** exponent / np.sqrt(3.0)


def tolerance_sigma(printed: str) -> float:
    """The claims tolerance of a printed number as its standard uncertainty: 5 % of the value or half a
    unit of its last digit, whichever is larger (:func:`rotorabs.claims.default_tolerance`; ``"14.1"``:
    0.705, ``"0.2"``: 0.05). Same unit as the value.

    A model error model: when the model differs from the source by more than its printing (chi2/dof
    far above 1 with :func:`rounding_sigma`), rounding weights make the largest printed values dominate
    the fit, since a fixed 0.03-point sigma on a 30 % value is a 0.1 % demand. Weighting each residual by
    the band within which the claim counts as reproduced asks the same relative agreement of every
    claim: the fit then minimises in the units the claims are scored in.
    """
    return default_tolerance(str(printed))


SIGMA_MODELS = {"rounding": rounding_sigma, "tolerance": tolerance_sigma}
"""How :meth:`Targets.from_printed` sets a printed number's standard uncertainty."""


def batched(model: Callable[[np.ndarray], np.ndarray]) -> BatchModel:
    """A batch model from a model of one parameter vector ``(p,) -> (m,)`` (a loop over the batch)."""
    def batch(theta):
        return np.stack([np.asarray(model(t), dtype=float) for t in np.atleast_2d(theta)])
    return batch


# ---------------------------------------------------------------- the weighted problem


def finite_difference_jacobian(model: BatchModel, x, lower, upper, step: float = 1e-6) -> np.ndarray:
    """Jacobian ``(m, p)`` of a batch model at ``x`` from one call on ``2 p`` points.

    Step ``step`` bound widths; central inside the bounds, clipped to one side next to a bound (the
    model is never evaluated outside them). Units: model output per parameter unit.
    """
    x = np.asarray(x, dtype=float)
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    h = step * (upper - lower)
    up, down = np.minimum(x + h, upper), np.maximum(x - h, lower)
    f = np.asarray(model(np.concatenate([x + np.diag(up - x), x + np.diag(down - x)])), dtype=float)
    return ((f[:x.size] - f[x.size:]) / (up - down)[:, None]).T



@dataclass(frozen=True)
class _Problem:
    """Weighted residuals of ``model`` with some parameters held at ``fixed`` values (NaN: free)."""

    model: BatchModel
    targets: Targets
    lower: np.ndarray
    upper: np.ndarray
    fixed: np.ndarray
    step: float

    @property
    def free(self):
        return np.isnan(self.fixed)

    def full(self, x):
        """Parameter vectors ``(k, p)`` from free-parameter vectors ``(k, p_free)``."""
        x = np.atleast_2d(x)
        theta = np.broadcast_to(self.fixed, (x.shape[0], self.fixed.size)).copy()
        theta[:, self.free] = x
        return theta

    def residuals(self, x):
        """Weighted residuals ``(pred - target) / sigma``, shape ``(k, m)``, one model call."""
        pred = np.asarray(self.model(self.full(x)), dtype=float).reshape(np.atleast_2d(x).shape[0], -1)
        return (pred - self.targets.values) / self.targets.sigma

    def jacobian(self, x):
        """Weighted Jacobian ``(m, p_free)`` (:func:`finite_difference_jacobian`, one model call)."""
        return finite_difference_jacobian(self.residuals, x, self.lower[self.free], self.upper[self.free], self.step)

    def fit(self, x0):
        """Bounded least squares (trust-region reflective) of the free parameters from ``x0``."""
        from scipy.optimize import least_squares  # here: the claims and tables that import this need no fit

        lo, hi = self.lower[self.free], self.upper[self.free]
        return least_squares(lambda x: self.residuals(x)[0], x0, jac=self.jacobian, bounds=(lo, hi),
                             x_scale=hi - lo, method="trf")


# ---------------------------------------------------------------- results


@dataclass(frozen=True)
class IdentificationResult:
    """Everything :func:`identify` found. Parameter-valued arrays are in each parameter's ``units``.

    ``cost = chi2 / 2`` (scipy's convention); ``covariance_scale = max(1, chi2/dof)`` multiplies
    ``(J^T J)^-1`` unless sigma is taken as absolute. ``singular_values`` and the rows of
    ``singular_vectors`` (descending) belong to the weighted Jacobian with respect to the parameters
    in bound widths. Per start: the start point, the optimum reached, its cost and the index of its
    distinct minimum (-1: not converged). ``profile_values``/``profile_delta_chi2`` are
    ``(p, n_profile)``, ``delta chi2`` scaled like the covariance.
    """

    parameters: tuple[Parameter, ...]
    targets: Targets
    estimate: np.ndarray
    cost: float
    chi2: float
    dof: int
    prediction: np.ndarray
    jacobian: np.ndarray
    covariance_scale: float
    covariance: np.ndarray
    singular_values: np.ndarray
    singular_vectors: np.ndarray
    at_bound: np.ndarray
    start_points: np.ndarray
    start_optima: np.ndarray
    start_costs: np.ndarray
    start_minimum: np.ndarray
    minima: np.ndarray
    minima_costs: np.ndarray
    profile_values: np.ndarray
    profile_delta_chi2: np.ndarray
    reasons: tuple[str, ...]
    goodness_of_fit: str
    settings: dict = field(default_factory=dict)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    @property
    def identifiable(self) -> bool:
        return not self.reasons

    @property
    def verdict(self) -> str:
        """``identifiable``, or ``not identifiable: `` and the reasons."""
        return "identifiable" if self.identifiable else "not identifiable: " + "; ".join(self.reasons)

    @property
    def chi2_per_dof(self) -> float:
        return self.chi2 / self.dof if self.dof > 0 else np.nan

    @property
    def residuals(self) -> np.ndarray:
        """``prediction - target`` in the targets' units."""
        return self.prediction - self.targets.values

    @property
    def weighted_residuals(self) -> np.ndarray:
        return self.residuals / self.targets.sigma

    @property
    def standard_error(self) -> np.ndarray:
        return np.sqrt(np.diag(self.covariance))

    @property
    def correlation(self) -> np.ndarray:
        se = self.standard_error
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.covariance / np.outer(se, se)

    @property
    def condition_number(self) -> float:
        s = self.singular_values
        return float(s[0] / s[-1]) if s[-1] > 0 else np.inf

    def predict(self, model: BatchModel) -> tuple[np.ndarray, np.ndarray]:
        """Another batch model's outputs at the estimate (e.g. validation claims) and their standard
        errors from the covariance, ``J C J^T`` with ``J`` by :func:`finite_difference_jacobian`."""
        jac = finite_difference_jacobian(model, self.estimate, [p.lower for p in self.parameters],
                                         [p.upper for p in self.parameters], self.settings["step"])
        value = np.asarray(model(self.estimate[None]), dtype=float)[0]
        return value, np.sqrt(np.einsum("ij,jk,ik->i", jac, self.covariance, jac))

    def to_dataset(self) -> xr.Dataset:
        """The result as a Dataset, dims ``parameter``, ``other_parameter``, ``target``, ``start``,
        ``minimum``, ``direction``, ``profile_point``; verdict in the attributes.

        Parameter-valued variables need one unit for all parameters, target-valued ones one unit for
        all targets (nondimensionalise first otherwise): a variable has one ``units``.
        """
        pu = _common_unit([p.units for p in self.parameters], "parameters")
        tu = _common_unit(self.targets.units, "targets")
        P, T = ("parameter",), ("target",)
        data = {
            "lower_bound": variable([p.lower for p in self.parameters], P, pu, "lower bound stated before fitting"),
            "upper_bound": variable([p.upper for p in self.parameters], P, pu, "upper bound stated before fitting"),
            "estimate": variable(self.estimate, P, pu, "best-fit parameter value"),
            "standard_error": variable(self.standard_error, P, pu, "standard error of the estimate"),
            "at_bound": variable(self.at_bound.astype(np.int8), P, "1", "1 where the estimate sits on a bound"),
            "covariance": variable(self.covariance, P + ("other_parameter",), _power(pu, 2),
                                   "parameter covariance (J^T J)^-1 times covariance_scale"),
            "correlation": variable(self.correlation, P + ("other_parameter",), "1", "parameter correlation"),
            "target_value": variable(self.targets.values, T, tu, "target value"),
            "sigma": variable(self.targets.sigma, T, tu, "standard uncertainty of the target"),
            "prediction": variable(self.prediction, T, tu, "model prediction at the estimate"),
            "residual": variable(self.residuals, T, tu, "prediction minus target"),
            "weighted_residual": variable(self.weighted_residuals, T, "1", "(prediction - target) / sigma"),
            "jacobian": variable(self.jacobian, T + P, _power(pu, -1),
                                 "weighted Jacobian d((prediction - target)/sigma)/d(parameter)"),
            "singular_value": variable(self.singular_values, ("direction",), "1",
                                       "singular value of the weighted Jacobian, parameters in bound widths"),
            "singular_vector": variable(self.singular_vectors, ("direction",) + P, "1",
                                        "right singular vector (parameter direction in bound widths)"),
            "start_point": variable(self.start_points, ("start",) + P, pu, "multistart initial point"),
            "start_optimum": variable(self.start_optima, ("start",) + P, pu, "optimum reached from the start"),
            "start_cost": variable(self.start_costs, ("start",), "1", "cost (chi2 / 2) reached from the start"),
            "start_minimum": variable(self.start_minimum, ("start",), "1",
                                      "index of the distinct minimum reached (-1: not converged)"),
            "minimum_estimate": variable(self.minima, ("minimum",) + P, pu, "distinct minimum, best first"),
            "minimum_delta_chi2": variable(2 * (self.minima_costs - self.cost) / self.covariance_scale,
                                           ("minimum",), "1", "chi2 above the best minimum / covariance_scale"),
            "profile_value": variable(self.profile_values, P + ("profile_point",), pu,
                                      "profiled parameter value (the others refitted)"),
            "profile_delta_chi2": variable(self.profile_delta_chi2, P + ("profile_point",), "1",
                                           "profile chi2 above the best fit / covariance_scale"),
            "cost": variable(self.cost, (), "1", "least-squares cost chi2 / 2 at the estimate"),
            "chi2": variable(self.chi2, (), "1", "sum of squared weighted residuals"),
            "dof": variable(self.dof, (), "1", "degrees of freedom, targets minus parameters"),
            "chi2_per_dof": variable(self.chi2_per_dof, (), "1", "chi2 / dof"),
            "covariance_scale": variable(self.covariance_scale, (), "1", "factor applied to (J^T J)^-1"),
            "condition_number": variable(self.condition_number, (), "1",
                                         "condition number of the weighted Jacobian, parameters in bound widths"),
            "identifiable": variable(np.int8(self.identifiable), (), "1", "1 if identifiable by the verdict rules"),
        }
        coords = {
            "parameter": variable(list(self.names), P, "1", "free parameter"),
            "other_parameter": variable(list(self.names), ("other_parameter",), "1", "free parameter"),
            "target": variable(list(self.targets.names), T, "1", "target quantity"),
        }
        attrs = {"verdict": self.verdict, "goodness_of_fit": self.goodness_of_fit,
                 **{f"setting_{k}": v for k, v in self.settings.items()}}
        return xr.Dataset(data, coords=coords, attrs=attrs)


def _common_unit(units, what: str) -> str:
    units = set(units)
    if len(units) != 1:
        raise ValueError(f"the {what} have different units {sorted(units)}; give them one unit to export")
    return units.pop()


def _power(unit: str, n: int) -> str:
    """UDUNITS string of ``unit**n`` (``"1"`` stays ``"1"``)."""
    if unit == "1":
        return "1"
    return f"({unit})^{n}" if n > 0 else f"1/({unit})^{-n}"


# ---------------------------------------------------------------- identification


def identify(model: BatchModel, targets: Targets, parameters: Sequence[Parameter], *, n_starts: int = 16,
             sampler: str = "lhs", seed: int = 0, absolute_sigma: bool = False, max_condition: float = 1e6,
             confidence: float = 0.95, cluster_tol: float = 1e-3, profile_points: int = 21,
             step: float = 1e-6) -> IdentificationResult:
    """Fit ``parameters`` to ``targets`` with ``model`` and judge whether the data determine them.

    Parameters
    ----------
    model : batch model ``(k, p) -> (k, m)``, finite everywhere inside the bounds.
    n_starts, sampler, seed : number of multistart points, ``"lhs"`` (Latin hypercube) or ``"sobol"``
        (scrambled; ``n_starts`` a power of 2), and the sampler's seed. Parameters with an initial
        guess add one start (the others at mid-bound) before the sampled ones.
    absolute_sigma : take ``sigma`` as exact (covariance ``(J^T J)^-1``); otherwise the covariance and
        every ``delta chi2`` are scaled by ``max(1, chi2/dof)``.
    max_condition : condition number above which ``J`` counts as having a flat direction.
    confidence : level of the joint confidence region for "statistically equal" minima.
    cluster_tol : two optima within this many bound widths (each parameter) are one minimum.
    profile_points : grid points per parameter across its bounds (0: no profile).
    step : finite-difference step, in bound widths.
    """
    parameters = tuple(parameters)
    lower = np.array([p.lower for p in parameters])
    upper = np.array([p.upper for p in parameters])
    width = upper - lower
    problem = _Problem(model, targets, lower, upper, np.full(len(parameters), np.nan), step)
    starts = _starts(parameters, n_starts, sampler, seed)
    fits = [problem.fit(x0) for x0 in starts]
    optima = np.array([f.x for f in fits])
    costs = np.array([f.cost for f in fits])
    converged = np.array([f.success for f in fits])
    label, representatives = _distinct_minima(optima, costs, converged, width, cluster_tol)
    minima, minima_costs = optima[representatives], costs[representatives]
    best = fits[representatives[0]]

    m, p = targets.values.size, len(parameters)
    dof = m - p
    chi2 = 2.0 * best.cost
    scale = 1.0 if absolute_sigma or dof <= 0 else max(1.0, chi2 / dof)
    jac = problem.jacobian(best.x)
    _, s, vt = np.linalg.svd(jac * width, full_matrices=False)
    covariance = _covariance(s, vt, width, scale)
    at_bound = (best.active_mask != 0) | (best.x <= lower + step * width) | (best.x >= upper - step * width)
    profile_values, profile_cost = _profiles(problem, best.x, profile_points)
    threshold = chi2_quantile(confidence, p)
    reasons = (_flat_reasons(parameters, s, vt, scale, max_condition)
               + _minima_reasons(parameters, minima, 2 * (minima_costs - best.cost) / scale, threshold)
               + _bound_reasons(parameters, best.x, at_bound))
    return IdentificationResult(
        parameters=parameters, targets=targets, estimate=best.x, cost=float(best.cost), chi2=chi2, dof=dof,
        prediction=targets.values + targets.sigma * best.fun, jacobian=jac, covariance_scale=scale,
        covariance=covariance, singular_values=s, singular_vectors=vt, at_bound=at_bound, start_points=starts,
        start_optima=optima, start_costs=costs, start_minimum=label, minima=minima, minima_costs=minima_costs,
        profile_values=profile_values, profile_delta_chi2=2 * (profile_cost - best.cost) / scale,
        reasons=reasons, goodness_of_fit=_goodness_of_fit(chi2, dof, confidence),
        settings=dict(n_starts=n_starts, sampler=sampler, seed=seed, absolute_sigma=int(absolute_sigma),
                      max_condition=max_condition, confidence=confidence, cluster_tol=cluster_tol, step=step))


def _starts(parameters, n_starts, sampler, seed) -> np.ndarray:
    """Initial points ``(n, p)``: the initial guesses (if any), then ``n_starts`` sampled in the bounds."""
    from scipy.stats import qmc  # here: scipy.stats costs 0.5 s at import and only the starts need it

    lower = np.array([p.lower for p in parameters])
    upper = np.array([p.upper for p in parameters])
    if sampler == "lhs":
        unit = qmc.LatinHypercube(len(parameters), seed=seed).random(n_starts)
    elif sampler == "sobol":
        if n_starts & (n_starts - 1):
            raise ValueError("a Sobol set needs n_starts a power of 2")
        unit = qmc.Sobol(len(parameters), seed=seed).random(n_starts)
    else:
        raise ValueError(f"sampler must be 'lhs' or 'sobol', got {sampler!r}")
    sampled = qmc.scale(unit, lower, upper)
    if all(p.initial is None for p in parameters):
        return sampled
    guess = np.array([0.5 * (p.lower + p.upper) if p.initial is None else p.initial for p in parameters])
    return np.vstack([guess, sampled])


def _distinct_minima(optima, costs, converged, width, tol):
    """Cluster the converged optima, taken in order of cost: an optimum within ``tol`` bound widths (every
    parameter) of a lower-cost representative joins it, otherwise it is a new minimum. Returns each start's
    minimum label (-1 if not converged) and the start index representing each minimum, best first."""
    label = np.full(costs.size, -1)
    representatives = []
    for i in np.flatnonzero(converged)[np.argsort(costs[converged], kind="stable")]:
        near = [k for k, j in enumerate(representatives) if np.all(np.abs(optima[i] - optima[j]) <= tol * width)]
        if near:
            label[i] = near[0]
        else:
            label[i] = len(representatives)
            representatives.append(i)
    if not representatives:
        raise RuntimeError("no start converged")
    return label, representatives


def _covariance(s, vt, width, scale) -> np.ndarray:
    """``scale (J^T J)^-1`` in parameter units from the SVD of ``J diag(width)``; ``inf`` if rank-deficient."""
    p = width.size
    if s[-1] <= s[0] * p * np.finfo(float).eps:
        return np.full((p, p), np.inf)
    unit_cov = (vt.T / s**2) @ vt
    return scale * unit_cov * np.outer(width, width)


def _direction(parameters, vector) -> str:
    """A parameter-space direction (bound widths) as text, e.g. ``+0.707 p1 -0.707 p2``."""
    vector = vector * np.sign(vector[np.argmax(np.abs(vector))])
    terms = [f"{c:+.3f} {p.name}" for c, p in zip(vector, parameters) if abs(c) >= 0.05]
    return " ".join(terms) + " (in bound widths)"


def _flat_reasons(parameters, s, vt, scale, max_condition) -> list[str]:
    """Rule 1: a near-flat direction (condition number) or a direction the data leave unbounded."""
    cond = s[0] / s[-1] if s[-1] > 0 else np.inf
    if cond > max_condition:
        return [f"near-flat direction {_direction(parameters, vt[-1])}: condition number {cond:.3g} "
                f"> {max_condition:.3g}"]
    with np.errstate(divide="ignore"):
        extent = np.sqrt(scale) / s
    return [f"poorly constrained direction {_direction(parameters, v)}: standard error {e:.3g} bound widths "
            "exceeds the bound range" for e, v in zip(extent, vt) if e > 1.0]


def _minima_reasons(parameters, minima, delta_chi2, threshold) -> list[str]:
    """Rule 2: other distinct minima inside the joint confidence region of the best."""
    equal = np.flatnonzero(delta_chi2 < threshold)
    if equal.size < 2:
        return []
    shown = "; ".join(", ".join(f"{p.name}={v:.6g}" for p, v in zip(parameters, minima[k])) for k in equal[:4])
    return [f"{equal.size} distinct minima with statistically equal cost (delta chi2 < {threshold:.3g}): "
            f"{shown}" + (" ..." if equal.size > 4 else "")]


def _bound_reasons(parameters, x, at_bound) -> list[str]:
    """Rule 3: a parameter on its bound."""
    return [f"{p.name} = {v:.6g} on its {'lower' if v - p.lower < p.upper - v else 'upper'} bound"
            for p, v, hit in zip(parameters, x, at_bound) if hit]


def _goodness_of_fit(chi2, dof, confidence) -> str:
    """Whether the residuals are consistent with the stated sigma (chi-square test)."""
    if dof <= 0:
        return f"no degrees of freedom left (dof = {dof}); the fit cannot test the model"
    p_value = chi2_survival(chi2, dof)
    consistent = p_value >= 1 - confidence
    return (f"chi2/dof = {chi2 / dof:.4g} (dof {dof}, p = {p_value:.3g}): residuals "
            + ("consistent with" if consistent else "larger than") + " the stated uncertainties")


def _profiles(problem: _Problem, best, n_points):
    """Profile cost per parameter on ``n_points`` across its bounds, the other parameters refitted.

    One parameter: one batched model call. More: refits walk outward from the estimate, each warm-
    started from its neighbour. Returns values and costs, ``(p, n_points)``.
    """
    p = best.size
    values = np.linspace(problem.lower, problem.upper, n_points).T
    if n_points == 0:
        return values, values.copy()
    if p == 1:
        return values, 0.5 * np.sum(problem.residuals(values.T) ** 2, axis=1)[None]
    costs = np.empty_like(values)
    for j in range(p):
        centre = int(np.argmin(np.abs(values[j] - best[j])))
        for path in (range(centre, n_points), range(centre - 1, -1, -1)):
            x = np.delete(best, j)
            for i in path:
                fixed = np.full(p, np.nan)
                fixed[j] = values[j, i]
                fit = _Problem(problem.model, problem.targets, problem.lower, problem.upper, fixed,
                               problem.step).fit(x)
                x, costs[j, i] = fit.x, fit.cost
    return values, costs


# ---------------------------------------------------------------- identification set / validation set


class OverlapError(ValueError):
    """A claim is used both to fit an input and to validate one."""


@dataclass(frozen=True)
class Identification:
    """Which claims identify each unstated input, and which claims then test it.

    ``fitted`` and ``validation`` map each input's name to claim ids; ``split`` says how the split was
    made (stated before fitting). The two sets are disjoint across all inputs: a claim that shaped any
    fitted input cannot test the prediction that depends on it (checked on construction).
    """

    fitted: Mapping[str, tuple[str, ...]]
    validation: Mapping[str, tuple[str, ...]]
    split: str = ""

    def __post_init__(self):
        object.__setattr__(self, "fitted", {k: tuple(v) for k, v in self.fitted.items()})
        object.__setattr__(self, "validation", {k: tuple(v) for k, v in self.validation.items()})
        check_disjoint(self)

    @property
    def fitted_ids(self) -> set[str]:
        return {c for ids in self.fitted.values() for c in ids}

    @property
    def validation_ids(self) -> set[str]:
        return {c for ids in self.validation.values() for c in ids}


def check_disjoint(spec: Identification) -> None:
    """Raise :class:`OverlapError` if a claim id is in both the fitted and the validation set, or if an
    input has fitted claims but no validation claims (or the reverse)."""
    if set(spec.fitted) != set(spec.validation):
        raise OverlapError(f"inputs with fitted claims {sorted(spec.fitted)} differ from inputs with "
                           f"validation claims {sorted(spec.validation)}")
    both = spec.fitted_ids & spec.validation_ids
    if both:
        raise OverlapError(f"claims both fitted and used for validation: {sorted(both)}")


def score_validation(spec: Identification, printed: Mapping[str, str], predicted: Mapping[str, float],
                     tolerance: Mapping[str, float] | None = None) -> pd.DataFrame:
    """Score every claim of ``spec`` against the fitted model's prediction.

    ``printed``: claim id -> value as printed; ``predicted``: claim id -> prediction at the fitted
    inputs; ``tolerance``: claim id -> tolerance in the claim's unit (default: the claims table's
    5 % or half a unit of the last printed digit, :func:`rotorabs.claims.default_tolerance`).
    Status: ``fitted`` for a fitted claim (it cannot test anything), ``reproduced on validation``
    for a validation claim within tolerance, else ``differs``. Columns ``id, role, thesis_value,
    predicted, difference, tolerance, status``.
    """
    check_disjoint(spec)
    rows = []
    for role, ids in (("fitted", spec.fitted_ids), ("validation", spec.validation_ids)):
        for cid in sorted(ids):
            value = float(printed[cid])
            tol = default_tolerance(printed[cid]) if tolerance is None else float(tolerance[cid])
            diff = float(predicted[cid]) - value
            if role == "fitted":
                status = FITTED
            else:
                status = REPRODUCED_ON_VALIDATION if abs(diff) <= tol + 1e-12 else DIFFERS
            rows.append(dict(id=cid, role=role, thesis_value=value, predicted=float(predicted[cid]),
                             difference=diff, tolerance=tol, status=status))
    return pd.DataFrame(rows)
