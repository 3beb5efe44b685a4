r"""The Equations panel (suspdash/ui/equations.py): numbers, errata, the panel's MathML, words.

The numbers are checked on the TeX of each substituted equation, the one source the
Equations tab and the report both show as MathML: each is a chain
``LHS = expr = … = result [unit]``; every all-numeric expression of the chain is evaluated
(a small reader of the TeX below: \frac, \sqrt, \cdot, powers, groups) and must agree with
the result (the substitution is arithmetically right), and the result must equal, to its
printed digits, the value that suspdash.regulate / critical_ba give for that LHS (the table
``expected`` below, written from the core's fields, never from the panel's code). Cases
cover ζ = 0, ζ ≥ 1, b/a = 0, critical damping, an overdamped loop and small and large b/a;
none is near resonance (Ω ≈ ω_q), where K's numerator (ω_q² − Ω²) cancels and a chain of
4-digit numbers could not check it.
"""

import cmath
import math
import re
from itertools import pairwise
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from latex2mathml.converter import convert

import suspdash as sd
from suspdash.ui import equations as eq
from suspdash.ui.equations import (
    ERRATA,
    equation_sections,
    equations_doc,
    errata_table_markdown,
    erratum_parts,
)
from suspdash.ui.i18n import TEXT, tr
from suspdash.ui.mathml import mathml_tree
from suspdash.ui.results import Bundle

ERRATA_MD = Path(__file__).resolve().parent.parent / "docs" / "errata.md"

CASES = {
    "table4-1": dict(zeta=0.3, m=300.0, f_n=1.0, ba=1e5, f_in=2.0, Z=29.42),
    "zeta0": dict(zeta=0.0, m=300.0, f_n=1.0, ba=1e5, f_in=2.0, Z=29.42),
    "zeta0-off": dict(zeta=0.0, m=300.0, f_n=1.0, ba=0.0, f_in=2.0, Z=29.42),
    "off": dict(zeta=0.3, m=300.0, f_n=1.0, ba=0.0, f_in=0.5, Z=29.42),
    "overdamped": dict(zeta=0.3, m=300.0, f_n=1.0, ba=1e8, f_in=3.0, Z=29.42),
    "zeta1.5": dict(zeta=1.5, m=300.0, f_n=1.0, ba=1e5, f_in=2.0, Z=29.42),
    "zeta1-off-critically-damped": dict(zeta=1.0, m=300.0, f_n=1.0, ba=0.0, f_in=2.0, Z=1.0),
    "small-ba": dict(zeta=0.05, m=250.0, f_n=1.3, ba=1e-3, f_in=0.7, Z=-5.0),
    "heavy": dict(zeta=2.0, m=1500.0, f_n=0.2, ba=1e10, f_in=10.0, Z=100.0),
}
LANGS = ("en", "ja")

# ------------------------------------------------------------------ reading the TeX

#: A unit at the end of an equation: \ \text{rad/s}, \ \text{N}\,\text{s/m}, \ \text{kg}^2.
_UNIT = re.compile(r"\\ \\text\{[^{}]*\}(?:\\,\\text\{[^{}]*\})?(?:\^\{[^{}]*\}|\^\d)?$")
_TOKEN = re.compile(r"\\left\(|\\right\)|\\[A-Za-z]+|\\[,:;]|\d+(?:\.\d+)?|\s+|.")
_OPEN = {"{": "}", "(": ")", r"\left(": r"\right)"}
#: ∞ is a number only for these, and only at ζ = 0 (c = 0).
INF_OK = {"R_2", r"\kappa_2", r"(b\text{/}a)^*"}


class Symbolic(Exception):
    """The expression holds a symbol: it is not a number to evaluate."""


