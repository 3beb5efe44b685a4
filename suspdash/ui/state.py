"""The state of one live update, resolved from what fired and what the page holds.

The live callback (:mod:`.callbacks`) hands this module one frozen :class:`Controls`
(the five sliders, their number boxes, Z and the regulator toggle), one frozen
:class:`Page` (the link shown, the view store, the language, the tab, presentation mode)
and the :class:`Trigger` that fired; the resolver of that trigger's concern returns one
frozen :class:`Step`: the parameters, the messages and what the update writes back.

State lives in the browser (the link and the view store), never in this process, so any
gunicorn worker can answer any request.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace

from dash.exceptions import PreventUpdate

from . import ids
from .format import fmt
from .i18n import LANGS, tr
from .urlstate import (
    BY_NAME,
    CHOICES,
    PARAMS,
    PRESET_VARIES,
    PRESETS,
    Search,
    defaults,
    encode_query,
    format_number,
    parse_choices,
    parse_design,
    parse_query,
    validate,
)

__all__ = [
    "BA_DIGITS",
    "BA_SLIDER_STEP",
    "SLIDER_ORDER",
    "Controls",
    "Page",
    "Step",
    "Trigger",
    "UnknownTrigger",
    "ba_from_exponent",
    "ba_label",
    "ba_off_text",
    "ba_to_exponent",
    "live_trigger",
    "preset_link",
    "preset_notes",
    "read_controls",
    "resolve",
]

SLIDER_ORDER = ("zeta", "m", "f_n", "ba", "f_in")

#: Significant digits of a b/a from the log slider: its link stays short and reopens the
#: same state (10**5.1 = 125892.54117941661 → 125893).
BA_DIGITS = 6
#: The b/a slider's step [decades]: its positions are the b/a family's (family.py).
BA_SLIDER_STEP = 0.1


class UnknownTrigger(ValueError):
    """A request names an input this app has no concern for (never read as defaults)."""


def ba_from_exponent(exponent: float) -> float:
    """b/a [kg²] from the b/a slider's value, log₁₀(b/a), to BA_DIGITS digits."""
    return float(f"{10.0 ** exponent:.{BA_DIGITS}g}")


def ba_to_exponent(ba: float) -> float:
    """The b/a slider's value, log₁₀(b/a), for b/a [kg²]; the default 5 for b/a = 0.

    A b/a that the slider's own step gives (125893 from 10**5.1, to BA_DIGITS digits)
    puts the slider back on that step, not at log₁₀(125893) = 5.1000002."""
    if ba <= 0:
        return 5.0
    x = math.log10(ba)
    on_step = round(round(x / BA_SLIDER_STEP) * BA_SLIDER_STEP, 10)
    return on_step if ba_from_exponent(on_step) == ba else x


def ba_label(ba: float, lang: str = "en") -> str:
    """The text beside the b/a slider."""
    return f"= {tr(lang, 'ba_off')}" if ba == 0 else f"= {fmt(ba)} kg²"


def ba_off_text(ba: float, lang: str = "en") -> str | None:
    """What the b/a slider's thumb says at b/a = 0, which is not on the slider (10⁰…10¹⁰
    kg²): the regulator is off; None for a b/a on it."""
    return tr(lang, "ba_off") if ba == 0 else None


def _ba_from_slider(exponent, link_ba: float):
    """b/a [kg²] from the slider's exponent, for :func:`validate` to check.

    The slider still where the link put it keeps the link's exact b/a
    (10**log10(3e4) is 30000.00000000001). Anything but a plain finite number, or an
    exponent whose power leaves the floats, comes back as text such as '10^400', so that
    validate rejects it by name instead of overflowing or reading '5' as 5 kg².
    """
    if isinstance(exponent, bool) or not isinstance(exponent, (int, float)):
        return exponent if exponent is None else f"10^{exponent!s:.40}"
    if not math.isfinite(exponent) or not -300.0 <= exponent <= 300.0:
        return f"10^{exponent:g}"
    if link_ba > 0 and exponent == ba_to_exponent(link_ba):
        return link_ba
    return ba_from_exponent(exponent)


# -- what the page sends ---------------------------------------------------------------------

