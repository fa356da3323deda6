""" "Next": the MII rate and the probability of an MII in the planned exposure, from a
sliding window of the load factors at the aircraft's centre of mass.

1. **Spectra** (Welch): the one-sided cross-spectral matrix G(f) [3 x 3] of (Nx, Ny, Nz)
   over the window (Hann segments, 50 % overlap, each segment's mean removed), integrated
   up to ``f_max`` (0.5 Hz: ship motion lies below ~0.3 Hz; above it is sensor noise):

       Sigma = int Re G(f) df        (m0, the covariance)
       Sigma' = int (2 pi f)^2 Re G(f) df   (m2, the covariance of the rates)

   (docs/theory.md#36-frequency-domain-statistics for the spectral moments).
2. **Design points** of the Gaussian N(mean, Sigma) on the configuration's envelope
   (:meth:`EnvelopeSurface.design_points`, docs/theory.md#108-design-point), mean the
   window's mean load. At each, the linearised margin g = beta - alpha . u up-crosses
   zero at Rice's first-order rate

       nu_j = nu0_j exp(-beta_j^2 / 2),   nu0_j = sqrt(alpha^T C alpha) / (2 pi),
       C = L^-1 Sigma' L^-T  (Sigma = L L^T),

   and the MII rate is their sum nu; an MII in an exposure T has, for events that come
   as a Poisson stream, P(>= 1) = 1 - exp(-nu T).
3. **Uncertainty from the window length.** The variance sigma_g^2 of the dominant
   margin's process y = n . l (n the design point's normal) is estimated from a window of
   T_w seconds: var(sigma_g^2 estimate) = (1/T_w) int G_y(f)^2 df (G_y = n^T G n,
   one-sided), i.e. the estimate behaves as sigma_g^2 chi^2_nu / nu with
   nu = 2 T_w (int G_y df)^2 / int G_y^2 df degrees of freedom (twice the statistical
   bandwidth-time product). A variance wrong by the factor c = estimate/true moves every
   beta to beta sqrt(c) (nu0 is a ratio of standard deviations: unchanged), so the rate's
   and the probability's interval come from the chi^2 quantiles of c.
4. **Predictive values.** The rate and P reported are averaged over that law of c (the
   window's statistics are an estimate: taking them as the truth makes the forecasts too
   sharp -- too high when a window happened to be rough, too low when calm); the
   values at c = 1 are kept as ``rate_point_per_hour`` and ``probability_point``. This
   average is the Bayesian predictive under a prior flat in log-variance: the forecasts
   are calibrated over conditions spread in log Hs, which is how
   ``advisor.validation.climate_calibration`` tests them (docs/advisor.md#4-validation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import signal, stats

from restraintopt.advisor.surface import DesignPoint, EnvelopeSurface

__all__ = [
    "Forecast",
    "WindowStatistics",
    "forecast",
    "probability_of_mii",
    "window_statistics",
]

F_MAX_HZ = 0.5
"""Upper limit of the spectral integrals, Hz."""

N_QUANTILES = 201
"""Quantiles of the variance factor c used for intervals and the light's confidence."""


@dataclass(frozen=True, eq=False)
class WindowStatistics:
    """Welch estimates over one window of load factors.

    Attributes:
        duration_s: window length, s; n: samples; fs: sample rate, Hz.
        mean: mean (Nx, Ny, Nz).
        covariance, rate_covariance: m0 and m2 matrices (3 x 3).
        frequency_hz, spectrum: the one-sided cross-spectral matrix [nf, 3, 3] (1/Hz).
        variance: the window's own sample variances (the check of Parseval).
    """

    duration_s: float
    n: int
    fs: float
    mean: np.ndarray
    covariance: np.ndarray
    rate_covariance: np.ndarray
    frequency_hz: np.ndarray
    spectrum: np.ndarray
    variance: np.ndarray

    def dof(self, n_load: np.ndarray) -> float:
        """chi^2 degrees of freedom of the variance of y = n . l (module docstring, 3)."""
        g = np.real(np.einsum("i,fij,j->f", n_load, self.spectrum, n_load))
        keep = self.frequency_hz <= F_MAX_HZ
        g, f = g[keep], self.frequency_hz[keep]
        m0 = np.trapezoid(g, f)
        m00 = np.trapezoid(g * g, f)
        return float(2.0 * self.duration_s * m0 * m0 / m00) if m00 > 0 else math.nan


def window_statistics(
    load: np.ndarray, fs: float, *, segment_s: float = 102.4, f_max: float = F_MAX_HZ
) -> WindowStatistics:
    """Welch cross spectra of the load factors [n, 3] sampled at ``fs`` Hz."""
    x = np.asarray(load, float)
    n = x.shape[0]
    nper = int(min(max(16, round(segment_s * fs)), n))
    f, _ = signal.welch(x[:, 0], fs=fs, nperseg=nper)
    g = np.empty((f.size, 3, 3), complex)
    for i in range(3):
        for j in range(i, 3):
            _, gij = signal.csd(x[:, i], x[:, j], fs=fs, nperseg=nper, detrend="constant")
            g[:, i, j] = gij
            g[:, j, i] = np.conj(gij)
    keep = f <= f_max
    re = np.real(g[keep])
    fk = f[keep]
    cov = np.trapezoid(re, fk, axis=0)
    rate = np.trapezoid(re * ((2 * np.pi * fk) ** 2)[:, None, None], fk, axis=0)
    return WindowStatistics(
        duration_s=n / fs,
        n=n,
        fs=float(fs),
        mean=x.mean(axis=0),
        covariance=0.5 * (cov + cov.T),
        rate_covariance=0.5 * (rate + rate.T),
        frequency_hz=f,
        spectrum=g,
        variance=x.var(axis=0),
    )


