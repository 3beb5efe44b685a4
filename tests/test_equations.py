"""The Equations panel (suspdash/ui/equations.py): numbers, errata, Markdown structure, words.

The numbers are checked on the plain-text rendering, line by line: each substituted line
is a chain ``LHS = expr = … = result [unit]``; every all-numeric expression of the chain is
evaluated and must agree with the result (the substitution is arithmetically right), and
the result must equal, to its printed digits, the value that suspdash.regulate /
critical_ba give for that LHS (the table ``expected`` below, written from the core's
fields, never from the panel's code). The Markdown must carry the same numbers in the same
order, so the TeX is checked against the text. Cases cover ζ = 0, ζ ≥ 1, b/a = 0, critical
damping, an overdamped loop and small and large b/a; none is near resonance (Ω ≈ ω_q),
where K's numerator (ω_q² − Ω²) cancels and a chain of 4-digit numbers could not check it.
"""

import cmath
import math
import re
from pathlib import Path

import numpy as np
import pytest

import suspdash as sd
from suspdash.ui import equations as eq
from suspdash.ui.equations import ERRATA, equations_markdown, equations_text
from suspdash.ui.i18n import TEXT, tr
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

# ------------------------------------------------------------------ parsing the text output

_SUP = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")
_UNIT = re.compile(r"\s(?:rad/s|Hz|N/m|N·s/m|kg²|kg|N|1/s²|1/s|s|m/s²|m/s³)$")
_NUMBER_TEXT = re.compile(r"\d+(?:\.\d+)?(?:×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?")
#: ∞ is a number only for these, and only at ζ = 0 (c = 0).
INF_OK = {"R₂", "κ₂", "(b/a)*"}


def to_python(expr: str) -> str | None:
    """A numeric Unicode expression as Python, or None if it holds a symbol."""
    e = _UNIT.sub("", expr.strip())
    e = re.sub(r"×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)", lambda m: "e" + m.group(1).translate(_SUP), e)
    e = e.replace("²", "**2").replace("³", "**3").replace("·", "*").replace("−", "-")
    e = e.replace("√(", "sqrt(").replace("∞", "inf").replace("i*sqrt(", "1j*sqrt(")
    e = re.sub(r"(\d)π", r"\1*pi", e).replace("π", "pi")
    e = re.sub(r"(\d)i\b", r"\1j", e)
    bare = re.sub(r"sqrt|pi|inf", "", e)
    return e if re.fullmatch(r"[\d.e+\-*/() j]*", bare) and re.search(r"\d|inf", e) else None


def evaluate(expr: str) -> complex:
    # only digits, operators, sqrt, pi, inf and j pass to_python: safe to evaluate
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


def equations_of(line: str) -> list[str]:
    """The equations of one substituted line: the note after " — " dropped, "a, b" split."""
    body = line.split(" — ")[0]
    return [body] if "[[" in body else body.split(", ")


def numbers_text(s: str, signed: bool = False) -> list[float]:
    """Numbers of a text line in order (unsigned unless ``signed``), without units."""
    s = re.sub(r"1/s²?|ζ=0", "", s)             # units and the |ζ=0 of (2·14), (3·12)
    pattern = ("−?" if signed else "") + _NUMBER_TEXT.pattern
    return [float(n.replace("×10", "e").translate(_SUP).replace("−", "-"))
            for n in re.findall(pattern, s)]


def numbers_tex(s: str) -> list[float]:
    """Numbers of a TeX line in order, without units, tags, sub- and superscripts."""
    out = []
    pattern = (r"(?P<skip>\\mathrm\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\}|\\tag\{[^}]*\}"
               r"|[_^](?:\{[^}]*\}|.)|\\[A-Za-z]+)"
               r"|(?P<num>\d+(?:\.\d+)?(?:\\times10\^\{-?\d+\})?)")
    for m in re.finditer(pattern, s):
        if m.group("num"):
            t = m.group("num")
            t = re.sub(r"\\times10\^\{(-?\d+)\}", r"e\1", t)
            out.append(float(t))
    return out