@dataclass(frozen=True)
class Controls:
    """The parameter controls as the browser sent them: each slider's value and
    drag_value and its number box's text, by parameter name; Z's text; the toggle."""

    values: dict
    drags: dict
    boxes: dict
    Z: object = None
    toggle: object = None

    @classmethod
    def of(cls, group: dict) -> Controls:
        """From the live callback's ``controls`` group (dictionaries by name)."""
        def named(key):
            got = group.get(key)
            return {n: got.get(n) if isinstance(got, dict) else None for n in SLIDER_ORDER}
        return cls(named("values"), named("drags"), named("boxes"), group.get("Z"),
                   group.get("toggle"))

    @property
    def regulator_on(self) -> bool:
        return isinstance(self.toggle, list) and "on" in self.toggle


@dataclass(frozen=True)
class Page:
    """What the page holds besides the controls: the link of the state shown, the view
    store of the last update (None before the first), the language switch, the tab and
    presentation mode (the link holds it)."""

    link: Search
    store: dict | None
    lang: str
    view: str

    @classmethod
    def of(cls, link, store, lang, view) -> Page:
        # what comes back from the browser is checked for shape first (a forged request
        # may send anything): a link that is no string reads as none, a store that is no
        # dict as a first render
        return cls(Search(link if isinstance(link, str) else ""),
                   store if isinstance(store, dict) else None,
                   lang if lang in LANGS else "en",
                   view if view in CHOICES["view"][0] else "live")

    @property
    def present(self) -> bool:
        return parse_choices(self.link)[0]["present"] == "1"

    def before(self) -> dict:
        """The parameters of the last update ({} before the first)."""
        params = self.store.get("params") if self.store else None
        return params if isinstance(params, dict) else {}


#: '<id>.<prop>' of each live input → (concern, parameter name or None).
_TRIGGERS = {
    **{f"{sid}.value": ("value", n) for n, sid in ids.SLIDERS.items()},
    **{f"{sid}.drag_value": ("drag", n) for n, sid in ids.SLIDERS.items()},
    **{f"{bid}.n_submit": ("box", n) for n, bid in ids.BOXES.items()},
    **{f"{bid}.n_blur": ("box", n) for n, bid in ids.BOXES.items()},
    f"{ids.INPUT_Z}.n_submit": ("Z", None),
    f"{ids.INPUT_Z}.n_blur": ("Z", None),
    f"{ids.TOGGLE_CONTROL}.value": ("toggle", None),
    f"{ids.HISTORY}.data": ("link", None),
    f"{ids.BA_STEP}.data": ("ba_step", "ba"),
    f"{ids.LANG_SWITCH}.value": ("lang", None),
    f"{ids.TABS}.value": ("view", None),
    f"{ids.PRESENT_BUTTON}.n_clicks": ("present", None),
}


@dataclass(frozen=True)
class Trigger:
    """What fired the live callback: ``kind`` is "first" (the first render), "value",
    "drag", "box" (a slider or its box; ``name`` the parameter), "ba_step" (a b/a step
    the browser could not draw from the family: see :func:`resolve`), "Z", "toggle",
    "link" (Back/Forward or a preset), "lang", "view" or "present"."""

    kind: str
    name: str | None = None

    @property
    def moves_ba(self) -> bool:
        return self.name == "ba" and self.kind in ("value", "drag", "box")


def live_trigger(fired: list, controls: Controls) -> Trigger:
    """The trigger among ``fired`` (Dash's ``ctx.triggered_prop_ids``, '<id>.<prop>'),
    or the first render when nothing fired.

    A slider commit fires value (and maybe drag_value): value wins. Of several
    drag_values (sliders mounting) one that differs from its value wins. A slider's move
    wins over a box's blur (focus left the box for the slider). An input this app has no
    concern for raises :class:`UnknownTrigger`.
    """
    names = [p for p in fired if p not in ("", ".")]
    if not names:
        return Trigger("first")
    unknown = [p for p in names if p not in _TRIGGERS]
    if unknown:
        raise UnknownTrigger(f"no live input is named {unknown[0]!r}")
    kinds = [Trigger(*_TRIGGERS[p]) for p in names]
    # a slider moved as a box lost focus to it: the slider's move is the step (a box's
    # blur with its text unchanged is no change)
    order = {"drag": 1, "box": 2}
    for t in sorted(kinds, key=lambda t: order.get(t.kind, 0)):
        if t.kind == "drag" and controls.drags[t.name] == controls.values[t.name]:
            continue
        return t
    return kinds[0]