def to_python(tex: str) -> str | None:
    """A numeric TeX expression as Python, or None if it holds a symbol."""
    tex = _UNIT.sub("", tex.strip()).replace(r"\text{∞}", r"\infty")
    tokens = [t for t in _TOKEN.findall(tex)
              if not t.isspace() and t not in (r"\,", r"\:", r"\;")]
    pos = 0

    def take() -> str:
        nonlocal pos
        if pos == len(tokens):
            raise Symbolic
        pos += 1
        return tokens[pos - 1]

    def group() -> str:
        t = take()
        return sequence("}") if t == "{" else atom(t)

    def atom(t: str) -> str:
        if re.fullmatch(r"\d+(?:\.\d+)?", t):
            return t
        named = {r"\pi": "pi", r"\infty": "inf", "i": "1j"}
        if t in named:
            return named[t]
        raise Symbolic(t)

    def sequence(stop: str | None) -> str:
        out: list[str] = []                         # operands and operators, in order
        while True:
            if pos == len(tokens):
                if stop is not None:
                    raise Symbolic("unclosed group")
                break
            t = take()
            if t == stop:
                break
            if t == r"\frac":
                item = f"(({group()})/({group()}))"
            elif t == r"\sqrt":
                item = f"sqrt({group()})"
            elif t in _OPEN:
                item = f"({sequence(_OPEN[t])})"
            elif t == "^":
                if not out or out[-1] in "+-*":
                    raise Symbolic("a power of nothing")
                out[-1] = f"({out[-1]})**({group()})"
                continue
            elif t in (r"\cdot", r"\times"):
                out.append("*")
                continue
            elif t in "+-":
                out.append(t)
                continue
            else:
                item = atom(t)
            if out and out[-1] not in "+-*":
                out.append("*")                     # a product written side by side
            out.append(item)
        return "".join(out)

    try:
        python = sequence(None)
    except Symbolic:
        return None
    return python or None


def evaluate(expr: str) -> complex:
    # only numbers, operators, sqrt, pi, inf and 1j pass to_python: safe to evaluate
    return complex(eval(expr, {"__builtins__": {}},
                        {"sqrt": cmath.sqrt, "pi": math.pi, "inf": math.inf}))


def printed_tolerance(x: float) -> float:
    """Half a unit in fmt's 4th significant digit of x (fmt prints at least 4)."""
    return 0.0 if x == 0 else 0.5 * 10.0 ** (math.floor(math.log10(abs(x))) - 3) * (1 + 1e-9)


def assert_printed(printed: complex, x: complex, what: str):
    for p, v in ((printed.real, complex(x).real), (printed.imag, complex(x).imag)):
        if math.isinf(v):
            assert p == v, what
        else:
            assert abs(p - v) <= printed_tolerance(v), f"{what}: printed {p}, core {v}"


def equations_of(tex: str) -> list[str]:
    r"""The equations of one substituted line: "a,\quad b" split, a matrix kept whole."""
    return [tex] if r"\begin{pmatrix}" in tex else tex.split(r",\quad ")


def matrix_entries(tex: str) -> list[complex]:
    """The entries of the one pmatrix of ``tex``, row by row."""
    body = re.search(r"\\begin\{pmatrix\}(.*)\\end\{pmatrix\}", tex).group(1)
    cells = [c for row in body.split(r"\\") for c in row.split("&")]
    return [evaluate(to_python(c)) for c in cells]


def substituted(params: dict, lang: str = "en") -> list[str]:
    """The TeX of every substituted equation, in the panel's order."""
    return [e.tex for sec in equation_sections(Bundle.of(params), lang) for e in sec.substituted]


