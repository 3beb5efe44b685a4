"""Replicas behind the shipped nginx stopped under load: 50 students at 5 Hz through nginx
(deploy/nginx.conf, ports and paths adapted) to 3 production servers.

- SIGTERM to replica 0's master (``docker stop``, a rolling update, a scale-down) while it
  is computing: it finishes what it has and exits; no user sees a request fail.
- SIGKILL to replica 0, master and workers (its container dying, out of memory), while it
  is computing, then started again 2 s later: the users lose at most the requests it held
  at the kill (an answer it had begun is cut: nginx has passed its head on and cannot
  send it elsewhere); it is out of rotation while down and answers again within 10 s of
  its restart.

And the shipped per-client rate limit, on its own (nginx with no replica behind it).
bench/scale.py runs the same (harness.replicas) longer and with more users.
"""

from __future__ import annotations

import re
import signal
import socket
import time

import pytest

from harness.nginx import SHIPPED, LogLine, Nginx
from harness.replicas import CLOCK_SLACK, ScaleRun, run_scale
from harness.server import Gunicorn, free_port
from suspdash.ui import classroom

USERS, RATE = 50, 5.0
FAULT_AT = 2.5          # [s] after the users' arrival (their pages open, all dragging)
RESTART_AFTER = 2.0     # [s] the killed replica is started again this long after the kill
AFTER = 1.0             # [s] of load after the stopped replica's exit, or its return
BACK_WITHIN = 10.0      # [s] the restarted replica answers again
MAX_LOAD = 25.0         # [s] of load at most (the run ends as soon as the above is seen)
MIN_SHARE = 0.25        # of the two replicas never stopped, while the other was down
OK = {200, 204}         # the app's statuses (204: nothing to redraw)
CALLBACK = "/_dash-update-component"


@pytest.fixture(scope="module")
def term_run():
    return run_scale(USERS, duration=MAX_LOAD, interval=1 / RATE, ramp=1.0, kill_at=FAULT_AT,
                     sig=signal.SIGTERM,
                     until=lambda ev, t: "exit" in ev and t >= ev["exit"] + AFTER)


@pytest.fixture(scope="module")
def killed_run():
    return run_scale(USERS, duration=MAX_LOAD, interval=1 / RATE, ramp=1.0, kill_at=FAULT_AT,
                     restart_at=FAULT_AT + RESTART_AFTER,
                     until=lambda ev, t: "restart failed" in ev
                     or ("back" in ev and t >= ev["back"] + AFTER))


def assert_users_kept_dragging(run) -> None:
    """Every user opened its page and they went on stepping through the fault (as fast as
    the machine lets them: on a loaded one, each waits for its previous answer)."""
    assert not run.failures, run.failures
    after = [s for s in run.window() if s.t0 - run.t0 > run.events["kill"]]
    assert len(after) >= 2 * USERS, len(after)


def noticed(run) -> list[str]:
    """nginx's error-log lines about the stopped replica."""
    return [x for x in run.nginx_errors.splitlines() if run.addresses[0] in x]


# ------------------------------------------------------------------------------------ SIGTERM

@pytest.mark.server
def test_a_replica_stopped_with_sigterm_costs_no_request(term_run):
    run = term_run
    assert run.signal == "SIGTERM" and run.events["busy at the kill"] is True
    assert run.events["exit status"] == 0, run.events      # it finished, not killed
    assert run.t_end - run.t0 >= run.events["exit"] + AFTER - 0.1, (run.events, run.t_end)
    assert_users_kept_dragging(run)
    failed = [(s.kind, s.error, s.retried) for s in run.failed()]
    assert failed == []
    statuses = run.statuses()
    assert set(statuses) <= OK, statuses
    # every request the users sent is one line of nginx's log: nothing bypassed it
    lines, requests = len(run.log), len(run.samples)
    assert lines == requests