def probability_of_mii(rate_per_s: float | np.ndarray, exposure_s: float):
    """P(>= 1 MII in the exposure) for Poisson events at ``rate_per_s``."""
    return -np.expm1(-np.asarray(rate_per_s, float) * exposure_s)


@dataclass(frozen=True, eq=False)
class CriterionForecast:
    """The forecast of one envelope criterion."""

    criterion: str
    design_points: list[DesignPoint]
    nu0_hz: np.ndarray  # per design point
    rate_per_hour: float
    rate_interval_per_hour: tuple[float, float]
    probability: float
    probability_interval: tuple[float, float]
    dof: float
    c_quantiles: np.ndarray  # quantiles of the variance factor c
    unknown_facets: int
    rate_point_per_hour: float = math.nan  # at the window's own statistics (c = 1)
    probability_point: float = math.nan

    @property
    def beta(self) -> float:
        return self.design_points[0].beta if self.design_points else math.inf

    def rate_at(self, c: np.ndarray) -> np.ndarray:
        """The rate per hour if the window's variance is c times the true one."""
        c = np.asarray(c, float)[..., None]
        beta = np.array([dp.beta for dp in self.design_points])
        if beta.size == 0:
            return np.zeros(c.shape[:-1])
        return 3600.0 * np.sum(self.nu0_hz * np.exp(-0.5 * beta * beta * c), axis=-1)


@dataclass(frozen=True, eq=False)
class Forecast:
    """The "next" forecast from one window (every criterion of the surface).

    ``status``: "ok", or why there is no forecast ("window filling", "no design point"
    is still "ok" with rate 0). ``level``: the two-sided probability of the intervals.
    """

    t: float
    exposure_s: float
    window: WindowStatistics | None
    criteria: dict[str, CriterionForecast] = field(default_factory=dict)
    status: str = "ok"
    level: float = 0.9
    window_kind: str = "long"

    def main(self, criterion: str = "combined") -> CriterionForecast | None:
        if criterion in self.criteria:
            return self.criteria[criterion]
        return next(iter(self.criteria.values()), None)


def criterion_forecast(
    surface: EnvelopeSurface,
    criterion: str,
    stats_: WindowStatistics,
    exposure_s: float,
    *,
    level: float = 0.9,
) -> CriterionForecast:
    """Design points, rate, P(>= 1 MII) and their intervals for one criterion."""
    cov = stats_.covariance
    dps = surface.design_points(criterion, stats_.mean, cov)
    chol = np.linalg.cholesky(cov)
    linv = np.linalg.inv(chol)
    c_rate = linv @ stats_.rate_covariance @ linv.T
    nu0 = np.array(
        [math.sqrt(max(float(dp.u @ c_rate @ dp.u), 0.0)) / dp.beta / (2 * math.pi) for dp in dps]
    )
    dof = stats_.dof(dps[0].normal) if dps else math.nan
    q = (np.arange(N_QUANTILES) + 0.5) / N_QUANTILES
    cq = stats.chi2.ppf(q, dof) / dof if np.isfinite(dof) else np.ones(N_QUANTILES)
    fc = CriterionForecast(
        criterion,
        dps,
        nu0,
        0.0,
        (0.0, 0.0),
        0.0,
        (0.0, 0.0),
        dof,
        cq,
        surface.unknown_facets(criterion),
    )
    rate = float(fc.rate_at(1.0))
    lo_c, hi_c = (
        (stats.chi2.ppf([(1 + level) / 2, (1 - level) / 2], dof) / dof)
        if np.isfinite(dof)
        else (1.0, 1.0)
    )
    # a larger c (variance overestimated) means a smaller true rate
    r_lo, r_hi = float(fc.rate_at(lo_c)), float(fc.rate_at(hi_c))
    p_point = float(probability_of_mii(rate / 3600.0, exposure_s))
    # the predictive values: averaged over the chi^2 law of c (module docstring, 4)
    rates_c = fc.rate_at(cq)
    p = float(np.mean(probability_of_mii(rates_c / 3600.0, exposure_s)))
    p_lo = float(probability_of_mii(r_lo / 3600.0, exposure_s))
    p_hi = float(probability_of_mii(r_hi / 3600.0, exposure_s))
    return CriterionForecast(
        criterion,
        dps,
        nu0,
        float(np.mean(rates_c)),
        (r_lo, r_hi),
        p,
        (p_lo, p_hi),
        dof,
        cq,
        fc.unknown_facets,
        rate,
        p_point,
    )


def forecast(
    surface: EnvelopeSurface,
    load: np.ndarray,
    fs: float,
    exposure_s: float,
    *,
    t: float = math.nan,
    level: float = 0.9,
    window_kind: str = "long",
    segment_s: float = 102.4,
) -> Forecast:
    """The forecast of every criterion of ``surface`` from a window of load factors."""
    st = window_statistics(load, fs, segment_s=segment_s)
    crits = {
        c: criterion_forecast(surface, c, st, exposure_s, level=level) for c in surface.criteria
    }
    return Forecast(t, exposure_s, st, crits, "ok", level, window_kind)
