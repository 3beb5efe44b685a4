"""A class follows the teacher, in real headless Chromium: a teacher and two students, each
in a browser context of its own (nothing shared but the server).

The students follow b/a, ζ, a preset, a tab switch and a Design setting, their plots
checked against the core, each in its own language; a student who moves m stops
following (the page says so) and "Follow the teacher" brings them back; a join link with
extra words (teacher=1, role=teacher, a token) stays a follower and cannot move anyone;
the teacher lets the class explore and brings it back, and ends the class (the students
keep the last state as an ordinary link). The same across two servers sharing one
redis-server, and with that Redis stopped both pages go on stepping, say that class sync
is unavailable, and no request gets 5xx.
"""

from __future__ import annotations

import contextlib
import time
from urllib.parse import parse_qsl

import pytest
from playwright.sync_api import expect

from harness.nginx import access_log
from harness.redis import RedisServer
from harness.replicas import Replicas
from harness.server import serve_in_thread
from suspdash.ui import ids
from suspdash.ui.i18n import tr
from suspdash.ui.urlstate import PRESETS
from tests.browser import (
    _PENDING_JS,
    TIMEOUT_MS,
    assert_console_clean,
    open_app,
    recorded_page,
    search,
    wait_for_idle,
    wait_for_view,
)
from tests.test_browser import check_accel, check_all, check_kappa, check_locus, press, url_params
from tests.test_browser_a11y import axe_violations
from tests.test_browser_family import record, wait_for_family

pytestmark = [pytest.mark.browser]

#: What each page keeps its own (the student's language, presentation mode).
OWN = ("lang", "present")


def state(query: str) -> dict:
    """A link's fields but the page's own: what a follower shares with the teacher."""
    return {k: v for k, v in parse_qsl(query.lstrip("?"), keep_blank_values=True)
            if k not in OWN}


@contextlib.contextmanager
def person(browser, viewport=None, bypass_csp: bool = False):
    """A page in a browser context of its own (its own sessionStorage and cache);
    ``bypass_csp`` lets axe be injected."""
    context = browser.new_context(viewport=viewport or {"width": 1280, "height": 720},
                                  bypass_csp=bypass_csp)
    context.set_default_timeout(TIMEOUT_MS)
    context.add_init_script(_PENDING_JS)
    try:
        with recorded_page(context) as pg:
            pg.statuses = []
            pg.on("response", lambda r, pg=pg: pg.statuses.append((r.status, r.url)))
            yield pg
    finally:
        context.close()


def panel_in(pg, *states: str) -> None:
    """Until the class panel shows one of ``states`` (s-following, s-left, …)."""
    pg.wait_for_function(
        "(states) => { const p = document.getElementById('class-panel');"
        " return !!p && states.some((s) => p.className.split(' ').includes('s-' + s)); }",
        arg=list(states))


def follows(pg, teacher_query: str) -> None:
    """Until ``pg`` shows the teacher's state (its own language kept)."""
    pg.wait_for_function(
        "([want, own]) => { const p = new URLSearchParams(window.location.search);"
        " own.forEach((k) => p.delete(k)); return p.toString() === want; }",
        arg=[_without_own(teacher_query), list(OWN)])


def _without_own(query: str) -> str:
    return "&".join(f"{k}={v}" for k, v in parse_qsl(query.lstrip("?"), keep_blank_values=True)
                    if k not in OWN)


def next_polls(pg, n: int = 2) -> None:
    """Until the page has polled its class ``n`` more times (it has seen the room now)."""
    for _ in range(n):
        pg.wait_for_event("response", predicate=lambda r: "/_class/" in r.url)


def start_class(teacher, base: str, query: str = "") -> str:
    open_app(teacher, base, query)
    teacher.click("#" + ids.CLASS_START)
    panel_in(teacher, "teacher")
    teacher.wait_for_function("() => document.getElementById('class-code').innerText.length"
                              " === 6 && document.getElementById('class-qr').naturalWidth > 0")
    link = teacher.inner_text("#" + ids.CLASS_LINK)
    code = teacher.inner_text("#" + ids.CLASS_CODE)
    assert link.endswith("?class=" + code), link
    return link


