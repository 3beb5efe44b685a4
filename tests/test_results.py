"""The results step: the only UI module that calls the core, and each computation once.

The calls are counted around the live steps of a page (and a tab, an export) by wrapping
every core function the results step imports: no computation runs twice with the same
arguments, and each runs exactly as often as the bundle's parts need.
"""

from __future__ import annotations

import ast
import collections
import dataclasses
import hashlib
import inspect
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import orjson
import pytest

import suspdash as sd
from suspdash.ui import callbacks, ids, results
from suspdash.ui.export import export_file
from suspdash.ui.family import FAMILIES
from suspdash.ui.results import Bundle, Params
from suspdash.ui.urlstate import defaults, encode_query

UI = Path(results.__file__).parent
#: The core's computing functions: every public function of the package.
COMPUTING = {name for name in sd.__all__ if inspect.isfunction(getattr(sd, name))}
#: Core calls per part of a bundle. The paper: six regulators and the six cases of
#: Table 4-1, each with a grid (over a regulator pair per distinct b/a: 10⁵ serves
#: three) and the regulated response (but 4-5, where b/a = 0); the passive response
#: once per f_in and grid (at the defaults 4-5…4-7 share one: four in all).
LIVE = {"regulate": 2, "response_grid": 1, "half_sine_response": 2, "response_metrics": 2,
        "critical_ba": 1, "half_sine_force": 1}
PAPER = {"regulate": 6 + 4, "critical_ba": 1, "regulate_zeta": 1, "response_grid": 6,
         "half_sine_response": 9, "response_metrics": 9}
EQUATIONS = {"regulate": 3, "critical_ba": 1}
#: The Design tab at b/a > 0: the chosen cost over the sweep and at b/a, the paper's
#: regulator (sweep, b/a) and the passive one, the chosen loop's decay window, three
#: responses with their comfort and metrics, three frequency responses, the pulse's
#: spectrum and Wk.
DESIGN = {"lq_regulate": 2, "regulate": 3, "closed_loop": 1, "gain_response": 1,
          "half_sine_response": 2, "comfort_metrics": 3, "response_metrics": 3,
          "acceleration_response": 3, "half_sine_spectrum": 1, "wk_response": 1}


def _key(value):
    if isinstance(value, np.ndarray):
        return ("array", value.shape, hashlib.sha1(np.ascontiguousarray(value)).hexdigest())
    if isinstance(value, (list, tuple)):
        return tuple(_key(v) for v in value)
    return repr(value)


class Seen(collections.defaultdict):
    """Core calls by function name → [args]; those of the b/a family's requests apart
    (:attr:`family`), while :attr:`in_family` says a family is computed."""

    def __init__(self) -> None:
        super().__init__(list)
        self.family: dict = collections.defaultdict(list)
        self.in_family = False


@pytest.fixture
def calls(monkeypatch):
    """Every call of a core function made through the results step: name → [args]."""
    seen = Seen()
    results.PASSIVE.clear()     # a memo filled by an earlier test would hide calls
    results.PAPERS.clear()
    FAMILIES.clear()
    for name in COMPUTING & set(vars(results)):
        real = getattr(results, name)

        def counted(*args, _real=real, _name=name, **kw):
            (seen.family if seen.in_family else seen)[_name].append(
                _key((args, sorted(kw.items()))))
            return _real(*args, **kw)

        monkeypatch.setattr(results, name, counted)
    return seen


def _counts(seen) -> dict:
    return {name: len(args) for name, args in seen.items()}


def _no_repeats(seen) -> None:
    for name, args in seen.items():
        dup = [a for a, n in collections.Counter(args).items() if n > 1]
        assert not dup, f"{name} ran {len(dup)} time(s) more than once with the same arguments"


def _plus(*parts: dict) -> dict:
    out = collections.Counter()
    for p in parts:
        out.update(p)
    return dict(out)


def open_page(calls):
    """A page opened at the default link, its callbacks through Dash's dispatch; the core
    calls of each request apart (a request starts afresh in ``calls``, the b/a family's
    are kept under "family")."""
    from app import create_app
    from suspdash.ui.serving import Settings
    from tests.dash_page import DashPage

    def before(output: str) -> None:
        calls.in_family = output.startswith("family-store.")
    return DashPage(create_app(Settings()).server.test_client(), encode_query(defaults()),
                    before_request=before)


