"""One notation for b/a wherever the app writes one, the readouts' (:func:`.format.fmt`:
10000, 1×10⁵, 1.023×10⁵; every digit kept where an export states its parameters): the
figures of every tab and of presentation mode (titles, legends, hovers, labels), the
readouts, the b/a family the browser draws from, the text alternatives, the preset
buttons' titles, the messages and the CSV, JSON and HTML downloads, in both languages.

The decades of a scale (axis ticks, the slider's marks, the locus' colour key: 10⁰ …
10¹⁰) are ticks, not values, and a typed value is quoted as typed; formulas are typeset
from the same formatter's text (tests/test_equations.py).
"""

from __future__ import annotations

import base64
import functools
import html as _html
import io
import json
import re
import zipfile

import pytest

from suspdash.ui import ids
from suspdash.ui.format import fmt, fmt_exact
from tests import drawn
from tests.dash_page import DashPage

_SUP = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")
#: A value before its unit ("1×10⁵ kg²") or after "b/a = ".
BEFORE_UNIT = re.compile(r"([^\s(=]{1,40}) kg²")
AFTER_NAME = re.compile(r"b/a = ([^\s)、。,;]+)")
#: A hover's b/a from the point's text: the text is the value.
FROM_TEXT = "b/a = %{text}"

#: Links whose b/a texts differ: the defaults (1×10⁵), Fig. 4-6 (10⁴, below fmt's switch
#: to powers of ten), a slider position (1.023×10⁵), the passive system, a b/a typed out
#: of range (the message states the range and the default), and no damping (the critical
#: b/a never comes).
STATES = ("", "?zeta=0.3&m=300&fn=1&ba=10000&fin=2&Z=29.42",
          "?zeta=0.45&m=250&fn=1.2&ba=102329.29922807537&fin=1.5&Z=50", "?ba=0", "?ba=-5",
          "?zeta=0&ba=1e10")
VIEWS = ("", "view=paper", "view=design", "present=1")


def value(token: str) -> float | None:
    """The number a text writes, None if it is no number (10⁵ alone is none)."""
    text = token.replace("−", "-")
    text = re.sub(r"×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)$", lambda m: "e" + m[1].translate(_SUP), text)
    try:
        return float(text)
    except ValueError:
        return None


@functools.cache
def in_notation(token: str) -> bool:
    """Whether ``token`` is the formatter's text of the number it writes, to some number
    of digits (fmt) or to all of them (fmt_exact)."""
    v = value(token)
    return v is not None and (token in {fmt(v, d) for d in range(1, 18)} or
                              token == fmt_exact(v))


def test_in_notation_takes_the_readouts_text_only():
    for good in ("1×10⁵", "1.023×10⁵", "10000", "0", "3.62×10⁶", "1.0232929922807537×10⁵",
                 "1", "1×10¹⁰"):
        assert in_notation(good), good
    for bad in ("10⁵", "1e+05", "1e5", "100000", "1.0×10⁵", "1×10^5", "■10¹⁰", "%{x:.4~g}"):
        assert not in_notation(bad), bad


def ba_tokens(text: str):
    """Every b/a value ``text`` writes (its words, tags left out), ranges (1…1×10¹⁰) as
    their two ends."""
    if "kg²" not in text and "b/a = " not in text:
        return
    text = re.sub(r"<br\s*/?>", "\n", text)
    text = _html.unescape(re.sub(r"<[^>]+>", " ", text))
    found = [m[1] for m in BEFORE_UNIT.finditer(text)]
    found += [m[1] for m in AFTER_NAME.finditer(text)]
    for token in found:
        token = token.strip("()=,.:;。、")
        # a typed value is quoted as typed; %{text}: see texts(); "[": a unit or a formula
        if token.startswith(("'", "「", "“", "[")) or token == "%{text}":
            continue
        yield from (t for t in token.split("…") if t)


def texts(node) -> list[str]:
    """Every string in a component tree, figure or store; for a hover that takes b/a from
    the point's text, each point's text as "b/a = …"."""
    out, stack = [], [node]
    while stack:
        node = stack.pop()
        if isinstance(node, str):
            out.append(node)
        elif isinstance(node, dict):
            if FROM_TEXT in str(node.get("hovertemplate", "")) and \
                    isinstance(node.get("text"), list):
                out += [f"b/a = {t}" for t in node["text"]]
            stack += node.values()
        elif isinstance(node, (list, tuple)) and node and not _numbers(node):
            stack += node
    return out


def _numbers(values) -> bool:
    """A column of numbers (a plotted or exported array): no text in it."""
    return all(v is None or isinstance(v, (int, float)) for v in (values[0], values[-1]))


def downloads(page: DashPage):
    """The texts of the page's three downloads: the CSV files' header lines, the JSON's
    strings, the report's words (without its scripts and formulas) and its figures."""
    for kind in ("csv", "json", "html"):
        page.click(page.ids_matching({"type": ids.EXPORT, "index": kind})[0])
        content = base64.b64decode(page[f"{ids.DOWNLOAD}.data"]["content"])
        if kind == "csv":
            with zipfile.ZipFile(io.BytesIO(content)) as z:
                for name in z.namelist():
                    yield from z.read(name).decode("utf-8-sig").splitlines()[:3]
        elif kind == "json":
            yield from texts(json.loads(content))
        else:
            report = content.decode("utf-8")
            yield from texts(list(drawn.report_plots(report).values()))
            yield re.sub(r"<(script|style|math)\b.*?</\1>", "", report, flags=re.S)


def page_texts(search: str, family: bool, exports: bool):
    page = DashPage(drawn.client(), search)
    if family:
        page.idle()                               # the b/a family comes
    yield from texts(list(page.props.values()))
    if exports:
        yield from downloads(page)


@pytest.mark.parametrize("lang", drawn.LANGS)
def test_every_ba_the_app_writes_is_in_the_readouts_notation(lang):
    wrong, seen = {}, 0
    for i, state in enumerate(STATES):
        for j, view in enumerate(VIEWS):
            search = drawn.link(state, view, lang)
            for text in set(page_texts(search, family=not view, exports=i < 3 and j == i)):
                for token in ba_tokens(text):
                    seen += 1
                    if not in_notation(token):
                        wrong.setdefault(token, f"{search or '(defaults)'}: {text[:160]!r}")
    assert seen > 1000
    assert not wrong, "b/a written otherwise than the readouts write it:\n" + "\n".join(
        f"{token!r} in {where}" for token, where in wrong.items())