def core_values(params: dict) -> dict:
    """LHS (TeX) → the value the core gives, computed here from its fields only."""
    s = sd.Suspension(m=params["m"], f_n=params["f_n"], zeta=params["zeta"])
    r = sd.regulate(s, params["ba"])
    r0 = sd.regulate(sd.Suspension(m=s.m, f_n=s.f_n, zeta=0.0), params["ba"])
    crit = sd.critical_ba(s)
    om, m = s.omega, s.m
    Om = 2 * math.pi * params["f_in"]
    D = float(r.decay)
    wq2 = float(r.omega_q) ** 2
    p0, p1 = complex(r.poles[0]), complex(r.poles[1])
    values = {
        r"\zeta": s.zeta, "m": m, "f_n": s.f_n, r"b\text{/}a": params["ba"],
        "f_{in}": params["f_in"], "Z": params["Z"], r"\omega": om, r"\beta": params["ba"] / m**2,
        "R_1": r.R1, "R_2": r.R2, "R_3": r.zeta_R2, "R_1 - 1": r.kappa1, "R_2 - 1": r.kappa2,
        "R_2 - R_1": r.kappa2 - r.kappa1, "v": r.v, "w": r.w, "q": r.q, "F": r.F,
        r"{\lvert P\rvert}": np.linalg.det(np.asarray(r.P)), "k_1": r.k1, "k_2": r.k2,
        "k": s.k, "c": s.c, r"\kappa_1": r.kappa1, r"\kappa_2": r.kappa2,
        r"\omega^2 R_1": wq2, r"2\zeta\omega R_2": -(p0 + p1).real,
        r"R_1 - (\zeta R_2)^2": (r.f_dq / s.f_n) ** 2,
        r"(\zeta R_2)^2 - R_1": r.zeta_R2**2 - r.R1,
        r"\lambda_{1,2}": (p0, p1), r"\lambda_1": p0, r"\lambda_2": p1,
        r"(b\text{/}a)^*": crit, "f_q": r.f_q, r"\omega_q": r.omega_q, r"\zeta_q": r.zeta_q,
        "f_{dq}": r.f_dq, r"\zeta_q\big|_{\zeta=0}": r0.zeta_q,
        r"f_{dq}\big|_{\zeta=0}": r0.f_dq, r"\tau": 0.5 / params["f_in"], r"\Omega": Om,
        r"\frac{Z\Omega}{m}": params["Z"] * Om / m, "D": D, "J": 2 * math.pi * r.f_dq,
        r"\mu": abs(p0 - p1) / 2,
    }
    if 0 < crit < math.inf:
        values["R_1^*"] = sd.regulate(s, crit).R1
    if s.zeta > 0:
        values[r"\frac{\kappa_2}{\zeta_q}"] = r.kappa2 / r.zeta_q
    if D > 0:
        K = (wq2 - Om**2) / (2 * D)
        values.update({"K": K, r"\frac{Z\Omega}{2Dm}": params["Z"] * Om / (2 * D * m),
                       r"\frac{\Omega^2}{K^2 + \Omega^2}": Om**2 / (K**2 + Om**2),
                       r"\frac{\Omega K}{K^2 + \Omega^2}": Om * K / (K**2 + Om**2)})
    matrices = {"P": np.asarray(r.P).ravel(), "A_q": [0.0, 1.0, -wq2, -2 * D]}
    return values, matrices


def check_chain(equation: str, values: dict, zeta: float) -> int:
    """Check one substituted equation; returns the number of ∞ results (0 or 1)."""
    parts = equation.split(" = ")
    lhs = parts[0]
    assert lhs in values, f"no core value for {lhs!r} in {equation!r}"
    pm = r"\:{\pm}\:"                              # ± spaced as a binary operator
    variants = ([equation.replace(pm, "+"), equation.replace(pm, "-")]
                if pm in equation else [equation])
    infinite = 0
    for k, variant in enumerate(variants):
        numeric = [to_python(p) for p in variant.split(" = ")[1:]]
        numeric = [evaluate(p) for p in numeric if p is not None]
        assert numeric, f"no numbers in {equation!r}"
        result = numeric[-1]
        expected = values[lhs]
        if isinstance(expected, tuple):
            expected = expected[k]
        assert_printed(result, expected, equation)
        if cmath.isinf(result):
            assert lhs in INF_OK and zeta == 0, f"∞ where a number is expected: {equation!r}"
            infinite = 1
            continue
        for x in numeric[:-1]:     # the substitution itself is arithmetically right
            assert abs(x - result) <= 3e-3 * abs(result) + 1e-300, f"{equation!r}: {x}"
    return infinite


