"""The results step: parameters → one bundle of core results per update.

This is the only UI module that calls the core's computing functions. The views
(:mod:`.figures`, :mod:`.paper`, :mod:`.design`, :mod:`.equations`, :mod:`.readouts`,
:mod:`.export`) are pure functions of what it returns. It also decides *where* the core
is evaluated (the b/a and ζ sweeps, the frequency axis, the time grids); how the
results are drawn is the views' business.

A :class:`Bundle` computes each part (live, paper, design, equations) on first use and
keeps it, so one callback or one export runs each core computation once.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from functools import cached_property
from types import MappingProxyType

import numpy as np

from .. import (
    ComfortMetrics,
    HalfSineResponse,
    LQResult,
    RegulatorResult,
    ResponseMetrics,
    Suspension,
    acceleration_response,
    closed_loop,
    comfort_metrics,
    critical_ba,
    gain_response,
    half_sine_force,
    half_sine_response,
    half_sine_spectrum,
    lq_regulate,
    regulate,
    regulate_zeta,
    response_grid,
    response_metrics,
    wk_response,
)
from ..errors import check_scalar
from .memo import Memo, freeze
from .urlstate import DESIGN_DEFAULTS, PRESETS

__all__ = ["FREQS", "KAPPA_POINTS", "SWEEP_BA", "WAVE_SAMPLES", "ZETA_SWEEP", "Bundle",
           "DesignResults", "DesignSettings", "EquationResults", "LiveResults",
           "PaperResults", "Params", "WaveCase", "kappa1_range"]

#: b/a sweep of the locus and κ plots [kg²]: the slider's range.
SWEEP_BA = np.logspace(0.0, 10.0, 400)
#: ζ sweep of Fig. 3-7: the slider's range [-].
ZETA_SWEEP = np.linspace(0.0, 2.0, 401)
#: Points on the κ₁ axis of Fig. 3-4.
KAPPA_POINTS = 301
#: Samples per waveform of Figs. 4-2…4-7: six cases per update, so half the live plot's
#: 2001; response_grid still clusters samples after the force's kinks where needed.
WAVE_SAMPLES = 1001
#: Frequencies of the Design tab's response plot [Hz]: below the slowest to past the
#: fastest slider f_n.
FREQS = np.logspace(-1.0, 2.0, 400)
#: Samples of the Design tab's waveforms (one uniform grid for the three loops).
DESIGN_SAMPLES = 2001


@dataclass(frozen=True)
class Params:
    """The dashboard's parameters, checked by the core's rules on construction.

    Raises
    ------
    ParameterError
        If a value is outside what the core accepts (the sliders' ranges are
        :mod:`.urlstate`'s business).
    """

    zeta: float    #: passive damping ratio ζ [-]
    m: float       #: sprung mass [kg]
    f_n: float     #: natural frequency [Hz]
    ba: float      #: weight ratio b/a; 0 = regulator off [kg²]
    f_in: float    #: input frequency, τ = 1/(2 f_in) [Hz]
    Z: float       #: force amplitude [N]

    def __post_init__(self):
        # the core's own checks, once: a Params is always a state the core accepts
        check_scalar(self.ba, "ba", "kg²", lower=0)
        check_scalar(self.f_in, "f_in", "Hz", lower=0, strict=True)
        check_scalar(self.Z, "Z", "N")
        _ = self.suspension

    @classmethod
    def of(cls, values: Params | Mapping) -> Params:
        """From a mapping with the six names (as :func:`.urlstate.parse_query` gives)."""
        if isinstance(values, cls):
            return values
        return cls(**{f.name: float(values[f.name]) for f in fields(cls)})

    def as_dict(self) -> dict[str, float]:
        """The six values by name (for the link and the stores)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    @cached_property
    def suspension(self) -> Suspension:
        """The passive system (m, f_n, ζ)."""
        return Suspension(self.m, self.f_n, self.zeta)


@dataclass(frozen=True)
class DesignSettings:
    """The Design tab's own controls (see :data:`.urlstate.DESIGN_DEFAULTS`)."""

    form: str = DESIGN_DEFAULTS["form"]        #: cost formulation: paper, true or stroke
    sigma: float = DESIGN_DEFAULTS["sigma"]    #: stroke weight σ [-]
    zeta_min: float = DESIGN_DEFAULTS["zeta_min"]   #: required damping ratio [-]
    t_s: float = DESIGN_DEFAULTS["t_s"]        #: required settling time [s]
    wk: bool = DESIGN_DEFAULTS["wk"]           #: show the ISO 2631-1 Wk weighting

    @classmethod
    def of(cls, values: DesignSettings | Mapping | None) -> DesignSettings:
        """From a mapping with the five names (as :func:`.urlstate.check_design` gives)."""
        if values is None:
            return cls()
        if isinstance(values, cls):
            return values
        return cls(**{f.name: values[f.name] for f in fields(cls) if f.name in values})


# -- the live tab ---------------------------------------------------------------------------

@dataclass(frozen=True)
class LiveResults:
    """Everything the live tab (and the readouts) show for one state."""

    params: Params
    suspension: Suspension
    sweep: RegulatorResult       #: over SWEEP_BA
    reg: RegulatorResult         #: at the current b/a
    passive: RegulatorResult     #: b/a = 0
    critical_ba: float           #: (3·7) [kg²]
    critical_pole: float | None  #: |λ| of the double pole at the critical b/a, when on the
    #: locus (0 < b/a_c ≤ the sweep's end) [rad/s]
    controlled: HalfSineResponse
    uncontrolled: HalfSineResponse
    m_controlled: ResponseMetrics
    m_uncontrolled: ResponseMetrics
    force_t: np.ndarray          #: the force trace's times: 101 over the pulse, the end [s]
    force: np.ndarray            #: the half-sine force there (4·1) [N]
    #: tail step (4, 2, 1) → (the drawn samples of the grid, the passive waveform's drawn
    #: error there): the passive part's, shared by every b/a of it (figures.display_tail)
    display_tails: Mapping = field(compare=False, repr=False,
                                   default_factory=lambda: MappingProxyType({}))


@dataclass(frozen=True)
class _Passive:
    """What the live tab shows that b/a does not change (a b/a step reuses it)."""

    sweep: RegulatorResult
    t: np.ndarray
    uncontrolled: HalfSineResponse
    critical_ba: float
    critical_pole: float | None
    force_t: np.ndarray
    force: np.ndarray
    m_unit: ResponseMetrics      #: the passive response's metrics, J at b/a = 1 kg²
    display_tails: Mapping       #: see LiveResults.display_tails


def display_index(t: np.ndarray, tau: float, step: int = 1) -> np.ndarray:
    """Samples drawn: all of the pulse and its aftermath (t <= 2τ, where the grid clusters)
    and every ``step``-th of the uniform tail, with the last sample."""
    head = int(np.searchsorted(t, 2.0 * tau, side="right"))
    tail = np.arange(head, t.size, step)
    if tail.size and tail[-1] != t.size - 1:
        tail = np.append(tail, t.size - 1)
    return np.concatenate([np.arange(head), tail])


def drawn_error(t: np.ndarray, y: np.ndarray, idx: np.ndarray) -> float:
    peak = float(np.max(np.abs(y)))
    if peak == 0:
        return 0.0
    return float(np.max(np.abs(np.interp(t, t[idx], y[idx]) - y))) / peak


#: The live plots' tail steps (figures.display_step picks one of them).
TAIL_STEPS = (4, 2, 1)


def _display_tails(t: np.ndarray, unc: HalfSineResponse) -> Mapping:
    """Each tail step's drawn samples of ``t`` (figures.display_index) and the passive
    waveform's drawn error there, read-only."""
    tails = {}
    for step in TAIL_STEPS:
        idx = display_index(t, unc.tau, step)
        idx.flags.writeable = False
        tails[step] = (idx, drawn_error(t, unc.acceleration, idx))
    return MappingProxyType(tails)


def _compute_passive(s: Suspension, f_in: float, Z: float) -> _Passive:
    """The b/a sweep, the time grid, the passive response (4·1)–(4·4), the critical b/a
    (3·7) and the drawn samples of one passive system and pulse: what a b/a step reuses."""
    sweep = regulate(s, SWEEP_BA)
    t = response_grid(sweep, f_in)
    unc = half_sine_response(s, 0.0, f_in, Z, t)
    crit = critical_ba(s)
    on_locus = math.isfinite(crit) and 0 < crit <= SWEEP_BA[-1]
    tau, T = unc.tau, float(t[-1])
    tf = np.concatenate([np.linspace(0.0, min(tau, T), 101), [T]])
    force = half_sine_force(tf, f_in, Z)
    freeze(t, tf, force, unc.t, unc.force, unc.control, unc.displacement, unc.velocity,
            unc.acceleration)
    return _Passive(sweep, t, unc, crit,
                    float(regulate(s, crit).omega_q) if on_locus else None, tf, force,
                    response_metrics(unc, ba=1.0), _display_tails(t, unc))


#: The passive parts of the live results (:func:`_compute_passive`), per worker process.
PASSIVE: Memo[_Passive] = Memo(_compute_passive, maxsize=64)


def _passive_metrics(base: _Passive, ba: float) -> ResponseMetrics:
    """The passive response's metrics with J priced at ``ba`` [kg²] (2·4): with u = 0,
    J = ∫ b·y₂² dt = (b/a)·a·∫ y₂² dt is linear in b/a (a = 1), the rest does not depend
    on it."""
    return replace(base.m_unit, cost=ba * base.m_unit.cost)


def _live(p: Params) -> LiveResults:
    s = p.suspension
    base = PASSIVE.get(s, p.f_in, p.Z)
    ctrl = half_sine_response(s, p.ba, p.f_in, p.Z, base.t)
    unc = base.uncontrolled
    return LiveResults(
        params=p, suspension=s, sweep=base.sweep, reg=ctrl.regulator, passive=unc.regulator,
        critical_ba=base.critical_ba, critical_pole=base.critical_pole,
        controlled=ctrl, uncontrolled=unc,
        m_controlled=response_metrics(ctrl), m_uncontrolled=_passive_metrics(base, p.ba),
        force_t=base.force_t, force=base.force, display_tails=base.display_tails)


# -- the paper's figures --------------------------------------------------------------------

@dataclass(frozen=True)
class WaveCase:
    """One case of Table 4-1 (Figs. 4-2…4-7) with the current m, f_n, ζ and Z."""

    ba: float                    #: [kg²]
    f_in: float                  #: [Hz]
    t: np.ndarray                #: one grid that resolves both responses [s]
    controlled: HalfSineResponse
    uncontrolled: HalfSineResponse
    m_controlled: ResponseMetrics
    m_uncontrolled: ResponseMetrics


def kappa1_range(zeta: float, kappa1_now: float) -> float:
    """End of the κ₁ axis of Fig. 3-4 [-].

    10 + 4c with c = 1/(4ζ²), where the branch has come within ~10 % of c to its
    asymptote (κ₂ − κ₁ − c ≈ −c(2 + c)/(2(κ₁ + 1 + c))), and the current point.
    """
    end = 10.0 + 1.0 / (zeta * zeta) if zeta > 0 else 10.0
    return max(end, 1.2 * kappa1_now)


@dataclass(frozen=True)
class PaperResults:
    """The core results behind all the paper's figures for one parameter set."""

    params: Params
    s: Suspension
    reg: RegulatorResult         #: at the current b/a
    passive: RegulatorResult     #: b/a = 0
    crit: float                  #: critical b/a (3·7) [kg²]
    grid: np.ndarray             #: SWEEP_BA and the critical b/a if inside it [kg²]
    sweep: RegulatorResult       #: over grid
    kappa_axis: np.ndarray       #: κ₁ axis of Fig. 3-4 [-]
    kappa_sweep: RegulatorResult  #: at b/a = κ₁(κ₁ + 2)m² (3·3) over kappa_axis
    undamped: RegulatorResult    #: ζ = 0 over SWEEP_BA (Fig. 3-6, (3·12))
    undamped_now: RegulatorResult  #: ζ = 0 at the current b/a
    zeta_sweep: object           #: ZetaSweep over ZETA_SWEEP at the current b/a (Fig. 3-7)
    cases: dict[str, WaveCase]   #: Figs. 4-2…4-7 by key ("4-2", …)


def _wave_case(s: Suspension, pair: RegulatorResult, f_in: float, Z: float,
               passive: dict) -> WaveCase:
    """``pair``: the regulator at b/a = 0 and the case's b/a (the grid covers both);
    ``passive``: the passive responses and metrics so far, by f_in and grid (cases
    often share them)."""
    ba = float(pair.ba[1])
    t = response_grid(pair, f_in, WAVE_SAMPLES)
    key = (f_in, t.tobytes())
    if key not in passive:
        unc = half_sine_response(s, 0.0, f_in, Z, t)
        passive[key] = unc, response_metrics(unc)
    unc, m_unc = passive[key]
    if ba == 0:                       # Fig. 4-5: the regulator off is the passive system
        return WaveCase(ba, f_in, t, unc, unc, m_unc, m_unc)
    ctrl = half_sine_response(s, ba, f_in, Z, t)
    return WaveCase(ba, f_in, t, ctrl, unc, response_metrics(ctrl), m_unc)


def _compute_paper(p: Params) -> PaperResults:
    res = _paper(p)
    freeze(res)
    return res


def _paper(p: Params) -> PaperResults:
    s = p.suspension
    crit = critical_ba(s)
    grid = SWEEP_BA
    if SWEEP_BA[0] < crit < SWEEP_BA[-1]:     # the locus then reaches its double pole exactly
        grid = np.insert(SWEEP_BA, np.searchsorted(SWEEP_BA, crit), crit)
    reg = regulate(s, p.ba)
    axis = np.linspace(0.0, kappa1_range(s.zeta, float(reg.kappa1)), KAPPA_POINTS)
    undamped = Suspension(s.m, s.f_n, 0.0)
    pairs = {ba: regulate(s, np.array([0.0, ba]))       # 4-2…4-4 share b/a = 10⁵
             for ba in dict.fromkeys(case["ba"] for case in PRESETS.values())}
    passive = {}
    cases = MappingProxyType({
        name.removeprefix("Fig. "): _wave_case(s, pairs[case["ba"]], case["f_in"], p.Z, passive)
        for name, case in PRESETS.items()})
    return PaperResults(
        params=p, s=s, reg=reg, passive=regulate(s, 0.0), crit=crit, grid=grid,
        sweep=regulate(s, grid), kappa_axis=axis,
        kappa_sweep=regulate(s, axis * (axis + 2.0) * s.m * s.m),
        undamped=regulate(undamped, SWEEP_BA), undamped_now=regulate(undamped, p.ba),
        zeta_sweep=regulate_zeta(s.m, s.f_n, ZETA_SWEEP, p.ba), cases=cases)


#: The paper's core results (:func:`_paper`), per worker process: the paper tab asks for
#: each figure in a callback of its own, all at once, and they share one computation.
PAPERS: Memo[PaperResults] = Memo(_compute_paper, maxsize=4, once=True)


# -- the Design tab -------------------------------------------------------------------------

@dataclass(frozen=True)
class DesignResults:
    """The Design tab's core results: the chosen cost formulation against the paper's
    regulator and the passive system, on one time grid and one frequency axis."""

    params: Params
    settings: DesignSettings
    s: Suspension
    sweep: LQResult              #: the chosen formulation over SWEEP_BA
    paper_sweep: RegulatorResult  #: the paper's regulator over SWEEP_BA
    chosen: LQResult             #: the chosen formulation at the current b/a
    paper: RegulatorResult       #: the paper's regulator at the current b/a
    passive: RegulatorResult     #: b/a = 0
    t: np.ndarray                #: the waveforms' time grid [s]
    responses: tuple[HalfSineResponse, HalfSineResponse, HalfSineResponse]
    #: chosen, paper, passive
    comfort: tuple[ComfortMetrics, ComfortMetrics, ComfortMetrics]   #: the same order
    metrics: tuple[ResponseMetrics, ResponseMetrics, ResponseMetrics]  #: the same order
    h_passive: np.ndarray        #: |ẋ₂/f| over FREQS, passive [1/kg]
    h_paper: np.ndarray          #: the same with the paper's gains [1/kg]
    h_chosen: np.ndarray         #: the same with the chosen gains [1/kg]
    spectrum: np.ndarray         #: |F(f)| of the half-sine pulse over FREQS [N·s]
    wk: np.ndarray               #: |Wk(f)| of ISO 2631-1 over FREQS [-]


def _design(p: Params, d: DesignSettings) -> DesignResults:
    s, ba, f_in, Z = p.suspension, p.ba, p.f_in, p.Z
    sigma = d.sigma if d.form == "stroke" else 0.0
    sweep = lq_regulate(s, SWEEP_BA, form=d.form, stroke=sigma)
    now = lq_regulate(s, ba, form=d.form, stroke=sigma)
    paper, passive = regulate(s, ba), regulate(s, 0.0)
    k1, k2 = float(now.k1), float(now.k2)
    # one uniform grid long enough for the slowest of the three loops (default_duration
    # of the paper's and the passive loop, and the chosen loop's window)
    tau = 0.5 / f_in
    tail = closed_loop(s, k1, k2).decay_window if ba > 0 else 0.0
    T = max(tau + passive.loop.decay_window, tau + paper.loop.decay_window, tau + tail)
    t = np.linspace(0.0, T, DESIGN_SAMPLES)
    responses = (gain_response(s, k1, k2, f_in, Z, t), half_sine_response(s, ba, f_in, Z, t),
                 half_sine_response(s, 0.0, f_in, Z, t))
    return DesignResults(
        params=p, settings=d, s=s, sweep=sweep, paper_sweep=regulate(s, SWEEP_BA),
        chosen=now, paper=paper, passive=passive, t=t, responses=responses,
        comfort=tuple(comfort_metrics(t, r.acceleration) for r in responses),
        metrics=tuple(response_metrics(r, ba=ba) for r in responses),
        h_passive=np.abs(acceleration_response(s, FREQS)),
        h_paper=np.abs(acceleration_response(s, FREQS, float(paper.k1), float(paper.k2))),
        h_chosen=np.abs(acceleration_response(s, FREQS, k1, k2)),
        spectrum=np.abs(half_sine_spectrum(FREQS, f_in, Z)),
        wk=np.abs(wk_response(FREQS)))


# -- the Equations tab ----------------------------------------------------------------------

@dataclass(frozen=True)
class EquationResults:
    """The core results the Equations tab substitutes into (2·6)–(4·4)."""

    params: Params
    s: Suspension
    reg: RegulatorResult         #: at the current b/a
    undamped: RegulatorResult    #: ζ = 0 at the current b/a, for (3·12)–(3·13)
    crit: float                  #: critical b/a (3·7) [kg²]
    at_critical: RegulatorResult | None  #: at the critical b/a when 0 < b/a_c < ∞


def _equations(p: Params) -> EquationResults:
    s = p.suspension
    crit = critical_ba(s)
    return EquationResults(
        params=p, s=s, reg=regulate(s, p.ba),
        undamped=regulate(Suspension(m=s.m, f_n=s.f_n, zeta=0.0), p.ba), crit=crit,
        at_critical=regulate(s, crit) if 0 < crit < math.inf else None)


# -- the bundle -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Bundle:
    """The core results of one state, each part computed on first use, then kept."""

    params: Params
    settings: DesignSettings = DesignSettings()

    @classmethod
    def of(cls, params: Params | Mapping, settings: DesignSettings | Mapping | None = None
           ) -> Bundle:
        """A bundle for validated parameters (a :class:`Params` or a mapping of them)."""
        return cls(Params.of(params), DesignSettings.of(settings))

    @cached_property
    def live(self) -> LiveResults:
        """The live tab: sweep, responses and metrics (4·1)–(4·4), (3·6)–(3·10)."""
        return _live(self.params)

    @cached_property
    def paper(self) -> PaperResults:
        """The paper's figures (:data:`PAPERS`: once per worker process and state)."""
        return PAPERS.get(self.params)

    @cached_property
    def design(self) -> DesignResults:
        """The Design tab, for :attr:`settings`."""
        return _design(self.params, self.settings)

    @cached_property
    def equations(self) -> EquationResults:
        """The Equations tab."""
        return _equations(self.params)