def core_values(params: dict) -> dict:
    """LHS text → the value the core gives, computed here from its fields only."""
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
        "ζ": s.zeta, "m": m, "f_n": s.f_n, "b/a": params["ba"], "f_in": params["f_in"],
        "Z": params["Z"], "ω": om, "β": params["ba"] / m**2,
        "R₁": r.R1, "R₂": r.R2, "R₃": r.zeta_R2, "R₁ − 1": r.kappa1, "R₂ − 1": r.kappa2,
        "R₂ − R₁": r.kappa2 - r.kappa1, "v": r.v, "w": r.w, "q": r.q, "F": r.F,
        "|P|": np.linalg.det(np.asarray(r.P)), "k₁": r.k1, "k₂": r.k2, "k": s.k, "c": s.c,
        "κ₁": r.kappa1, "κ₂": r.kappa2, "ω²R₁": wq2, "2ζωR₂": -(p0 + p1).real,
        "R₁ − (ζR₂)²": (r.f_dq / s.f_n) ** 2, "(ζR₂)² − R₁": r.zeta_R2**2 - r.R1,
        "λ₁,₂": (p0, p1), "λ₁": p0, "λ₂": p1, "(b/a)*": crit,
        "f_q": r.f_q, "ω_q": r.omega_q, "ζ_q": r.zeta_q, "f_dq": r.f_dq,
        "ζ_q|ζ=0": r0.zeta_q, "f_dq|ζ=0": r0.f_dq, "τ": 0.5 / params["f_in"], "Ω": Om,
        "ZΩ/m": params["Z"] * Om / m, "D": D, "J": 2 * math.pi * r.f_dq,
        "μ": abs(p0 - p1) / 2,
    }
    if 0 < crit < math.inf:
        values["R₁*"] = sd.regulate(s, crit).R1
    if s.zeta > 0:
        values["κ₂/ζ_q"] = r.kappa2 / r.zeta_q
    if D > 0:
        K = (wq2 - Om**2) / (2 * D)
        values.update({"K": K, "ZΩ/(2Dm)": params["Z"] * Om / (2 * D * m),
                       "Ω²/(K² + Ω²)": Om**2 / (K**2 + Om**2),
                       "ΩK/(K² + Ω²)": Om * K / (K**2 + Om**2)})
    matrices = {"P": np.asarray(r.P).ravel(), "A_q": [0.0, 1.0, -wq2, -2 * D]}
    return values, matrices


def check_chain(equation: str, values: dict, zeta: float) -> int:
    """Check one substituted equation; returns the number of ∞ results (0 or 1)."""
    parts = equation.split(" = ")
    lhs = parts[0]
    assert lhs in values, f"no core value for {lhs!r} in {equation!r}"
    variants = ([equation.replace("±", "+"), equation.replace("±", "−")]
                if "±" in equation else [equation])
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


# ------------------------------------------------------------------------------ numbers

@pytest.mark.parametrize("case", CASES)
def test_substituted_numbers_are_the_cores(case):
    """Every substituted line: its arithmetic holds and its result is the core's value."""
    params = CASES[case]
    values, matrices = core_values(params)
    infinities = 0
    for item in equations_text(Bundle.of(params)):
        for line in filter(None, item["substituted"].splitlines()):
            for equation in equations_of(line):
                lhs = equation.split(" = ")[0]
                if lhs in matrices:
                    printed = numbers_text(equation, signed=True)
                    assert len(printed) == 4, equation
                    for p, x in zip(printed, matrices[lhs], strict=True):
                        assert_printed(complex(p), x, equation)
                else:
                    infinities += check_chain(equation, values, params["zeta"])
    # ∞ only for R₂, κ₂ (ζ = 0, b/a > 0) and the critical b/a (ζ = 0)
    assert infinities == (0 if params["zeta"] else 1 + 2 * (params["ba"] > 0))


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("lang", LANGS)
def test_markdown_carries_the_text_numbers(case, lang):
    """The TeX of each substituted equation holds the same numbers as its text line."""
    params = CASES[case]
    md_sections = markdown_sections(equations_markdown(Bundle.of(params), lang))
    items = equations_text(Bundle.of(params), lang)
    assert [title for title, _ in md_sections] == [i["title"] for i in items]
    for (_, body), item in zip(md_sections, items, strict=True):
        blocks = re.findall(r"^\$\$\n(.*?)\n\$\$$", body, flags=re.M | re.S)
        n_sym = len(item["symbolic"].splitlines())
        subs = [line.split(" — ")[0] for line in item["substituted"].splitlines()]
        assert len(blocks) == n_sym + len(subs)
        for tex, text in zip(blocks[n_sym:], subs, strict=True):
            assert numbers_tex(tex) == pytest.approx(numbers_text(text), rel=1e-12), text
        assert ("\\infty" in "".join(blocks[n_sym:])) == ("∞" in "".join(subs))