def test_the_tex_reader_reads_what_the_panel_writes():
    """The reader the checks below rest on: numbers, groups, powers, roots, fractions."""
    cases = {
        r"2\pi\cdot 1": 2 * math.pi, r"\frac{1\times10^{5}}{300^2}": 1e5 / 9e4,
        r"\sqrt{0.3^2\cdot 1.453^2 + \frac{0.453}{2}}": math.sqrt(0.09 * 1.453**2 + 0.2265),
        r"6.283\left({-0.6454} + i\sqrt{0.5836}\right)": 6.283 * (-0.6454 + 1j * 0.5836**0.5),
        r"{-4.055} - 6.397\,i\ \text{rad/s}": -4.055 - 6.397j, r"5\cdot(5 + 2)\cdot 3^2": 315,
        r"2.5\times10^{-3}\ \text{N}\,\text{s/m}": 2.5e-3, r"1\ \text{kg}^2": 1,
        r"\text{∞}": math.inf,
        r"\frac{12.57^2}{({-14.6})^2 + 12.57^2}": 12.57**2 / (14.6**2 + 12.57**2),
    }
    for tex, value in cases.items():
        assert evaluate(to_python(tex)) == pytest.approx(value, rel=1e-12), tex
    for tex in (r"\frac{\beta}{R_1 + 1}", r"2\zeta m\omega", r"F\,(am^2\omega^2)^2", "{1", ""):
        assert to_python(tex) is None, tex


# ------------------------------------------------------------------------------ numbers

@pytest.mark.parametrize("case", CASES)
def test_substituted_numbers_are_the_cores(case):
    """Every substituted line: its arithmetic holds and its result is the core's value."""
    params = CASES[case]
    values, matrices = core_values(params)
    infinities = 0
    for line in substituted(params):
        for equation in equations_of(line):
            lhs = equation.split(" = ")[0]
            if lhs in matrices:
                printed = matrix_entries(equation)
                assert len(printed) == 4, equation
                for p, x in zip(printed, matrices[lhs], strict=True):
                    assert_printed(p, x, equation)
            else:
                infinities += check_chain(equation, values, params["zeta"])
    # ∞ only for R₂, κ₂ (ζ = 0, b/a > 0) and the critical b/a (ζ = 0)
    assert infinities == (0 if params["zeta"] else 1 + 2 * (params["ba"] > 0))


def doc_texts(doc: dict) -> list[str]:
    """Every string of an Equations panel (equations_doc): words, and the text of its
    MathML elements."""
    out: list[str] = []

    def walk(x):
        if isinstance(x, str):
            out.append(x)
        elif isinstance(x, list):
            for child in x[2:] if x and isinstance(x[0], str) and len(x) > 1 \
                    and isinstance(x[1], dict) else x:
                walk(child)
        elif isinstance(x, dict):
            for key, value in x.items():
                if key not in ("key",):
                    walk(value)
    walk(doc)
    return out


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("lang", LANGS)
def test_the_panel_shows_the_sections_tex(case, lang):
    """The Equations tab's equations are the sections' TeX as MathML, in order, each with
    the paper's number where it has one; notes follow their equations, errata close each
    section."""
    bundle = Bundle.of(CASES[case])
    doc = equations_doc(bundle, lang)
    sections = equation_sections(bundle, lang)
    assert doc["intro"] == tr(lang, "eq_intro")
    assert [(d["key"], d["title"]) for d in doc["sections"]] == \
        [(sec.key, sec.title) for sec in sections]
    for d, sec in zip(doc["sections"], sections, strict=True):
        items, equations = d["items"], sec.symbolic + sec.substituted
        kinds = [next(iter(it)) for it in items]
        # the equations, in order, each its TeX's MathML with its tag
        assert [(it["math"], it["tag"]) for it in items if "math" in it] == \
            [(mathml_tree(e.tex, "block"), e.tag) for e in equations]
        # each note right after its equation
        assert [(items[k - 1].get("math"), it["note"]) for k, it in enumerate(items)
                if "note" in it] == [(mathml_tree(e.tex, "block"), e.note) for e in equations
                                     if e.note]
        # the errata close the section, each the sentence of erratum_parts
        n = len(sec.errata)
        assert kinds.count("erratum") == n and set(kinds[len(kinds) - n:]) <= {"erratum"}
        for it, key in zip(items[len(items) - n:], sec.errata, strict=True):
            assert [p if isinstance(p, str) else ("tex", p) for p in it["erratum"]] == \
                [v if kind == "text" else ("tex", mathml_tree(v))
                 for kind, v in erratum_parts(key, lang)]


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("lang", LANGS)
def test_every_equation_of_the_panel_is_mathml_the_browser_draws(case, lang):
    """Each equation is one <math> in display, with no merror (latex2mathml's mark of a
    TeX it could not read), and it survives the page's JSON (its text as characters)."""
    doc = equations_doc(Bundle.of(CASES[case]), lang)
    maths = [it["math"] for sec in doc["sections"] for it in sec["items"] if "math" in it]
    assert len(maths) > 40
    for tree in maths:
        el = element(tree)
        assert el.tag == "math" and el.get("display") == "block"
        assert not el.findall(".//merror")
        assert not any("&#" in t for t in doc_texts(tree))     # characters, no references