# -- the state of one update -------------------------------------------------------------------

@dataclass(frozen=True)
class Step:
    """What one live update is about, before any result is computed."""

    trigger: Trigger
    page: Page
    params: dict
    lang: str
    view: str
    present: bool
    messages: tuple = ()
    set_controls: bool = False    # copy the state to the controls (a link, a preset)
    write_link: bool = True       # write the state to the link (a drag: on release)
    tab_only: bool = False        # the tab changed: only the link and the tab's store
    from_link: bool = False       # the first render or Back/Forward: the link rules
    keep_design: bool = True      # the link keeps the Design tab's settings
    boxes: dict = field(default_factory=dict)   # the number boxes' text, by name
    notes: tuple = ()             # a notice, not an error: what else a preset set

    def query(self) -> str:
        """The link of this state."""
        design = parse_design(self.page.link)[0] if self.keep_design else None
        return encode_query(self.params, design, lang=self.lang, view=self.view,
                            present="1" if self.present else "0")

    @property
    def settled(self) -> bool:
        """Whether the page shows this state already (no message to give): a control set
        to the state held (after a link or a preset) is no new step."""
        store = self.page.store
        return isinstance(store, dict) and not self.messages and \
            self.params == self.page.before() and store.get("lang") == self.lang and \
            store.get("present") == self.present and self.query() == self.page.link


def _keep(name: str, base: dict, lang: str) -> str:
    p = BY_NAME[name]
    return tr(lang, "msg_keep", value=f"{fmt(base[name])} {p.unit}".rstrip())


def read_controls(trigger: Trigger, controls: Controls, link: str,
                  lang: str = "en") -> tuple[dict, list[str]]:
    """Parameters from the controls (falling back to the link's), and messages.

    The slider being dragged contributes its drag_value, the box that was committed its
    text (b/a itself, not its exponent).
    """
    base, _ = parse_query(link)
    params, messages = {}, []
    for name in SLIDER_ORDER:
        drag = controls.drags[name]
        raw = drag if trigger == Trigger("drag", name) and drag is not None \
            else controls.values[name]
        if trigger == Trigger("box", name):
            raw = controls.boxes[name]
        elif name == "ba":
            raw = _ba_from_slider(raw, base["ba"])
        x, msg = validate(name, raw, lang)
        if msg:
            messages.append(msg + _keep(name, base, lang))
        params[name] = base[name] if x is None else x
    if not trigger.moves_ba and not controls.regulator_on:
        params["ba"] = 0.0
    x, msg = validate("Z", controls.Z, lang)
    if msg:
        messages.append(msg + _keep("Z", base, lang))
    params["Z"] = base["Z"] if x is None else x
    return params, messages


def _from_link(trigger: Trigger, page: Page, search: Search) -> Step:
    """The state a link names: the first render, Back/Forward, a preset."""
    choices, _ = parse_choices(search)
    params, messages = parse_query(search, choices["lang"])
    messages += parse_choices(search, choices["lang"])[1]
    # the Design settings too: the link written back drops what they reject, so the
    # Design tab never reads it
    messages += parse_design(search, choices["lang"])[1]
    page = replace(page, link=search)      # the Design settings come from this link
    return Step(trigger, page, params, choices["lang"], choices["view"],
                choices["present"] == "1", tuple(messages), set_controls=True,
                from_link=True)


def _link_of(data) -> Search:
    """The link a link store (Back/Forward, a preset) asks to apply."""
    search = data.get("search") if isinstance(data, dict) else None
    return Search(search if isinstance(search, str) else "")


def _ba_step(data, controls: Controls) -> tuple[Trigger, Controls]:
    """A b/a step handed over by the browser ({value, drag}: the slider's exponent, and
    whether it is a drag move) as the slider's own value or drag_value."""
    data = data if isinstance(data, dict) else {}
    value, kind = data.get("value"), "drag" if data.get("drag") is True else "value"
    key = "drags" if kind == "drag" else "values"
    moved = replace(controls, **{key: {**getattr(controls, key), "ba": value}})
    return Trigger(kind, "ba"), moved