@pytest.mark.parametrize("case", CASES)
def test_no_nan_or_stray_infinity(case):
    params = CASES[case]
    for lang in LANGS:
        md = equations_markdown(Bundle.of(params), lang)
        items = equations_text(Bundle.of(params), lang)
        text = "\n".join(str(v) for i in items for v in i.values())
        for out in (md, text):
            assert not re.search(r"\bnan\b|\binf\b", out, flags=re.I)
        for item in items:
            for line in item["substituted"].splitlines():
                body = line.split(" — ")[0]
                assert "–" not in body            # fmt's placeholder for a missing number
                if "∞" in body:
                    assert params["zeta"] == 0 and body.split(" = ")[0] in INF_OK


def test_both_languages_show_the_same_mathematics():
    """Symbols and numbers are the same in English and Japanese; only the words differ."""
    for params in CASES.values():
        b = Bundle.of(params)
        for en, ja in zip(equations_text(b, "en"), equations_text(b, "ja"),
                          strict=True):
            for key in ("symbolic", "substituted"):
                strip = [line.split(" — ")[0] for line in en[key].splitlines()]
                assert strip == [line.split(" — ")[0] for line in ja[key].splitlines()]
            assert en["key"] == ja["key"] and en["errata"] == ja["errata"]


def test_unknown_language_reads_english():
    params = CASES["table4-1"]
    b = Bundle.of(params)
    assert equations_markdown(b, "fr") == equations_markdown(b, "en")
    assert equations_text(Bundle.of(params), "xx") == equations_text(Bundle.of(params))


def test_bad_parameters_raise_a_parameter_error():
    for bad in (dict(m=-250.0), dict(ba=-1.0), dict(f_in=0.0), dict(Z=math.nan)):
        with pytest.raises(sd.ParameterError):
            equations_text(Bundle.of({**CASES["table4-1"], **bad}))


def test_defaults_golden_values():
    """The Table 4-1 system (ζ = 0.3, m = 300 kg, f_n = 1 Hz, b/a = 10⁵): a few lines as read."""
    items = {i["key"]: i for i in equations_text(Bundle.of(CASES["table4-1"]))}
    assert "R₁ = √(1 + 1.111) = 1.453" in items["R"]["substituted"]
    assert "(b/a)* = κ₁*·(κ₁* + 2)·m² = 5.421·(5.421 + 2)·300² = 3.62×10⁶ kg²" in (
        items["critical"]["substituted"])
    assert "= −4.055 ± 6.397i rad/s — underdamped" in items["poles"]["substituted"]
    md = equations_markdown(Bundle.of(CASES["table4-1"]))
    assert "$$\nR_1 = \\sqrt{1 + 1.111} = 1.453\n$$" in md
    assert "= 3.62\\times10^{6}\\ \\mathrm{kg^2}" in md


def test_regimes_are_named():
    """(3·6): the poles' line says which regime; it follows the sign of R₁ − (ζR₂)²."""
    expect = {"table4-1": "n_under", "overdamped": "n_over", "zeta1.5": "n_over",
              "zeta1-off-critically-damped": "n_critdamped", "zeta0": "n_under"}
    for case, key in expect.items():
        for lang in LANGS:
            poles = next(i for i in equations_text(Bundle.of(CASES[case]), lang)
                         if i["key"] == "poles")
            assert tr(lang, "eq_" + key) in poles["substituted"]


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
    assert set(keys) == set(ERRATA)
    for e in ERRATA.values():
        assert e.printed_tex != e.correct_tex and e.printed_text != e.correct_text


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("lang", LANGS)
def test_every_erratum_is_next_to_its_equation(case, lang):
    """Each erratum appears once, in the section that shows the equation it corrects."""
    params = CASES[case]
    items = equations_text(Bundle.of(params), lang)
    md = dict(markdown_sections(equations_markdown(Bundle.of(params), lang)))
    for key in errata_md_keys():
        e = ERRATA[key]
        holders = [it for it in items if key in it["errata"]]
        assert len(holders) == 1, key
        item = holders[0]
        numbers = re.findall(r"\d·\d+", key)
        assert any(f"({n})" in item["symbolic"] for n in numbers), (key, item["symbolic"])
        for part in (tr(lang, e.label), e.printed_text, e.correct_text, tr(lang, e.why)):
            assert part in item["erratum"]
        quote = [ln for ln in md[item["title"]].splitlines() if ln.startswith("> ")]
        assert any(f"${e.printed_tex}$" in q and f"${e.correct_tex}$" in q
                   and eq._md(tr(lang, e.label)) in q for q in quote), key
    assert all((it["erratum"] is None) == (not it["errata"]) for it in items)