@pytest.mark.parametrize("case", CASES)
def test_no_nan_or_stray_infinity(case):
    params = CASES[case]
    for lang in LANGS:
        shown = " ".join(doc_texts(equations_doc(Bundle.of(params), lang)))
        assert not re.search(r"\bnan\b|\binf\b", shown, flags=re.I)
        for tex in substituted(params, lang):
            assert "–" not in tex                 # fmt's placeholder for a missing number
            assert "nan" not in tex.lower()
            if "∞" in tex:
                assert params["zeta"] == 0 and tex.split(" = ")[0] in INF_OK


def test_both_languages_show_the_same_mathematics():
    """Symbols and numbers are the same in English and Japanese; only the words differ."""
    for params in CASES.values():
        b = Bundle.of(params)
        for en, ja in zip(equation_sections(b, "en"), equation_sections(b, "ja"), strict=True):
            for key in ("symbolic", "substituted"):
                assert ([(e.tex, e.tag, e.note is None) for e in getattr(en, key)]
                        == [(e.tex, e.tag, e.note is None) for e in getattr(ja, key)])
            assert en.key == ja.key and en.errata == ja.errata
            assert en.title != ja.title


def test_unknown_language_reads_english():
    params = CASES["table4-1"]
    b = Bundle.of(params)
    assert equations_doc(b, "fr") == equations_doc(b, "en")
    assert equation_sections(Bundle.of(params), "xx") == equation_sections(Bundle.of(params))


def test_bad_parameters_raise_a_parameter_error():
    for bad in (dict(m=-250.0), dict(ba=-1.0), dict(f_in=0.0), dict(Z=math.nan)):
        with pytest.raises(sd.ParameterError):
            equation_sections(Bundle.of({**CASES["table4-1"], **bad}))


def test_defaults_golden_values():
    """The Table 4-1 system (ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = 10⁵): a few lines as read."""
    sections = {s.key: s for s in equation_sections(Bundle.of(CASES["table4-1"]))}
    shown = {k: [e.tex for e in s.substituted] for k, s in sections.items()}
    assert r"R_1 = \sqrt{1 + 1.111} = 1.453" in shown["R"]
    assert (r"(b\text{/}a)^* = \kappa_1^*(\kappa_1^* + 2)\,m^2 = 5.421\cdot(5.421 + 2)"
            r"\cdot 300^2 = 3.62\times10^{6}\ \text{kg}^2") in shown["critical"]
    poles = sections["poles"].substituted[-1]
    assert poles.tex.endswith(r" = {-4.055}\:{\pm}\:6.397\,i\ \text{rad/s}")
    assert poles.note.startswith("underdamped")
    doc = equations_doc(Bundle.of(CASES["table4-1"]))
    r = next(d for d in doc["sections"] if d["key"] == "R")
    assert {"math": mathml_tree(r"R_1 = \sqrt{1 + 1.111} = 1.453", "block"), "tag": ""} \
        in r["items"]
    critical = next(d for d in doc["sections"] if d["key"] == "critical")
    assert any(it.get("math") == mathml_tree(tex, "block") for it in critical["items"]
               for tex in shown["critical"] if tex.endswith(r"3.62\times10^{6}\ \text{kg}^2"))


def test_regimes_are_named():
    """(3·6): the poles' line says which regime; it follows the sign of R₁ − (ζR₂)²."""
    expect = {"table4-1": "n_under", "overdamped": "n_over", "zeta1.5": "n_over",
              "zeta1-off-critically-damped": "n_critdamped", "zeta0": "n_under"}
    for case, key in expect.items():
        for lang in LANGS:
            poles = next(s for s in equation_sections(Bundle.of(CASES[case]), lang)
                         if s.key == "poles")
            assert tr(lang, "eq_" + key) in [e.note for e in poles.substituted]