def join(pg, link: str, extra: str = "") -> None:
    pg.goto(link + extra)
    panel_in(pg, "following")


def check_drawn(pg, p: dict) -> None:
    """The plots (and, on an English page, the readouts) agree with the core for ``p``."""
    if "lang=ja" in search(pg):
        for check in (check_locus, check_kappa, check_accel):
            check(pg, p)
    else:
        check_all(pg, p)


def no_server_errors(*pages) -> None:
    errors = [(s, u) for pg in pages for s, u in pg.statuses if s >= 500]
    assert not errors, errors


def teacher_steps(teacher, students, step) -> str:
    """``step`` on the teacher's page; until every student shows the new state; the
    teacher's query."""
    query = step()
    for pg in students:
        follows(pg, query)
    return query


def test_two_students_follow_the_teacher(browser, live_server):
    with person(browser) as teacher, person(browser, {"width": 390, "height": 844}) as ana, \
            person(browser) as ben:
        link = start_class(teacher, live_server)
        join(ana, link, "&lang=ja")
        # extra words in the join link: still a follower, who can move nobody
        join(ben, link, "&teacher=1&role=teacher&token=" + "A" * 43)
        follows(ana, search(teacher))
        follows(ben, search(teacher))
        teacher.wait_for_function("() => document.getElementById('class-count')"
                                  ".innerText === '2'")

        # b/a, ζ, a preset and a tab: each student draws what the core computes
        for slider in (ids.SLIDER_BA, ids.SLIDER_ZETA):
            query = teacher_steps(teacher, (ana, ben), lambda s=slider: press(teacher, s))
            for pg in (ana, ben):
                check_drawn(pg, url_params(search(pg)))
        preset = "Fig. 4-3"
        query = teacher_steps(teacher, (ana, ben), lambda: (
            teacher.get_by_role("button", name=preset, exact=True).click(),
            teacher.wait_for_function("() => window.location.search.includes('fin=1&')"),
            search(teacher))[-1])
        for pg in (ana, ben):
            check_drawn(pg, PRESETS[preset])
        assert "lang=ja" in search(ana) and ana.evaluate("document.documentElement.lang") == "ja"
        assert ana.inner_text("#" + ids.CLASS_PANEL).count(tr("ja", "class_following")) == 1

        teacher_steps(teacher, (ana, ben), lambda: (
            teacher.click("#" + ids.TAB_EQUATIONS),
            teacher.wait_for_function("() => window.location.search.includes('view=equations')"),
            search(teacher))[-1])
        for pg in (ana, ben):
            wait_for_view(pg, "equations")
        # the Design tab, and a setting of it: the students' tab shows the teacher's
        teacher_steps(teacher, (ana, ben), lambda: (
            teacher.click("#" + ids.TAB_DESIGN), wait_for_view(teacher, "design"),
            teacher.locator("#" + ids.INPUT_ZETA_MIN).fill("0.6"),
            teacher.locator("#" + ids.INPUT_ZETA_MIN).press("Enter"),
            teacher.wait_for_function("() => window.location.search.includes('zmin=0.6')"),
            search(teacher))[-1])
        for pg in (ana, ben):
            wait_for_view(pg, "design")
            expect(pg.locator("#" + ids.INPUT_ZETA_MIN)).to_have_value("0.6")
        teacher_steps(teacher, (ana, ben), lambda: (
            teacher.click("#" + ids.TAB_LIVE),
            teacher.wait_for_function("() => !window.location.search.includes('view=')"),
            search(teacher))[-1])

        # Ben moves m: he no longer follows, and the page says so; the teacher and Ana
        # are not moved
        before = search(teacher)
        press(ben, ids.SLIDER_M)
        panel_in(ben, "left")
        assert tr("en", "class_left") in ben.inner_text("#" + ids.CLASS_PANEL)
        next_polls(teacher)
        assert search(teacher) == before and state(search(ana)) == state(before)
        # nor can his page write: it holds no secret
        assert ben.evaluate("() => window.sessionStorage.length") == 0
        code = link.rsplit("=", 1)[1]
        refused = ben.context.request.post(
            f"{live_server}/_class/{code}", data={"state": "?m=2000"},
            headers={"X-Class-Secret": "A" * 43})
        assert refused.status == 403
        assert state(teacher.context.request.get(f"{live_server}/_class/{code}")
                     .json()["state"]) == state(before)
        query = teacher_steps(teacher, (ana,), lambda: press(teacher, ids.SLIDER_ZETA))
        next_polls(ben)
        assert state(search(ben)) != state(query)
        ben.click("#" + ids.CLASS_FOLLOW)
        follows(ben, query)
        panel_in(ben, "following")
        check_all(ben, url_params(search(ben)))

        # the class explores: a student's move is theirs; brought back, all follow again
        teacher.click("#" + ids.CLASS_EXPLORE)
        panel_in(ana, "explore")
        panel_in(ben, "explore")
        press(ana, ids.SLIDER_M)
        teacher.click("#" + ids.CLASS_GATHER)
        for pg in (ana, ben):
            follows(pg, query)
            panel_in(pg, "following")

        # the class ends: each keeps the last state as an ordinary link
        teacher.click("#" + ids.CLASS_END)
        panel_in(teacher, "idle")
        for pg in (ana, ben):
            panel_in(pg, "ended")
            assert "class=" not in search(pg) and state(search(pg)) == state(query)
        for pg in (teacher, ana, ben):
            assert_console_clean(pg)
        no_server_errors(teacher, ana, ben)