@pytest.mark.server
def test_the_stopped_replica_finished_its_requests_and_then_took_none(term_run):
    run = term_run
    held = run.held()
    assert held, "SIGTERM came while replica 0 was computing: it held a request"
    assert all(x.status in OK for x in held), held
    assert run.answered_by_after(run.events["exit"] + CLOCK_SLACK) == []
    # answered by the two others once it was gone
    # (a shared answer nginx gave itself names no replica)
    after = [x for x in run.log if run.t_of(x) > run.events["exit"] + CLOCK_SLACK
             and x.cache != "HIT"]
    assert after and {x.answered_by for x in after} <= set(run.addresses[1:])


# ------------------------------------------------------------------------------------ SIGKILL

@pytest.mark.server
def test_a_replica_killed_costs_at_most_the_requests_it_held(killed_run):
    run = killed_run
    assert run.signal == "SIGKILL" and run.events["busy at the kill"] is True
    assert_users_kept_dragging(run)
    # (a worker computing at the kill may have had its answer sent: then it held none,
    # and no request may fail)
    failed, held = run.failed(), run.held()
    assert len(failed) <= len(held), ([(s.kind, s.error, s.retried) for s in failed],
                                      len(held))
    statuses = run.statuses()
    assert set(statuses) <= OK, statuses
    # one line a request, and one more for each that a user sent again
    assert len(run.log) == len(run.samples) + len(run.retried())


@pytest.mark.server
def test_the_killed_replica_was_down_and_nginx_passed_its_requests_on(killed_run):
    run = killed_run
    address = run.addresses[0]
    kill, restart = run.events["kill"], run.events["restart"]
    assert FAULT_AT <= kill < restart and restart >= FAULT_AT + RESTART_AFTER
    # requests that came while it was down (an answer it gave before can reach a slow
    # reader later)
    while_down = [x for x in run.log if x.answered_by == address
                  and kill + 0.5 < x.began - run.wall0 < restart]
    assert while_down == []
    passed_on = run.passed_on()       # a request tried on the dead replica, answered by another
    assert passed_on >= 1
    assert any("connect() failed" in x or "prematurely closed" in x or "reset by peer" in x
               for x in noticed(run))


@pytest.mark.server
def test_every_replica_answers_its_share(killed_run):
    run = killed_run
    # round-robin: a third each; at least a fifth leaves room for a replica nginx took out
    # of rotation a moment (max_fails=1: one failed attempt takes it out for fail_timeout)
    before = run.shares(0.0, run.events["kill"])
    assert min(before) >= 0.2, before
    shares = run.shares()         # the killed one first (run.addresses[0]), down a while
    assert shares[0] > 0 and min(shares[1:]) >= MIN_SHARE, shares


@pytest.mark.server
def test_the_restarted_replica_answers_again_within_10_s(killed_run):
    back = killed_run.served_again()
    assert back is not None and back <= BACK_WITHIN, (back, killed_run.events)


def test_held_are_the_requests_whose_attempt_at_the_stopped_replica_spans_the_signal():
    a, b = "127.0.0.1:1", "127.0.0.1:2"
    wall0, kill = 1000.0, 2.0          # the signal at t = 2 s

    def line(end: float, *tried: tuple[str, float]) -> LogLine:
        ups, times = zip(*tried, strict=True)
        return LogLine(wall0 + end, "POST", CALLBACK, 200, ups, ("200",) * len(ups), times)

    log = [line(1.95, (a, 0.05)),               # answered before the signal
           line(2.04, (a, 0.06)),               # in flight at it, answered (SIGTERM)
           line(2.10, (a, 0.08), (b, 0.02)),    # in flight at it, passed on
           line(2.30, (a, 0.01), (b, 0.02)),    # sent to it after the signal
           line(2.05, (b, 0.10))]               # the other replica's
    run = ScaleRun(10, 0.2, 5.0, [a, b], [], log, 0.0, wall0, 5.0, 0, 0, [], killed=0,
                   signal="SIGKILL", events={"kill": kill})
    assert run.held() == log[1:3]
    assert run.answered_by_after(kill) == [log[1]]


