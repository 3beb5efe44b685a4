"""The production server in a real browser: gunicorn with gunicorn.conf.py, Basic auth on.

gunicorn runs as a subprocess on a free 127.0.0.1 port with SUSPDASH_AUTH_USERS set,
as a team would run it, with the Docker image's command (``harness.server``).
Plain HTTP checks the authentication; then Chromium, logged in through
``http_credentials``, uses every control (each slider by keyboard, the Z input, the
regulator checkbox, each preset button) under the app's Content-Security-Policy, and no
CSP violation, console error or failed request may happen.
"""

from __future__ import annotations

import json
import re
import secrets

import pytest

from harness.chromium import record
from harness.dash_client import fetch
from harness.server import Gunicorn
from suspdash.ui.urlstate import PRESETS, defaults, encode_query

pytestmark = pytest.mark.server   # the two Chromium tests are also marked browser

USER = "team"
PASSWORD = secrets.token_urlsafe(16)
SLIDERS = ("slider-zeta", "slider-m", "slider-fn", "slider-ba", "slider-fin")
TIMEOUT_MS = 15_000

# Registered before any script of the page runs: every CSP violation is kept in window.__csp.
_CSP_LISTENER = """
window.__csp = [];
document.addEventListener('securitypolicyviolation', (e) => {
  window.__csp.push(e.violatedDirective + ' blocked ' + (e.blockedURI || 'inline')
                    + ' at ' + e.sourceFile + ':' + e.lineNumber + ' ' + (e.sample || ''));
});
"""


def _get(url: str, auth: tuple[str, str] | None = None):
    """(status, headers) of a GET, no proxy, optional Basic auth."""
    status, headers, _ = fetch(url, auth=auth, timeout=10)
    return status, headers


@pytest.fixture(scope="module")
def prod_server():
    """Base URL of the image's gunicorn command with Basic auth on."""
    env = {"SUSPDASH_LOG_LEVEL": "warning",
           "SUSPDASH_AUTH_USERS": f"{USER}:{PASSWORD},other:{secrets.token_urlsafe(16)}",
           "SUSPDASH_SECRET_KEY": secrets.token_hex(32)}
    with Gunicorn(env, workers=2, threads=4) as server:
        yield server.base
    code, text = server.returncode, server.final_log   # stopped by SIGTERM: graceful
    assert code == 0, f"gunicorn exited with {code} on SIGTERM:\n{text}"
    assert "Traceback" not in text, text


def test_basic_auth_over_plain_http(prod_server):
    status, headers = _get(prod_server + "/")
    assert status == 401, status
    assert "basic" in (headers.get("WWW-Authenticate") or "").lower()
    assert _get(prod_server + "/", (USER, PASSWORD + "x"))[0] == 401
    assert _get(prod_server + "/", ("nobody", PASSWORD))[0] == 401
    assert _get(prod_server + "/health")[0] == 200   # public, for the health check
    status, headers = _get(prod_server + "/", (USER, PASSWORD))
    assert status == 200
    assert "script-src 'self' 'sha256-" in headers["Content-Security-Policy"]


def _post(url: str, body: dict) -> int:
    return fetch(url, body=json.dumps(body).encode(), timeout=10,
                 headers={"Content-Type": "application/json"})[0]


def test_only_health_is_public(prod_server):
    """Nothing but the health endpoint answers without credentials: not Dash's layout or
    callback map, and no callback, whatever its body claims (dash-auth lets a callback
    through whose inputs hold a pathname matching a public route)."""
    for path in ("/_dash-layout", "/_dash-dependencies", "/assets/style.css"):
        assert _get(prod_server + path)[0] == 401, path
    inputs = [{"id": "url", "property": "search", "value": ""}]
    body = {"output": "..url.search..", "outputs": [{"id": "url", "property": "search"}],
            "inputs": inputs, "changedPropIds": [], "state": []}
    assert _post(prod_server + "/_dash-update-component", body) == 401
    inputs[0] = {"id": "url", "property": "pathname", "value": "/health"}
    assert _post(prod_server + "/_dash-update-component", body) == 401, \
        "a callback forged with pathname=/health ran without credentials"


@pytest.mark.browser
def test_browser_without_credentials_is_refused(browser, prod_server):
    """Headless Chromium cannot ask for a password: the page does not open."""
    from playwright.sync_api import Error

    context = browser.new_context()
    try:
        page = context.new_page()
        try:
            status = page.goto(prod_server + "/").status
        except Error as err:   # Chromium gives up on the 401 it cannot answer
            assert "ERR_INVALID_AUTH_CREDENTIALS" in str(err), err
        else:
            assert status == 401, status
        assert page.locator("#readout-tables").count() == 0
    finally:
        context.close()