def test_an_answer_that_comes_late_never_brings_an_ended_class_back(browser, live_server):
    """The teacher presses Gather, then End; the server answers both in turn, but End's
    answer reaches the page first: the class ends, and Gather's late answer leaves the
    panel as End left it."""
    with person(browser) as teacher:
        start_class(teacher, live_server)
        teacher.click("#" + ids.CLASS_EXPLORE)
        panel_in(teacher, "exploring")
        held = []    # Gather's request answered by the server, its answer held back

        def hold_gather(route):
            if route.request.method == "POST" and "gather" in (route.request.post_data or ""):
                held.append((route, route.fetch()))
            else:
                route.fallback()
        teacher.route("**/_class/*", hold_gather)
        teacher.click("#" + ids.CLASS_GATHER)
        deadline = time.monotonic() + TIMEOUT_MS / 1000
        while not held:            # Playwright hands the route over during a call
            assert time.monotonic() < deadline, "Gather sent no request"
            teacher.evaluate("0")
        teacher.click("#" + ids.CLASS_END)
        panel_in(teacher, "idle")
        route, answer = held[0]
        with teacher.expect_response(lambda r: r.request.method == "POST"
                                     and "gather" in (r.request.post_data or "")):
            route.fulfill(response=answer)
        wait_for_idle(teacher)
        assert "s-idle" in teacher.locator("#" + ids.CLASS_PANEL).get_attribute("class")
        assert_console_clean(teacher)


@contextlib.contextmanager
def served_on(redis_url: str):
    from app import create_app
    from suspdash.ui.serving import Settings

    app = create_app(Settings(redis_url=redis_url, secret_key="k"))
    with serve_in_thread(app.server) as base:
        yield base


def test_two_servers_share_one_redis_and_go_on_without_it(browser):
    """The teacher on one server, a student who types the code on another; then Redis
    stops."""
    with RedisServer() as redis, served_on(redis.url) as one, served_on(redis.url) as two, \
            person(browser) as teacher, person(browser) as student:
        link = start_class(teacher, one)
        code = link.rsplit("=", 1)[1]
        open_app(student, two)                         # the other server: the code typed
        student.locator("#" + ids.CLASS_JOIN_CODE).fill(f"{code[:3].lower()}-{code[3:]}")
        student.click("#" + ids.CLASS_JOIN)
        panel_in(student, "following")
        follows(student, search(teacher))
        query = teacher_steps(teacher, (student,), lambda: press(teacher, ids.SLIDER_ZETA))
        check_all(student, url_params(query))

        redis.stop()
        # both pages still step (the teacher's and the student's own plots are right)
        # and say that class sync is unavailable
        for pg in (teacher, student):
            query = press(pg, ids.SLIDER_FIN)
            check_all(pg, url_params(query))
            panel_in(pg, "unavailable")
            assert tr("en", "class_unavailable") in pg.inner_text("#" + ids.CLASS_PANEL)
        for pg in (teacher, student):
            assert_console_clean(pg)
        no_server_errors(teacher, student)