def test_a_live_step_computes_nothing_twice(calls):
    """The first render and each step through the page: no core call is repeated within
    a step; a b/a step computes the regulated loop and its metrics only (the passive part
    is the first render's), a ζ step the whole live part again."""
    p = open_page(calls)
    assert p["graph-locus.figure"]["data"]
    assert set(calls) == set(LIVE)
    _no_repeats(calls)
    # then, the page at rest, the b/a family: one regulated response per position,
    # nothing twice
    p.idle()
    _no_repeats(calls.family)
    assert len(calls.family["half_sine_response"]) == 101
    first = {name: set(args) for name, args in calls.items()}
    calls.clear()
    p.set("slider-ba", value=6.0)
    assert p["link-store.data"].endswith("ba=1e6&fin=2&Z=29.42")
    _no_repeats(calls)
    assert set(calls) == {"half_sine_response", "response_metrics"}
    assert not [name for name, args in calls.items() if set(args) & first.get(name, set())]
    calls.clear()                      # a ζ step changes the passive system: all again
    p.set("slider-zeta", value=0.31)
    assert set(calls) == set(LIVE)
    _no_repeats(calls)


def test_the_memoised_passive_part_is_what_a_fresh_computation_gives():
    """A b/a step reuses the passive part: it must equal the core's own results for the
    step's parameters, bit for bit, and be read-only (it is shared between calls)."""
    results.PASSIVE.clear()
    first = Bundle.of(dict(defaults(), ba=1e5)).live
    step = Bundle.of(dict(defaults(), ba=3.16228e5)).live
    assert step.sweep is first.sweep and step.uncontrolled is first.uncontrolled
    s = sd.Suspension(300.0, 1.0, 0.3)
    sweep = sd.regulate(s, results.SWEEP_BA)
    t = sd.response_grid(sweep, 2.0)
    np.testing.assert_array_equal(step.controlled.t, t)
    for name in ("acceleration", "displacement", "velocity", "force"):
        np.testing.assert_array_equal(getattr(step.uncontrolled, name),
                                      getattr(sd.half_sine_response(s, 0.0, 2.0, 29.42, t), name))
        np.testing.assert_array_equal(
            getattr(step.controlled, name),
            getattr(sd.half_sine_response(s, 3.16228e5, 2.0, 29.42, t), name))
    np.testing.assert_array_equal(step.sweep.poles, sweep.poles)
    assert step.critical_ba == sd.critical_ba(s)
    fresh = sd.response_metrics(sd.half_sine_response(s, 0.0, 2.0, 29.42, t), ba=3.16228e5)
    # J of the passive response is priced at b/a = 1 and scaled: the same to rounding
    assert dataclasses.replace(step.m_uncontrolled, cost=fresh.cost) == fresh
    assert step.m_uncontrolled.cost == pytest.approx(fresh.cost, rel=1e-14, abs=0)
    for ba in (0.0, 1.0, 7.3, 1e10):
        m = Bundle.of(dict(defaults(), ba=ba)).live.m_uncontrolled
        assert m.cost == pytest.approx(sd.response_metrics(step.uncontrolled, ba=ba).cost,
                                       rel=1e-14, abs=0)
    with pytest.raises(ValueError, match="read-only"):
        step.uncontrolled.acceleration[0] = 1.0


@pytest.mark.parametrize("p", [defaults(), dict(defaults(), zeta=0.05, f_n=5.0, f_in=0.25),
                               dict(defaults(), m=2000.0, f_in=10.0), dict(defaults(), ba=0.0)])
def test_the_drawn_tail_is_memoised_with_the_passive_part(p):
    """The drawn tails computed with the passive part (shared by every b/a of it) are
    what the drawing functions give computed afresh, read-only, and so the same
    decimation step."""
    from suspdash.ui import figures

    results.PASSIVE.clear()
    for ba in (p["ba"], 3.16228e5, 1e9, 0.0):
        res = Bundle.of(dict(p, ba=ba)).live
        t, tau = res.controlled.t, res.controlled.tau
        for step in (4, 2, 1):
            idx, passive_error = figures.display_tail(res, step)
            np.testing.assert_array_equal(idx, figures.display_index(t, tau, step))
            assert passive_error == figures.drawn_error(t, res.uncontrolled.acceleration, idx)
            assert not idx.flags.writeable
        fresh = next((step for step in (4, 2) if all(
            figures.drawn_error(t, r.acceleration, figures.display_index(t, tau, step))
            <= figures.DISPLAY_TOL for r in (res.controlled, res.uncontrolled))), 1)
        assert figures.display_step(res) == fresh
    assert res.display_tails is Bundle.of(dict(p, ba=7.0)).live.display_tails
    assert len(results.PASSIVE) == 1