@pytest.mark.browser
def test_every_control_under_csp_and_auth(browser, prod_server):
    context = browser.new_context(viewport={"width": 1280, "height": 720},
                                  http_credentials={"username": USER, "password": PASSWORD})
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_CSP_LISTENER)
    page = context.new_page()
    problems = record(page).problems
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    from playwright.sync_api import expect

    readouts = page.locator("#readout-tables")

    def act(what: str, action, url_pattern=None) -> None:
        """Do ``action``, then wait until the link and the readouts both followed it."""
        url, text = page.url, readouts.inner_text()
        action()
        if url_pattern is not None:
            expect(page, what).to_have_url(url_pattern)
        else:
            expect(page, what).not_to_have_url(url)
        expect(readouts, what).not_to_have_text(text)

    try:
        response = page.goto(prod_server + "/")
        assert response.status == 200
        assert "script-src 'self' 'sha256-" in response.headers["content-security-policy"]
        expect(readouts, "the first render (plots and readouts) never arrived").to_contain_text(
            "k₁")
        expect(page).to_have_url(re.compile(re.escape(encode_query(defaults())) + "$"))

        for sid in SLIDERS:
            thumb = page.locator(f"#{sid} [role=slider]")
            before = float(thumb.get_attribute("aria-valuenow"))

            def press(thumb=thumb):
                thumb.focus()
                page.keyboard.press("ArrowRight")

            act(sid, press)
            assert float(thumb.get_attribute("aria-valuenow")) > before, sid

        z = page.locator("#input-Z")

        def set_z():
            z.fill("12.5")
            z.press("Enter")

        act("Z input", set_z, re.compile(r"[?&]Z=12\.5(&|$)"))

        toggle = page.locator("#toggle-control input[type=checkbox]")
        act("regulator off", toggle.click, re.compile(r"[?&]ba=0(&|$)"))
        expect(toggle).not_to_be_checked()
        act("regulator on", toggle.click, re.compile(r"[?&]ba=(?!0(&|$))"))
        expect(toggle).to_be_checked()

        for name in [*PRESETS, "Defaults"]:
            query = encode_query(PRESETS.get(name, defaults()))
            act(name, page.get_by_role("button", name=name, exact=True).click,
                re.compile(re.escape(query) + "$"))

        # the sweep animation runs and stops
        button = page.locator("#sweep-button")
        url = page.url
        button.click()
        expect(page, "the sweep never moved the link").not_to_have_url(url)
        button.click()
        expect(button).to_have_attribute("aria-pressed", "false")

        # language, the paper figures and the equations (MathML) under the CSP
        act("日本語", page.locator("#lang-switch input[value=ja]").check,
            re.compile(r"[?&]lang=ja(&|$)"))
        page.locator("#tab-paper").click()
        expect(page).to_have_url(re.compile(r"[?&]view=paper(&|$)"))
        page.wait_for_function("""() => Array.from(document.querySelectorAll(
            '.paper .js-plotly-plot')).filter((gd) => gd._fullData && gd._fullData.length)
            .length === 14""")
        page.locator("#tab-equations").click()
        expect(page.locator("#equations math").first).to_be_visible()
        page.locator("#tab-live").click()
        expect(page.locator("#graph-locus .main-svg").first).to_be_visible()

        # the three downloads
        for kind, suffix in (("csv", ".zip"), ("json", ".json"), ("html", ".html")):
            with page.expect_download() as info:
                page.locator(f"button[id*='\"index\":\"{kind}\"']").click()
            assert info.value.suggested_filename.endswith(suffix), kind
            assert info.value.failure() is None, kind

        # A violation is reported by a task queued after the code that caused it, in
        # order: an inline script without a listed hash, added last, is reported after
        # every earlier violation, and its console error after every earlier message.
        with page.expect_console_message(
                lambda m: m.type == "error" and "Content Security Policy" in m.text) as refused:
            page.evaluate("""() => { const s = document.createElement('script');
                                     s.textContent = 'window.__ran = true';
                                     document.head.appendChild(s); }""")
        try:
            page.wait_for_function("() => window.__csp.length > 0", timeout=5000)
        except PlaywrightTimeout:
            pytest.fail("the CSP listener saw nothing of an inline script without a hash")
        *violations, last = page.evaluate("() => window.__csp")
        assert violations == [], "CSP violations:\n" + "\n".join(violations)
        assert last.startswith("script-src") and " inline " in last, last
        assert page.evaluate("() => window.__ran === undefined"), "an inline script ran"
        rest = list(problems)
        rest.remove(next(p for p in rest if refused.value.text in p))
        assert rest == [], "the browser console was not clean:\n" + "\n".join(rest)
    finally:
        context.close()
