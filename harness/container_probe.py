"""The HTTP checks of a running suspdash container (scripts/container_check.sh).

    CHECK_USER=ci CHECK_PASSWORD=... python -m harness.container_probe \\
        [--prefix /suspdash/] [--counts FILE] http://127.0.0.1:PORT

Without ``--prefix``: the container of users from a mounted file. The health endpoint is
public and nothing else is (a missing, wrong or unknown user's password is refused, also
for a callback whose input is forged as ``pathname=/health``); the page's security
headers; no Dash dev tools; compressed assets; a bad callback request refused without a
traceback; 413 on a 300 kB body; and the first render and two slider moves (a callback
built as the browser builds it) whose readouts agree with ``suspdash.regulate``.

With ``--prefix``: the container served under a URL prefix, its users from
SUSPDASH_AUTH_USERS as a werkzeug hash: the health endpoint under the prefix is public,
the page needs the password and is served under the prefix, nothing is outside it.

Each check prints one ``ok``/``FAIL`` line. ``--counts FILE`` gets "checks failures" (also
when a check stops with an error). The exit status is 1 if a check failed, 2 if the
checks stopped with an error. The credentials come from the environment, never the
command line.
"""

from __future__ import annotations

import argparse
import http.client
import json
import math
import os
import re
import sys
import time
import traceback

from harness.dash_client import (
    UPDATE_PATH,
    Page,
    apply_response,
    basic_auth,
    config,
    fetch,
    post_oversized,
)
from suspdash import Suspension, regulate


class Probe:
    """The container under test, a check counter, and requests that never raise (every
    answer, or its absence, is a check result)."""

    def __init__(self, url: str, user: str, password: str) -> None:
        self.url, self.user, self.password = url.rstrip("/"), user, password
        self.auth = (user, password)
        self.checks = self.fails = 0

    def ok(self, cond, what: str):
        print(f"[container-check] {'ok  ' if cond else 'FAIL'} - {what}", flush=True)
        self.checks += 1
        self.fails += not cond
        return cond

    def fetch(self, path: str, auth=True, body: bytes | None = None, headers=None):
        """(status, headers, body); the status is a text when nothing answered.

        ``auth``: True for the right credentials, None for none, or (user, password)."""
        headers = dict(headers or {})
        if body is not None:
            headers.setdefault("Content-Type", "application/json")
        try:
            return fetch(self.url + path, body=body, headers=headers,
                         auth=self.auth if auth is True else auth)
        except (OSError, http.client.HTTPException) as err:
            return f"no response ({err})", {}, b""


# ------------------------------------------------------------------------- reading readouts

SUP = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def number(text: str) -> float:
    """The first number in a readout: 5365, −1.5, 1.234×10⁵ or 1.234e5."""
    m = re.search(r"([−-]?[0-9.]+)(?:×10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)|[eE]([+-]?[0-9]+))?", text)
    exp = (m.group(2) or "").translate(SUP) or m.group(3) or "0"
    return float(m.group(1).replace("−", "-")) * 10.0 ** int(exp)


def rows(data) -> dict:
    """label -> first value cell of every row of the readout tables' data (the
    ``readouts`` component's ``data``: tables of [label, value cells, unit] rows)."""
    return {row[0]: row[1][0] for table in data for row in table["rows"] if row[1]}


def compare(p: Probe, resp: dict, m, f_n, zeta, ba, what: str, base=None) -> None:
    """The readouts of a reply (their whole data, each time) and the b/a label against
    suspdash.regulate; ``base``: the first render's readouts, when this is a later step."""
    r = regulate(Suspension(m=m, f_n=f_n, zeta=zeta), ba=ba)
    table = rows(resp["readouts"]["data"])
    shown = {k.split(" ")[0]: v for k, v in table.items()}
    for name, expected in (("k₁", r.k1), ("k₂", r.k2), ("f_q", r.f_q), ("ζ_q", r.zeta_q)):
        got = number(shown[name])
        p.ok(math.isclose(got, float(expected), rel_tol=1e-3),
             f"{what}: readout {name} = {shown[name]}; suspdash.regulate gives "
             f"{float(expected):.6g}")
    if "ba-value" not in resp:    # a step that left b/a resends no label
        p.ok(base is not None, f"{what}: b/a label kept (b/a unchanged)")
        return
    label = resp["ba-value"]["children"]
    p.ok(math.isclose(number(label), ba, rel_tol=1e-3),
         f"{what}: b/a label '{label}' (b/a = {ba:.6g})")