# ------------------------------------------------------------------------------ errata

def errata_md_keys() -> list[str]:
    """The first column of docs/errata.md's table: one row per misprinted equation."""
    rows = []
    in_table = False
    for line in ERRATA_MD.read_text(encoding="utf-8").splitlines():
        if line.startswith("| eq. |"):
            in_table = True
        elif in_table and line.startswith("|") and not line.startswith("|---"):
            rows.append(line.split("|")[1].strip())
        elif in_table and not line.startswith("|"):
            break
    return rows


def test_every_erratum_of_docs_is_known():
    """A new row in docs/errata.md fails here until the panel shows it (and vice versa)."""
    keys = errata_md_keys()
    assert len(keys) >= 10 and len(set(keys)) == len(keys)
    assert keys == list(ERRATA)
    for e in ERRATA.values():
        assert e.printed != e.correct


def test_docs_errata_md_is_the_table_written_from_errata():
    """docs/errata.md's table is what ERRATA writes (scripts/errata_md.py): a change to one
    without the other fails here. The prose around the table is the document's own."""
    doc = ERRATA_MD.read_text(encoding="utf-8")
    assert eq.errata_doc(doc) == doc
    assert errata_table_markdown() in doc
    with pytest.raises(ValueError, match="marker"):
        eq.errata_doc(doc.replace(eq.ERRATA_DOC_END, ""))


def test_the_table_names_the_test_that_establishes_each_erratum():
    """Each row names a test of tests/test_errata.py (the proof against scipy), and its
    reason is the page's English one."""
    import tests.test_errata as proofs

    rows = {line.split("|")[1].strip(): line for line in errata_table_markdown().splitlines()[2:]}
    for key, e in ERRATA.items():
        assert e.test.startswith("test_") and callable(getattr(proofs, e.test, None)), key
        assert rows[key].endswith(f"| `{e.test}` |")
        assert tr("en", e.why).replace("|", r"\|") in rows[key]
        assert f"$`{e.printed}`$" in rows[key] and f"$`{e.correct}`$" in rows[key]


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("lang", LANGS)
def test_every_erratum_is_next_to_its_equation(case, lang):
    """Each erratum appears once, in the section that shows the equation it corrects."""
    params = CASES[case]
    sections = equation_sections(Bundle.of(params), lang)
    doc = {d["title"]: d["items"] for d in equations_doc(Bundle.of(params), lang)["sections"]}
    for key in errata_md_keys():
        e = ERRATA[key]
        holders = [sec for sec in sections if key in sec.errata]
        assert len(holders) == 1, key
        sec = holders[0]
        numbers = re.findall(r"\d·\d+", key)
        assert any(n in [s.tag for s in sec.symbolic] for n in numbers), (key, sec.key)
        quotes = [it["erratum"] for it in doc[sec.title] if "erratum" in it]
        assert any(mathml_tree(e.printed) in q and mathml_tree(e.correct) in q
                   and any(tr(lang, e.label) in p for p in q if isinstance(p, str))
                   for q in quotes), key


def element(node) -> ElementTree.Element:
    """A [tag, attributes, *children] list (suspdash.ui.mathml.mathml_tree) as an Element."""
    el = ElementTree.Element(node[0], node[1])
    for child in node[2:]:
        if isinstance(child, str):
            if len(el):
                el[-1].tail = (el[-1].tail or "") + child
            else:
                el.text = (el.text or "") + child
        else:
            el.append(element(child))
    return el


def canonical(el: ElementTree.Element) -> tuple:
    """An element without namespaces: (tag, attributes but xmlns, text, children, tail)."""
    return (el.tag.rpartition("}")[2], {k: v for k, v in el.attrib.items() if k != "xmlns"},
            el.text or "", [canonical(c) for c in el], el.tail or "")