def test_each_tab_runs_its_part_once(calls):
    store = {"params": defaults(), "lang": "en"}
    callbacks.paper_outputs(store)
    assert _counts(calls) == PAPER
    _no_repeats(calls)
    calls.clear()
    callbacks.equations_output(store)
    assert _counts(calls) == EQUATIONS
    _no_repeats(calls)


def test_the_paper_tabs_figures_asked_at_once_run_its_part_once(calls):
    """The paper tab asks for each figure in a callback of its own, all at once (as the
    browser does, each callback on a thread of its own): the core's paper part runs once
    for them all, each figure is the one a single call for every figure builds, and the
    results they share are read-only."""
    store = {"params": dict(defaults(), zeta=0.41), "lang": "ja"}
    with ThreadPoolExecutor(len(callbacks.PAPER_GROUPS)) as pool:
        parts = list(pool.map(lambda keys: callbacks.paper_outputs(store, keys),
                              callbacks.PAPER_GROUPS))
    assert _counts(calls) == PAPER
    _no_repeats(calls)
    each = {key: out for part in parts for key, out in part.items()}
    assert list(each) == list(ids.PAPER_KEYS)
    dump = lambda x: orjson.dumps(x, option=orjson.OPT_SERIALIZE_NUMPY)   # noqa: E731
    assert dump(each) == dump(callbacks.paper_outputs(store))
    core = Bundle.of(store["params"]).paper
    with pytest.raises(ValueError, match="read-only"):
        core.sweep.kappa1[0] = 0.0
    with pytest.raises(ValueError, match="read-only"):
        core.cases["4-2"].controlled.acceleration[0] = 0.0
    with pytest.raises(TypeError):
        core.cases["4-2"] = None


@pytest.mark.parametrize(("kind", "parts"), [("csv", (LIVE, DESIGN, PAPER)),
                                             ("json", (LIVE, DESIGN, PAPER)),
                                             ("html", (LIVE, DESIGN, PAPER, EQUATIONS))])
def test_one_export_runs_the_core_once_per_result_it_needs(calls, kind, parts):
    name, content, _ = export_file(kind, Bundle.of(defaults()))
    assert content and name.endswith({"csv": ".zip", "json": ".json", "html": ".html"}[kind])
    assert _counts(calls) == _plus(*parts)


def test_the_design_part_runs_once_per_bundle(calls):
    b = Bundle.of(defaults(), {"form": "stroke", "sigma": 2.0})
    assert b.design is b.design
    assert calls["lq_regulate"] and len(calls["lq_regulate"]) == 2      # sweep, current b/a
    _no_repeats(calls)


def _core_imports(path: Path) -> set[str]:
    """Names a module imports from the core package (``from .. import x``,
    ``from ..regulator import x``, ``import suspdash``)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            from_core = (node.level == 2) or (node.level == 0 and mod.split(".")[0] ==
                                              "suspdash" and not mod.startswith("suspdash.ui"))
            if from_core:
                names |= {a.name for a in node.names}
        elif isinstance(node, ast.Import):
            names |= {a.name for a in node.names if a.name.split(".")[0] == "suspdash"
                      and not a.name.startswith("suspdash.ui")}
    return names


def test_only_the_results_step_imports_the_cores_computing_functions():
    core_modules = {p.stem for p in UI.parent.glob("*.py")}
    offenders = {}
    for path in sorted(UI.glob("*.py")):
        if path.name == "results.py":
            continue
        bad = _core_imports(path) & (COMPUTING | core_modules | {"suspdash"})
        if bad:
            offenders[path.name] = sorted(bad)
    assert not offenders, offenders
    assert _core_imports(UI / "results.py") & COMPUTING     # the check can see an import


def test_params_are_checked_by_the_cores_rules():
    p = Params.of(defaults())
    assert p.suspension == sd.Suspension(300.0, 1.0, 0.3)
    assert Params.of(p.as_dict()) == p
    for bad in ({"m": -250.0}, {"ba": -1.0}, {"f_in": 0.0}, {"Z": float("nan")},
                {"zeta": -0.1}):
        with pytest.raises(sd.ParameterError):
            Params.of({**defaults(), **bad})


def test_the_design_callback_and_its_text_alternatives_share_one_bundle(calls):
    """The Design tab's figures, readouts and text alternatives: one design part."""
    out = callbacks.design_outputs({"params": defaults(), "lang": "en"}, None, None, None,
                                   None, None, "?form=stroke&sigma=2")
    assert set(out["alt"]) == set(out["figures"])
    assert len(calls["lq_regulate"]) == 2                               # sweep, current b/a
    _no_repeats(calls)