def pipelined(port: int, n: int, source: str = "127.0.0.1", path: str = "/health",
              headers: str = "") -> tuple[list[int], float]:
    """The statuses of ``n`` GET ``path`` from the address ``source``, pipelined (each
    connection's requests in one write: nginx answers them in order, as fast as it can;
    it closes a client connection after 1000, its keepalive_requests), and the seconds
    taken."""
    request = f"GET {path} HTTP/1.1\r\nHost: test\r\n{headers}\r\n".encode()
    statuses: list[int] = []
    t0 = time.monotonic()
    for batch in range(0, n, 1000):
        count = min(1000, n - batch)
        with socket.create_connection(("127.0.0.1", port), timeout=20,
                                      source_address=(source, 0)) as sock:
            sock.sendall(request * count)
            data = b""
            while data.count(b"HTTP/1.1 ") < count:
                chunk = sock.recv(1 << 16)
                assert chunk, f"nginx closed the connection after {data.count(b'HTTP/1.1 ')}"
                data += chunk
        statuses += [int(x) for x in re.findall(rb"^HTTP/1\.1 (\d{3}) ", data, re.M)]
    return statuses, time.monotonic() - t0


@pytest.mark.server
def test_the_rate_limit_is_per_client_address_and_answers_429():
    """deploy/nginx.conf's limit_req (its rate and burst read from it): the burst, then
    the rate per address, then 429; another address is not limited by the first one's."""
    text = SHIPPED.read_text()
    rate = int(re.search(r"limit_req_zone .* rate=(\d+)r/s;", text).group(1))
    burst = int(re.search(r"limit_req zone=\w+ burst=(\d+) nodelay;", text).group(1))
    n = 2 * burst
    with Nginx([free_port()]) as proxy:   # no replica: what passes the limit gets 502
        statuses, seconds = pipelined(proxy.port, n)
        other, _ = pipelined(proxy.port, 1, source="127.0.0.2")
    assert seconds < 3, seconds
    assert set(statuses) == {502, 429}
    assert 429 not in statuses[:burst]    # the burst passes ...
    limited = statuses.count(429)         # ... then all but the rate
    assert limited >= n - burst - rate * seconds - 10, (limited, seconds)
    assert other == [502]


def get_from(port: int, path: str, source: str, headers: str = "") -> int:
    """The status of one GET ``path`` sent to nginx from the address ``source``."""
    return pipelined(port, 1, source, path, headers)[0][0]


@pytest.mark.server
def test_behind_nginx_join_attempts_count_per_student_not_per_proxy(tmp_path):
    """A replica as deploy/compose.yaml runs it (SUSPDASH_PROXIES=1) behind the shipped
    nginx: a student who mistypes codes until refused (429) leaves the next student's
    joins alone, and a forged X-Forwarded-For does not lift the refusal (nginx adds the
    address it saw, the only one trusted)."""
    # a store of its own: the attempts of an earlier run do not count
    with Gunicorn({"SUSPDASH_PROXIES": "1", "SUSPDASH_DATA_DIR": str(tmp_path)}, workers=1,
                  threads=2) as server, Nginx([server.port]) as proxy:
        wrong = [get_from(proxy.port, "/_class/ZZZZZZ", "127.0.0.2")
                 for _ in range(classroom.JOIN_LIMIT + 1)]
        assert set(wrong[:classroom.JOIN_LIMIT]) == {404} and wrong[-1] == 429
        assert get_from(proxy.port, "/_class/ZZZZZZ", "127.0.0.2",
                        "X-Forwarded-For: 10.1.2.3\r\n") == 429
        assert get_from(proxy.port, "/_class/ZZZZZZ", "127.0.0.3") == 404