def test_the_class_panel_meets_wcag_aa_for_the_teacher_and_a_student(browser, live_server):
    """axe on the teacher's panel (presentation mode, Japanese: the code and the QR code
    shown, then hidden) and on a student's phone (following, then no longer)."""
    with person(browser, bypass_csp=True) as teacher, \
            person(browser, {"width": 390, "height": 844}, bypass_csp=True) as student:
        link = start_class(teacher, live_server, "?lang=ja&present=1")
        assert axe_violations(teacher) == []
        teacher.click("#" + ids.CLASS_FOLD)
        panel_in(teacher, "folded")
        assert axe_violations(teacher) == []
        join(student, link)
        follows(student, search(teacher))
        assert axe_violations(student) == []
        press(student, ids.SLIDER_BA)
        panel_in(student, "left")
        assert axe_violations(student) == []
        for pg in (teacher, student):
            assert_console_clean(pg)



def callback_bodies(pg) -> list[str]:
    """The body of each callback request ``pg`` sends from now on."""
    sent: list[str] = []
    pg.on("request", lambda r: sent.append(r.post_data) if r.method == "POST"
          and "/_dash-update-component" in r.url else None)
    return sent


def test_behind_nginx_the_followers_of_one_state_are_answered_once(browser):
    """Through the shipped nginx to two replicas sharing one Redis: the students' pages
    send the same callbacks for the teacher's state, and nginx gives the one that asks
    second the answer it gave the first (its access log says HIT); both draw the
    teacher's state right."""
    with RedisServer() as redis, Replicas(2, redis_url=redis.url) as replicas, \
            person(browser) as teacher, person(browser) as ana, person(browser) as ben:
        link = start_class(teacher, f"http://127.0.0.1:{replicas.nginx.port}")
        calls = {}
        for pg in (ana, ben):
            calls[pg] = record(pg)
            join(pg, link)
            follows(pg, search(teacher))
            wait_for_family(pg, calls[pg])
        sent = {pg: callback_bodies(pg) for pg in (ana, ben)}
        before = len(access_log(replicas.nginx.access_log_text()))
        calls = {pg: record(pg) for pg in (ana, ben)}
        query = teacher_steps(teacher, (ana, ben), lambda: press(teacher, ids.SLIDER_ZETA))
        for pg in (ana, ben):   # the live callback, then the b/a family of the new state
            wait_for_family(pg, calls[pg])
            check_all(pg, url_params(query))
        # for the teacher's state, the same bytes from both pages: the live callback and
        # the b/a family (a page whose poll also caught a state the teacher passed
        # through sent that one's callbacks too)
        for asks in ('"output":"family-store.data"', '"output":"..graph-locus.figure'):
            last = [[b for b in sent[pg] if b.startswith("{" + asks)][-1:] for pg in (ana, ben)]
            assert last[0] and last[0] == last[1], (asks, sent)
        common = set(sent[ana]) & set(sent[ben])
        shared = [x.cache for x in access_log(replicas.nginx.access_log_text())[before:]
                  if x.method == "POST" and "/_dash-update-component" in x.path]
        # each request both pages sent reached a replica once: the one asking second got
        # nginx's answer to the first
        assert len(common) >= 2 and shared.count("HIT") >= len(common), (shared, sent)
        for pg in (teacher, ana, ben):
            assert_console_clean(pg)
        no_server_errors(teacher, ana, ben)