def resolve(trigger: Trigger, controls: Controls, page: Page, opened, apply,
            ba_step=None) -> Step:
    """The state of one live update, by the concern of its trigger.

    ``opened``: the link the page was opened with (dcc.Location's search); ``apply``: the
    history store ({search, n}: Back/Forward, a preset); ``ba_step``: the b/a step store
    (a step the browser hands over: off the family's positions, or before it came).
    """
    if trigger.kind == "ba_step":
        trigger, controls = _ba_step(ba_step, controls)
    if trigger.kind == "drag" and page.store is not None and \
            controls.drags[trigger.name] in (None, controls.values[trigger.name]):
        raise PreventUpdate            # a slider syncing drag_value to value: no drag
    if page.store is None and trigger.kind != "link":
        # the first render (the sliders' mount-time sync can overtake it)
        return _from_link(Trigger("first"), page, Search(opened if isinstance(opened, str)
                                                         else ""))
    if trigger.kind == "link":
        step = _from_link(trigger, page, _link_of(apply))
        name = apply.get("preset") if isinstance(apply, dict) else None
        return replace(step, notes=preset_notes(name, page.before(), step.params, step.lang))
    choices, _ = parse_choices(page.link)
    present = choices["present"] == "1"
    if trigger.kind == "view":
        params, _ = parse_query(page.link)
        return Step(trigger, page, params, page.lang, page.view, present, tab_only=True)
    if trigger.kind == "present":
        present = not present
    params, messages = read_controls(trigger, controls, page.link, page.lang)
    return Step(trigger, page, params, page.lang, page.view, present, tuple(messages),
                write_link=trigger.kind != "drag", boxes=controls.boxes)


# -- presets ----------------------------------------------------------------------------------

def preset_name(component_id) -> str:
    """The preset a button id names; :class:`UnknownTrigger` for any other id."""
    name = component_id.get("index") if isinstance(component_id, dict) else None
    if component_id == {"type": ids.PRESET, "index": name} and \
            (name in PRESETS or name == "defaults"):
        return name
    raise UnknownTrigger(f"no preset is named {json.dumps(component_id)[:80]}")


def preset_link(name: str, link) -> str:
    """The link of preset ``name`` (a Table 4-1 case, or "defaults") from the page's
    link: the language, the tab and presentation mode kept; a Table 4-1 case keeps the
    Design settings too, "defaults" resets them."""
    search = Search(link if isinstance(link, str) else "")
    choices, _ = parse_choices(search)
    params = dict(PRESETS[name]) if name in PRESETS else defaults()
    design = parse_design(search)[0] if name in PRESETS else None
    return encode_query(params, design, **choices)


def preset_notes(name, before: dict, params: dict, lang: str = "en") -> tuple[str, ...]:
    """What the paper-figure preset ``name`` set besides what its figure varies
    (:data:`.urlstate.PRESET_VARIES`): each parameter of ``params`` that differs from
    ``before`` (the state shown), with its unit, new and old value, in one sentence;
    none when nothing else changed (or ``name`` is no figure: the defaults reset all)."""
    if not isinstance(name, str) or name not in PRESETS:
        return ()
    changes = []
    for p in PARAMS:
        old, _ = validate(p.name, before.get(p.name))   # the store comes from the browser
        new = params[p.name]
        if p.name in PRESET_VARIES or old is None or old == new:
            continue
        # shown as the page shows numbers, unless that reads the same for both
        text = fmt if fmt(old) != fmt(new) else format_number
        changes.append(tr(lang, "notice_change", label=p.label,
                          value=f"{text(new)} {p.unit}".rstrip(),
                          before=f"{text(old)} {p.unit}".rstrip()))
    if not changes:
        return ()
    preset = tr(lang, "preset_name", fig=name.removeprefix("Fig. "))
    return (tr(lang, "notice_preset", preset=preset,
               changes=tr(lang, "notice_sep").join(changes)),)