# ----------------------------------------------------------------------------- the checks

def check_container(p: Probe) -> None:
    # --- auth and health
    s, h, _ = p.fetch("/health", auth=None)
    p.ok(s == 200, f"GET /health without credentials: {s} (public)")
    s, h, _ = p.fetch("/", auth=None)
    p.ok(s == 401 and "basic" in (h.get("WWW-Authenticate") or "").lower(),
         f"GET / without credentials: {s}, WWW-Authenticate: {h.get('WWW-Authenticate')}")
    s, _, _ = p.fetch("/", auth=(p.user, p.password + "x"))
    p.ok(s == 401, f"GET / with a wrong password: {s}")
    s, _, _ = p.fetch("/", auth=("nobody", p.password))
    p.ok(s == 401, f"GET / as an unknown user: {s}")
    s, _, _ = p.fetch("/_dash-layout", auth=None)
    p.ok(s == 401, f"GET /_dash-layout without credentials: {s}")
    s, h, page = p.fetch("/")
    html = page.decode()
    p.ok(s == 200 and "react-entry-point" in html,
         f"GET / with the right password: {s}, the Dash page")

    # --- headers, no dev tools, compression
    csp = h.get("Content-Security-Policy", "")
    p.ok("script-src 'self' 'sha256-" in csp and "unsafe-eval" not in csp
         and "frame-ancestors 'none'" in csp,
         "Content-Security-Policy: script-src 'self' + hashes, no unsafe-eval, "
         "frame-ancestors 'none'")
    p.ok(h.get("X-Content-Type-Options") == "nosniff" and h.get("X-Frame-Options") == "DENY"
         and h.get("Referrer-Policy") == "same-origin",
         "X-Content-Type-Options nosniff, X-Frame-Options DENY, Referrer-Policy same-origin")
    dash_config = config(html)
    scripts = re.findall(r'<script src="([^"]+)"', html)
    p.ok(dash_config.get("ui") is False and dash_config.get("props_check") is False
         and "hot_reload" not in dash_config and not any(".dev.js" in x for x in scripts),
         "no Dash dev tools: ui/props_check off, no hot reload, production JS bundles")
    big = next((x for x in scripts if "dash_renderer" in x), scripts[0])
    s, h, body = p.fetch(big, headers={"Accept-Encoding": "gzip"})
    p.ok(s == 200 and h.get("Content-Encoding") == "gzip",
         f"compressed response: {big.split('?')[0]} Content-Encoding "
         f"{h.get('Content-Encoding')}, {len(body)} bytes")
    plotly = next((x for x in scripts if "plotly-basic" in x), scripts[0])
    s, h, body = p.fetch(plotly, headers={"Accept-Encoding": "gzip, deflate, br, zstd"})
    p.ok(s == 200 and h.get("Content-Encoding") == "br" and len(body) < 340_000,
         f"precompressed when the image was built: {plotly.split('?')[0]} Content-Encoding "
         f"{h.get('Content-Encoding')}, {len(body)} bytes (Brotli 11)")
    s, h, body = p.fetch(UPDATE_PATH, body=json.dumps({
        "output": "no-such.children", "outputs": {"id": "no-such", "property": "children"},
        "inputs": [], "state": []}).encode())
    text = body.decode(errors="replace")
    p.ok(s >= 400 and "Traceback" not in text and "__debugger__" not in text
         and 'File "' not in text,
         f"a bad callback request: {s}, no traceback or debugger in the body")
    try:
        s = post_oversized(p.url + UPDATE_PATH, 300_000,
                           headers={"Authorization": basic_auth(p.user, p.password)})[0]
    except OSError as err:
        s = f"no response ({err})"
    p.ok(s == 413, f"a 300 kB request body: {s}")

    # --- a slider callback, built like the browser's from the callback map and the layout
    _, _, deps = p.fetch("/_dash-dependencies")
    _, _, layout = p.fetch("/_dash-layout")
    dash_page = Page.from_responses(html, json.loads(layout), json.loads(deps))
    values = dash_page.initial("")
    defaults = {sid: dash_page.props[sid]["value"] for sid in
                ("slider-m", "slider-fn", "slider-zeta", "slider-ba")}

    def call(changed: list[str], override: dict):
        body = dash_page.body(dict(values, **override), changed)
        s, _, raw = p.fetch(dash_page.path, body=json.dumps(body).encode())
        return s, (json.loads(raw) if s == 200 else raw[:300])

    def updated(reply: dict) -> dict:
        """What a reply set: its outputs and the components it set (set_props)."""
        out = dict(reply.get("response") or {})
        for cid, props in (reply.get("sideUpdate") or {}).items():
            out[cid] = {**out.get(cid, {}), **props}
        return out

    m0, fn0, zeta0 = defaults["slider-m"], defaults["slider-fn"], defaults["slider-zeta"]
    ba0 = 10.0 ** defaults["slider-ba"]
    s, first = call([], {})      # the first render: no input changed
    if p.ok(s == 200, f"initial callback (page load): {s}"):
        compare(p, updated(first), m0, fn0, zeta0, ba0, "defaults")
        base = first["response"]["readouts"]["data"]
        apply_response(values, first)   # the link, the view store: as the browser keeps them
        s, resp = call(["slider-m.value"], {"slider-m.value": 1200})
        if p.ok(s == 200, f"slider m → 1200 kg: {s}"):
            resp = updated(resp)
            compare(p, resp, 1200, fn0, zeta0, ba0, "m = 1200 kg", base)
            link = resp["link-store"]["data"]
            p.ok("m=1200" in link, f"link updated: {link}")
        s, resp = call(["slider-ba.value"], {"slider-ba.value": 6.5})
        if p.ok(s == 200, f"slider b/a → 10^6.5: {s}"):
            compare(p, updated(resp), m0, fn0, zeta0, 10.0 ** 6.5, "b/a = 10^6.5", base)

    # --- callbacks need credentials too, whatever the body says
    body = dash_page.body(dash_page.initial(""), [])
    s, _, _ = p.fetch(dash_page.path, auth=None, body=json.dumps(body).encode())
    p.ok(s == 401, f"the callback without credentials: {s}")
    body["inputs"][0] = {"id": "url", "property": "pathname", "value": "/health"}
    s, _, _ = p.fetch(dash_page.path, auth=None, body=json.dumps(body).encode())
    p.ok(s == 401, f"the callback without credentials, an input forged as pathname=/health: {s}")


