"""The scale test's short form: 20 students at 5 Hz through nginx (the shipped
deploy/nginx.conf, ports and paths adapted) to 3 production servers for 20 s; replica 0
SIGKILLed at 5 s (master and workers: its container dying) and started again at 10 s.

No user may see a failed request; each replica answers its share; the restarted one
answers again within 10 s of its restart. bench/scale.py runs the same
(suspdash.testing.replicas) with the issue's figures: 100 users for 30 s, the kill at 10 s.
"""

from __future__ import annotations

import pytest

from suspdash.testing.replicas import run_scale

USERS, DURATION, KILL_AT, RESTART_AT = 20, 20.0, 5.0, 10.0
BACK_WITHIN = 10.0      # [s] the restarted replica answers again
MIN_SHARE = 0.15        # each replica, the killed one too (it is down 5–8 s of the 20)


@pytest.fixture(scope="module")
def killed_run():
    return run_scale(USERS, duration=DURATION, ramp=1.0, kill_at=KILL_AT,
                     restart_at=RESTART_AT)


@pytest.mark.server
def test_no_user_sees_a_failed_request(killed_run):
    run = killed_run
    assert not run.failures, run.failures
    errors = [(s.kind, s.error) for s in run.errors()]
    assert errors == []
    resent = len(run.retried())       # nor a connection nginx cut
    assert resent == 0
    statuses = run.statuses()
    assert set(statuses) <= {200, 204}, statuses
    # every request the users sent is one line of nginx's log: nothing bypassed it
    lines, requests = len(run.log), len(run.samples)
    assert lines == requests
    callbacks = len(run.window())
    assert callbacks >= 0.9 * USERS * 5 * DURATION   # they kept dragging


@pytest.mark.server
def test_the_killed_replica_was_down_and_nginx_passed_its_requests_on(killed_run):
    run = killed_run
    address = run.addresses[0]
    kill, restart = run.events["kill"], run.events["restart"]
    assert KILL_AT <= kill < restart and restart >= RESTART_AT
    while_down = [x for x in run.log if x.answered_by == address
                  and kill + 0.5 < run.t_of(x) < restart]
    assert while_down == []
    passed_on = run.passed_on()       # a request tried on the dead replica, answered by another
    assert passed_on >= 1
    assert run.events["busy at the kill"] is True        # the kill cut a request in flight
    noticed = [x for x in run.nginx_errors.splitlines() if address in x]
    assert any("connect() failed" in x or "prematurely closed" in x for x in noticed)


@pytest.mark.server
def test_every_replica_answers_its_share(killed_run):
    shares = killed_run.shares()
    assert min(shares) >= MIN_SHARE, shares


@pytest.mark.server
def test_the_restarted_replica_answers_again_within_10_s(killed_run):
    back = killed_run.served_again()
    assert back is not None and back <= BACK_WITHIN, (back, killed_run.events)