# ------------------------------------------------------------------------------ Markdown

def markdown_sections(md: str) -> list[tuple[str, str]]:
    """(title, body) of each ``###`` section, the title unescaped."""
    out = []
    for chunk in md.split("\n### ")[1:]:
        title, _, body = chunk.partition("\n")
        out.append((re.sub(r"\\(.)", r"\1", title), body))
    return out


def math_and_prose(md: str) -> tuple[list[str], list[str]]:
    """Split Markdown into its math (display blocks and inline ``$…$``) and its prose lines."""
    maths, prose = [], []
    lines = md.split("\n")
    k = 0
    while k < len(lines):
        if lines[k] == "$$":
            end = lines.index("$$", k + 1)          # ValueError: an unclosed block
            block = lines[k + 1:end]
            assert len(block) == 1 and block[0].strip()
            maths.append(block[0])
            k = end + 1
            continue
        line = re.sub(r"\\.", "\x00", lines[k])      # escaped characters are literal
        pieces = line.split("$")
        assert len(pieces) % 2 == 1, f"unbalanced $ in {lines[k]!r}"
        maths += [p for p in pieces[1::2]]
        assert all(p.strip() for p in pieces[1::2])
        prose.append("".join(pieces[0::2]))
        k += 1
    return maths, prose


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
@pytest.mark.parametrize("lang", LANGS)
def test_markdown_structure_survives(case, lang):
    """$ delimiters balance, display math is a fenced block, no Markdown syntax leaks.

    dcc.Markdown (mathjax=True) parses math with remark-math: ``$$`` fences on their own
    lines are display math, ``$…$`` inline math, and neither's content is parsed as
    Markdown. The prose around them must not start emphasis, links or HTML: every ``_``,
    ``*`` (but the ``**`` of an erratum's label), ``[``, ``<`` and ``$`` there is escaped.
    """
    md = equations_markdown(Bundle.of(CASES[case]), lang)
    maths, prose = math_and_prose(md)
    assert maths and all(tex_balanced(t) for t in maths)
    assert all("$" not in t and "\n" not in t for t in maths)
    for line in prose:
        body = line[2:] if line.startswith("> ") else line
        body = body.replace("**", "", 2) if line.startswith("> **") else body
        assert not re.search(r"[_*\[\]<>`|$#]", body.lstrip("#").lstrip()), line
    headings = [ln for ln in md.splitlines() if ln.startswith("#")]
    assert all(ln.startswith("### ") for ln in headings)
    assert len(headings) == len(equations_text(Bundle.of(CASES[case]), lang))


@pytest.mark.parametrize("case", CASES)
def test_text_is_plain_and_html_safe(case):
    for lang in LANGS:
        for item in equations_text(Bundle.of(CASES[case]), lang):
            assert set(item) == {"key", "title", "symbolic", "substituted", "erratum",
                                 "errata"}
            for key in ("title", "symbolic", "substituted", "erratum"):
                text = item[key] or ""
                assert not re.search(r"[<>&$\\]", text), (key, text)


# ------------------------------------------------------------------------------ words

#: ASCII words allowed in Japanese: units and function names of the mathematics.
JA_ALLOWED = {"rad", "sin", "cos", "sinh", "cosh", "exp", "lim"}


@pytest.mark.parametrize("case", CASES)
def test_japanese_has_no_english_words(case):
    params = CASES[case]
    _, prose = math_and_prose(equations_markdown(Bundle.of(params), "ja"))
    texts = prose + [v for it in equations_text(Bundle.of(params), "ja")
                     for k, v in it.items() if k not in ("key", "errata") and v]
    words = {w for t in texts for w in re.findall(r"[A-Za-z]{3,}", t)}
    assert words <= JA_ALLOWED, words - JA_ALLOWED


@pytest.mark.parametrize("case", ["table4-1", "zeta0", "overdamped"])
def test_english_has_no_japanese(case):
    md = equations_markdown(Bundle.of(CASES[case]), "en")
    assert not re.search(r"[\u3040-\u30ff\u4e00-\u9fff]", md)


def test_every_string_has_both_languages():
    keys = [key for key in TEXT if key.startswith("eq_")]
    assert len(keys) > 50
    for key in keys:
        pair = TEXT[key]
        assert len(pair) == 2 and all(p.strip() for p in pair), key
        assert pair[0] != pair[1] or not re.search(r"[A-Za-z]{3,}", pair[0]), key
    for key, e in ERRATA.items():
        assert e.label in keys and e.why in keys, key
