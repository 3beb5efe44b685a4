"""TeX → MathML Core (latex2mathml): every equation the app shows, drawn by the browser.

The Equations tab, the errata list at the foot of the page and the offline HTML report
show their TeX as MathML, which Chromium, Firefox and Safari draw natively: no script, no
font download. :func:`mathml` gives the markup (the report), :func:`mathml_tree` the same
elements as nested lists (the tab's and the errata list's stores, drawn by clientside
callbacks, assets/mathml.js, with the DOM's own functions). The TeX is written in forms
latex2mathml reads as the paper writes them (the notes of suspdash/ui/equations.py).
"""

from __future__ import annotations

from functools import lru_cache
from html import unescape
from xml.etree.ElementTree import Element

from latex2mathml.converter import convert, convert_to_element

__all__ = ["mathml", "mathml_tree"]

#: The namespace latex2mathml writes on <math>; the page's elements get it from their tag.
MATHML_NS = "http://www.w3.org/1998/Math/MathML"


def mathml(tex: str, display: str = "inline") -> str:
    """``tex`` as one ``<math>`` element (markup); ``display``: "inline" or "block"."""
    return convert(tex, display=display)


def _tree(el: Element) -> list:
    # latex2mathml's elements hold characters as references ("&#x003C9;" for ω), which
    # its convert() writes into the markup as they are: as text they are decoded here
    attrs = {k: v for k, v in el.attrib.items() if k != "xmlns"}
    out: list = [el.tag, attrs]
    if el.text:
        out.append(unescape(el.text))
    for child in el:
        out.append(_tree(child))
        if child.tail:
            out.append(unescape(child.tail))
    return out


@lru_cache(maxsize=256)
def _cached_tree(tex: str, display: str) -> tuple:
    return tuple(_tree(convert_to_element(tex, display=display)))


def mathml_tree(tex: str, display: str = "inline") -> list:
    """The elements of :func:`mathml` as ``[tag, {attribute: value}, *children]``, each
    child a string (text, its characters as such) or such a list; no ``xmlns`` (a <math>
    made by its tag has it)."""
    return list(_cached_tree(tex, display))