@pytest.mark.parametrize("lang", LANGS)
def test_the_pages_errata_list_is_made_of_the_same_tex(lang):
    """The errata at the foot of the page (their store, drawn by assets/mathml.js): the words
    of erratum_parts and, for each TeX, the elements of latex2mathml's markup for it (as an
    XML parser reads it: ω, not "&#x003C9;")."""
    from suspdash.ui.layout import errata_items

    items = errata_items(lang)
    assert len(items) == len(ERRATA)
    for key, item in zip(ERRATA, items, strict=True):
        shown = item
        parts = erratum_parts(key, lang)
        assert len(shown) == len(parts)
        for got, (kind, value) in zip(shown, parts, strict=True):
            if kind == "text":
                assert got == value
                continue
            assert got[0] == "math"
            assert canonical(element(got)) == canonical(ElementTree.fromstring(convert(value)))


@pytest.mark.parametrize("lang", LANGS)
def test_an_erratum_reads_as_one_sentence_of_words_and_tex(lang):
    """erratum_parts (the report, the page's errata list): the words of eq_erratum_text with
    the place, the printed and the correct TeX and the reason filled in, in that order."""
    for key, e in ERRATA.items():
        parts = erratum_parts(key, lang)
        assert [v for kind, v in parts if kind == "tex"] == [e.printed, e.correct]
        kinds = [kind for kind, _ in parts]
        assert all(a != b or a == "tex" for a, b in pairwise(kinds))   # words merged
        sentence = "".join("{}" if kind == "tex" else v for kind, v in parts)
        assert sentence == tr(lang, "eq_erratum_text").format(
            label=tr(lang, e.label), printed="{}", correct="{}", why=tr(lang, e.why))


def tex_balanced(tex: str) -> bool:
    t = re.sub(r"\\[{}]", "", tex)                   # \{ \} are literal braces
    depth = 0
    for ch in t:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        if depth < 0:
            return False
    begins = re.findall(r"\\begin\{(\w+)\}", tex)
    return (depth == 0 and tex.count(r"\left") == tex.count(r"\right")
            and begins == re.findall(r"\\end\{(\w+)\}", tex))


@pytest.mark.parametrize("case", CASES)
def test_every_tex_is_balanced(case):
    """Braces, \\left/\\right and environments pair up in every equation and erratum."""
    sections = equation_sections(Bundle.of(CASES[case]))
    texs = [e.tex for sec in sections for e in sec.symbolic + sec.substituted]
    texs += [t for e in ERRATA.values() for t in (e.printed, e.correct)]
    assert texs and all(tex_balanced(t) for t in texs)


# ------------------------------------------------------------------------------ words

#: ASCII words allowed in Japanese: units and function names of the mathematics.
JA_ALLOWED = {"rad", "sin", "cos", "sinh", "cosh", "exp", "lim"}


@pytest.mark.parametrize("case", CASES)
def test_japanese_has_no_english_words(case):
    params = CASES[case]
    doc = equations_doc(Bundle.of(params), "ja")
    prose = [doc["intro"]] + [p for sec in doc["sections"] for it in sec["items"]
                              for p in it.get("erratum", []) if isinstance(p, str)]
    sections = equation_sections(Bundle.of(params), "ja")
    texts = prose + [sec.title for sec in sections] + [
        e.note for sec in sections for e in sec.symbolic + sec.substituted if e.note] + [
        v for key in ERRATA for kind, v in erratum_parts(key, "ja") if kind == "text"]
    words = {w for t in texts for w in re.findall(r"[A-Za-z]{3,}", t)}
    assert words <= JA_ALLOWED, words - JA_ALLOWED


@pytest.mark.parametrize("case", ["table4-1", "zeta0", "overdamped"])
def test_english_has_no_japanese(case):
    shown = " ".join(doc_texts(equations_doc(Bundle.of(CASES[case]), "en")))
    assert not re.search(r"[\u3040-\u30ff\u4e00-\u9fff]", shown)


def test_every_string_has_both_languages():
    keys = [key for key in TEXT if key.startswith("eq_")]
    assert len(keys) > 50
    for key in keys:
        pair = TEXT[key]
        assert len(pair) == 2 and all(p.strip() for p in pair), key
        assert pair[0] != pair[1] or not re.search(r"[A-Za-z]{3,}", pair[0]), key
    for key, e in ERRATA.items():
        assert e.label in keys and e.why in keys, key
