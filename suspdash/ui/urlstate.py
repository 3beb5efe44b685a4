"""Query string ⇄ parameters (shareable links), with validation.

``?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42`` holds every parameter. Parsing
never raises: each rejected value falls back to its default and yields a
message naming the parameter, the value given and the allowed range.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from decimal import Decimal
from urllib.parse import parse_qs, urlencode

from .format import fmt
from .i18n import tr

__all__ = [
    "BY_NAME",
    "CHOICES",
    "DESIGN_DEFAULTS",
    "DESIGN_FORMS",
    "DESIGN_PARAMS",
    "PARAMS",
    "PRESETS",
    "PRESET_VARIES",
    "Param",
    "Search",
    "check_design",
    "defaults",
    "design_fields",
    "encode_query",
    "format_number",
    "parse_choices",
    "parse_design",
    "parse_query",
    "shown",
    "validate",
]

#: Longest query value looked at; anything longer is rejected unread.
MAX_VALUE_CHARS = 64
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)


@dataclass(frozen=True)
class Param:
    """One dashboard parameter: its URL key, unit, range and default."""

    name: str        # the core's name
    key: str         # the URL key
    label: str
    unit: str
    lo: float
    hi: float
    default: float
    zero_ok: bool = False   # b/a = 0 means "no control", outside the slider range

    def allowed(self, lang: str = "en") -> str:
        unit = self.unit or tr(lang, "dimensionless")
        text = tr(lang, "range", lo=fmt(self.lo), hi=fmt(self.hi), unit=unit)
        return tr(lang, "range_zero", text=text) if self.zero_ok else text


PARAMS: tuple[Param, ...] = (
    Param("zeta", "zeta", "ζ", "", 0.0, 2.0, 0.3),
    Param("m", "m", "m", "kg", 50.0, 2000.0, 300.0),
    Param("f_n", "fn", "f_n", "Hz", 0.2, 5.0, 1.0),
    Param("ba", "ba", "b/a", "kg²", 1.0, 1e10, 1e5, zero_ok=True),
    Param("f_in", "fin", "f_in", "Hz", 0.1, 10.0, 2.0),
    Param("Z", "Z", "Z", "N", -1e6, 1e6, 29.42),
)
BY_NAME = {p.name: p for p in PARAMS}

#: What Table 4-1 varies from one figure to the next; a preset sets the rest as well
#: (m = 300 kg, f_n = 1 Hz, ζ = 0.3, Z = 29.42 N), and says so when it changes one.
PRESET_VARIES = ("ba", "f_in")
#: The cases of the paper's Table 4-1 (m = 300 kg, f_n = 1 Hz, ζ = 0.3, Z = 29.42 N).
PRESETS: dict[str, dict[str, float]] = {
    f"Fig. {fig}": {"zeta": 0.3, "m": 300.0, "f_n": 1.0, "ba": ba, "f_in": f_in, "Z": 29.42}
    for fig, ba, f_in in (("4-2", 1e5, 0.5), ("4-3", 1e5, 1.0), ("4-4", 1e5, 3.0),
                          ("4-5", 0.0, 2.0), ("4-6", 1e4, 2.0), ("4-7", 1e6, 2.0))
}


def defaults() -> dict[str, float]:
    return {p.name: p.default for p in PARAMS}


def format_number(x: float) -> str:
    """The shortest text that reads back as the same float: 1e5, 0.3, 29.42, 300, -2.5e-4.

    Python's repr gives the shortest digits (an export writes millions of cells); they
    are written positional from 10⁻³ to 10⁵ and as mantissa e exponent outside."""
    x = float(x)
    if x == 0:
        return "0"
    text = repr(x)
    if 1e-3 <= abs(x) < 1e5:          # repr is positional here
        return text[:-2] if text.endswith(".0") else text
    sign, digits, exp = Decimal(text).as_tuple()
    shortest = "".join(map(str, digits)).rstrip("0")
    mant = shortest[0] + ("." + shortest[1:] if len(shortest) > 1 else "")
    return f"{'-' if sign else ''}{mant}e{exp + len(digits) - 1}"


def shown(value, lang: str = "en") -> str:
    """A value as a message quotes it: what was typed, in quotes ('' for an empty box),
    never a Python word (None, True, nan)."""
    if value is None or value == "":
        return tr(lang, "empty_value")
    if isinstance(value, str):
        text = value if len(value) <= MAX_VALUE_CHARS else value[:MAX_VALUE_CHARS] + "…"
        return f"'{text}'"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return tr(lang, "not_a_number")
    return f"'{format_number(value)}'" if math.isfinite(value) else tr(lang, "not_a_number")


def _number(value) -> float | None:
    """A finite number from a control or the link (a float, an int, or ASCII decimal
    text), else None."""
    if value is None or isinstance(value, bool):
        return None
    if isinstance(value, str):
        if len(value) > MAX_VALUE_CHARS or not _NUMBER.fullmatch(value.strip()):
            return None                            # ASCII decimal only: no 1_00, no １００
        x = float(value.strip())
    elif isinstance(value, (int, float)):
        x = float(value)
    else:
        return None
    return x if math.isfinite(x) else None


def validate(name: str, value, lang: str = "en") -> tuple[float | None, str | None]:
    """(value as float, None) if allowed, else (None, message in ``lang``)."""
    p = BY_NAME[name]
    x = _number(value)
    if x is not None and ((p.zero_ok and x == 0) or p.lo <= x <= p.hi):
        return (0.0 if x == 0 and p.zero_ok else x), None
    # the message only when it is needed: a step validates a dozen values
    return None, tr(lang, "msg_rejected", label=p.label, shown=shown(value, lang),
                    allowed=p.allowed(lang))


class Search(str):
    """A query string with its fields parsed once: :func:`parse_query`,
    :func:`parse_design` and :func:`parse_choices` reuse them (a callback reads all three)."""

    def __new__(cls, search: str | None):
        obj = super().__new__(cls, search or "")
        obj.fields = parse_qs(obj.lstrip("?")[:MAX_QUERY_CHARS], keep_blank_values=True)
        return obj


#: Longest query string read; a longer one gives the defaults and a message.
MAX_QUERY_CHARS = 4096


def _fields(search: str | None) -> dict[str, list[str]]:
    if isinstance(search, Search):
        return search.fields
    return parse_qs((search or "").lstrip("?")[:MAX_QUERY_CHARS], keep_blank_values=True)


def parse_query(search: str | None, lang: str = "en") -> tuple[dict[str, float], list[str]]:
    """Parameters from a query string, and a message (in ``lang``) for each rejected one.

    A missing key takes its default silently: ``?ba=1e6`` asks for exactly that, the
    rest as usual (the link written back holds every key). Unknown keys are ignored.
    """
    values, messages = defaults(), []
    query = (search or "").lstrip("?")
    if len(query) > MAX_QUERY_CHARS:
        return values, [tr(lang, "msg_too_long", n=len(query))]
    fields = _fields(search)
    for p in PARAMS:
        given = fields.get(p.key)
        if given is None:
            continue
        x, msg = validate(p.name, given[-1], lang)
        if len(given) > 1 and msg is None:
            messages.append(tr(lang, "msg_repeated", label=p.label, n=len(given),
                               value=f"{fmt(x)} {p.unit}".rstrip()))
        if msg is not None:
            fallback = f"{fmt(p.default)} {p.unit}".rstrip()
            messages.append(msg + tr(lang, "msg_default", fallback=fallback))
        else:
            values[p.name] = x
    return values, messages


def encode_query(values: dict[str, float], design: dict | None = None, **choices: str) -> str:
    """``?zeta=0.3&m=300&fn=1&ba=1e5&fin=2&Z=29.42`` in a fixed order.

    ``lang=ja`` and ``view=paper`` (see :data:`CHOICES`) and the Design tab's
    settings (``design``, see :func:`parse_design`) are appended only when they
    differ from their defaults, so the plain link stays short.
    """
    fields = [(p.key, format_number(values[p.name])) for p in PARAMS]
    fields += [(key, choices[key]) for key, (allowed, _) in CHOICES.items()
               if choices.get(key, allowed[0]) != allowed[0]]
    if design:
        fields += design_fields(design)
    return "?" + urlencode(fields, safe="")


#: The Design tab's settings in the link: cost=paper|true|stroke, sigma, zmin, ts, wk=0|1.
DESIGN_FORMS = ("true", "paper", "stroke")        # the first is the default
DESIGN_PARAMS: tuple[Param, ...] = (
    Param("sigma", "sigma", "σ", "", 0.0, 4.0, 1.0),
    Param("zeta_min", "zmin", "ζ_min", "", 0.0, 1.0, 0.5),
    Param("t_s", "ts", "T_s", "s", 0.05, 60.0, 1.5),
)
DESIGN_DEFAULTS = {"form": DESIGN_FORMS[0], **{p.name: p.default for p in DESIGN_PARAMS},
                   "wk": True}


def design_fields(design: dict) -> list[tuple[str, str]]:
    """The (key, text) pairs of the settings that differ from their defaults."""
    out = []
    if design.get("form", DESIGN_FORMS[0]) != DESIGN_FORMS[0]:
        out.append(("cost", design["form"]))
    for p in DESIGN_PARAMS:
        if design.get(p.name, p.default) != p.default:
            out.append((p.key, format_number(design[p.name])))
    if not design.get("wk", True):
        out.append(("wk", "0"))
    return out


def check_design(raw: dict, lang: str = "en", kept: dict | None = None) -> tuple[dict, list[str]]:
    """The Design settings with every unusable value replaced, and a message (in ``lang``)
    naming each: ``raw`` holds form, sigma, zeta_min, t_s, wk.

    A rejected value keeps its setting in ``kept`` (the last accepted settings: a control's
    value rejected leaves the state as it was), or without one takes its default (a link).
    """
    base = dict(DESIGN_DEFAULTS if kept is None else kept)
    out, messages = dict(base), []
    form = raw.get("form", DESIGN_FORMS[0])
    if form in DESIGN_FORMS:
        out["form"] = form
    else:
        shown = repr(form) if not isinstance(form, str) else f"'{form[:MAX_VALUE_CHARS]}'"
        messages.append(tr(lang, "msg_choice", key="cost", shown=shown,
                           allowed=", ".join(DESIGN_FORMS), fallback=base["form"]))
    for p in DESIGN_PARAMS:
        x, msg = _checked(p, raw.get(p.name, p.default), lang)
        if msg:
            value = f"{fmt(base[p.name])} {p.unit}".rstrip()
            messages.append(msg + (tr(lang, "msg_default", fallback=value) if kept is None
                                   else tr(lang, "msg_keep", value=value)))
        else:
            out[p.name] = x
    wk = raw.get("wk", True)
    if isinstance(wk, bool):
        out["wk"] = wk
    elif wk in ("0", "1"):
        out["wk"] = wk == "1"
    else:
        messages.append(tr(lang, "msg_choice", key="wk", shown=repr(wk)[:MAX_VALUE_CHARS],
                           allowed="0, 1", fallback="1" if base["wk"] else "0"))
    return out, messages


def _checked(p: Param, value, lang: str):
    """:func:`validate` for a Param outside PARAMS."""
    msg = tr(lang, "msg_rejected", label=p.label, shown=shown(value, lang),
             allowed=p.allowed(lang))
    if value is None or isinstance(value, bool):
        return None, msg
    if isinstance(value, str):
        if len(value) > MAX_VALUE_CHARS or not _NUMBER.fullmatch(value.strip()):
            return None, msg
        value = float(value.strip())
    if not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not p.lo <= value <= p.hi:
        return None, msg
    return float(value), None


def parse_design(search: str | None, lang: str = "en") -> tuple[dict, list[str]]:
    """The Design settings in a query string (defaults for absent keys), and messages."""
    fields = _fields(search)
    raw = {}
    if "cost" in fields:
        raw["form"] = fields["cost"][-1]
    for p in DESIGN_PARAMS:
        if p.key in fields:
            raw[p.name] = fields[p.key][-1]
    if "wk" in fields:
        raw["wk"] = fields["wk"][-1]
    return check_design(raw, lang)


#: The link's non-numeric keys: allowed values, the first being the default, and what
#: each selects.
CHOICES: dict[str, tuple[tuple[str, ...], str]] = {
    "lang": (("en", "ja"), "language of every label"),
    "view": (("live", "paper", "equations", "design"), "the tab shown"),
    "present": (("0", "1"), "presentation mode: large type, the b/a slider and the plots on "
                            "one screen"),
}


def parse_choices(search: str | None, lang: str | None = None) -> tuple[dict[str, str], list[str]]:
    """``lang`` and ``view`` from a query string (defaults when absent), and a message
    for each value that is not allowed. Messages are in ``lang`` or, if None, in the
    link's own (valid) language."""
    fields = _fields(search)
    out, bad = {}, []
    for key, (allowed, _) in CHOICES.items():
        given = fields.get(key)
        value = given[-1] if given else allowed[0]
        if value in allowed:
            out[key] = value
        else:
            out[key] = allowed[0]
            bad.append((key, value, allowed))
    lang = out["lang"] if lang is None else lang
    messages = []
    for key, value, allowed in bad:
        shown = f"'{value[:MAX_VALUE_CHARS]}{'…' if len(value) > MAX_VALUE_CHARS else ''}'"
        messages.append(tr(lang, "msg_choice", key=key, shown=shown,
                           allowed=", ".join(allowed), fallback=allowed[0]))
    return out, messages