def check_prefix(p: Probe, prefix: str) -> None:
    def get(path, auth=None):
        s, _, body = p.fetch(path, auth=auth)
        return s, body.decode(errors="replace")

    health = prefix + "health"
    deadline = time.monotonic() + 60
    while get(health)[0] != 200 and time.monotonic() < deadline:
        time.sleep(0.5)
    p.ok(get(health)[0] == 200, f"GET {health} without credentials: 200")
    p.ok(get(prefix)[0] == 401, f"GET {prefix} without credentials: {get(prefix)[0]}")
    p.ok(get(prefix, (p.user, p.password + "x"))[0] == 401,
         f"GET {prefix} with a wrong password: 401")
    s, html = get(prefix, p.auth)
    escaped = prefix.replace("/", "\\u002f")
    p.ok(s == 200 and f'"url_base_pathname":"{escaped}"' in html,
         f"GET {prefix} with the right password (checked against the hash): {s}, served "
         "under the prefix")
    p.ok(get(prefix + "_dash-layout", p.auth)[0] == 200, f"GET {prefix}_dash-layout: 200")
    p.ok(get("/", p.auth)[0] == 404 and get("/health", p.auth)[0] == 404,
         "nothing is served outside the prefix: / and /health are 404")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("url", help="the container, e.g. http://127.0.0.1:8050")
    ap.add_argument("--prefix", help="the URL prefix it serves under (the prefix checks)")
    ap.add_argument("--counts", help='a file to write "checks failures" to')
    args = ap.parse_args(argv)
    p = Probe(args.url, os.environ["CHECK_USER"], os.environ["CHECK_PASSWORD"])
    status = 0
    try:
        if args.prefix:
            check_prefix(p, "/" + args.prefix.strip("/") + "/")
        else:
            check_container(p)
    except Exception:   # a check that cannot go on: said, counted by the caller
        traceback.print_exc()
        status = 2
    finally:
        if args.counts:
            with open(args.counts, "w") as f:
                f.write(f"{p.checks} {p.fails}\n")
    return status or (1 if p.fails else 0)


if __name__ == "__main__":
    sys.exit(main())
