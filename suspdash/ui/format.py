"""Numbers as people read them: 4 significant digits, 1.23×10⁵, ∞."""

from __future__ import annotations

import functools
import math

import numpy as np

_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


@functools.lru_cache(maxsize=4096)
def fmt(x: float, digits: int = 4) -> str:
    """A readable number: 4 significant digits, powers of ten as 1.23×10⁵, ∞ for inf.
    Memoised (a pure function): a step formats about 50 numbers, most as before."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if x == 0:
        return "0"
    exp = math.floor(math.log10(abs(x)))
    if -3 <= exp < 5:
        return f"{x:.{max(digits, exp + 1)}g}".replace("-", "−")
    # from the decimal text, not x / 10**exp (10**−324 is 0: a denormal divided by zero)
    mant, _, e = f"{x:.{digits - 1}e}".partition("e")
    text = mant.rstrip("0").rstrip(".") if "." in mant else mant
    return f"{text}×10{str(int(e)).translate(_SUP)}".replace("-", "−")


def fmt_exact(x: float) -> str:
    """:func:`fmt`'s notation with every digit kept: the shortest text that reads back as
    the same float, powers of ten as 1.0232929922807537×10⁵ (an export's header states
    its parameters this way; its values stay machine-readable)."""
    x = float(x)
    if not math.isfinite(x) or x == 0:
        return fmt(x)
    exp = math.floor(math.log10(abs(x)))
    if -3 <= exp < 5:
        text = np.format_float_positional(x, unique=True, trim="-")
    else:
        mant, e = np.format_float_scientific(x, unique=True, trim="-").split("e")
        text = f"{mant}×10{str(int(e)).translate(_SUP)}"
    return text.replace("-", "−")


def fmt_pole(z: complex) -> str:
    re, im = fmt(z.real), fmt(abs(z.imag))
    if z.imag == 0:
        return re
    return f"{re} {'+' if z.imag > 0 else '−'} {im}i"
