"""Class rooms: the store (SQLite and a real redis-server) and the routes a page calls.

Each behaviour is checked against both stores: the SQLite file (what every worker of one
server shares) and Redis (what replicas share). The routes are checked through Flask's
test client, as the browser calls them: a write without the room's secret is refused and
changes nothing, a malformed or oversized state gets 4xx naming it, unknown codes are
rate-limited, a store that is down answers that class sync is unavailable (never 5xx).
"""

from __future__ import annotations

import re
import time
from urllib.parse import parse_qs, urlsplit

import flask
import pytest

from harness.redis import RedisServer
from suspdash.ui import classroom, rooms
from suspdash.ui.urlstate import MAX_QUERY_CHARS

STATE = "?zeta=0.5&m=300&fn=1&ba=1e5&fin=2&Z=29.42"


class Clock:
    """A clock the test moves [s]."""

    def __init__(self) -> None:
        self.now = 1_000_000.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture(scope="module")
def redis_server():
    with RedisServer() as server:
        yield server


@pytest.fixture
def sqlite_store(tmp_path):
    clock = Clock()
    store = rooms.SQLiteRooms(tmp_path / "rooms.sqlite3", clock=clock)
    return store, clock


@pytest.fixture(params=["sqlite", pytest.param("redis", marks=pytest.mark.server)])
def store(request, tmp_path):
    """A fresh store of each kind (Redis: flushed)."""
    if request.param == "sqlite":
        return rooms.SQLiteRooms(tmp_path / "rooms.sqlite3")
    server = request.getfixturevalue("redis_server")
    store = rooms.RedisRooms(server.url)
    store.r.flushdb()
    return store


# ---------------------------------------------------------------------------------- store

def test_a_room_holds_its_state_and_only_its_secret_writes(store):
    room, secret = store.create(STATE)
    assert len(room.code) == rooms.CODE_LENGTH and set(room.code) <= set(rooms.ALPHABET)
    assert len(secret) * 6 >= 128                     # urlsafe base64: 6 bits a character
    assert store.get(room.code) == room
    for wrong in ("", "x" * 43, secret[:-1] + ("A" if secret[-1] != "A" else "B")):
        with pytest.raises(rooms.Forbidden):
            store.write(room.code, wrong, state="?m=500", end=True)
        assert store.get(room.code) == room           # nothing changed
    after = store.write(room.code, secret, state="?m=500")
    assert after.v > room.v and store.get(room.code).state == "?m=500"
    with pytest.raises(KeyError):
        store.write("ZZZZZZ" if room.code != "ZZZZZZ" else "YYYYYY", secret, state="?m=1")


def test_explore_gather_and_end(store):
    room, secret = store.create(STATE)
    assert store.write(room.code, secret, explore=True).explore
    back = store.write(room.code, secret, explore=False, gather=True)
    assert not back.explore and back.gather > room.gather
    assert store.write(room.code, secret, end=True).ended
    assert store.get(room.code).ended and store.get(room.code).state == STATE


def test_every_worker_that_opens_the_store_sees_the_room(store):
    other = rooms.SQLiteRooms(store.path) if isinstance(store, rooms.SQLiteRooms) \
        else rooms.RedisRooms(store.url)
    room, secret = store.create(STATE)
    other.write(room.code, secret, state="?m=700")
    assert store.get(room.code).state == "?m=700"
    assert other.seen(room.code, "client-one") == 1 and store.seen(room.code, "client-two") == 2


def test_sqlite_rooms_expire_after_twelve_idle_hours(sqlite_store):
    store, clock = sqlite_store
    room, secret = store.create(STATE)
    clock.now += rooms.IDLE_SECONDS - 60
    store.write(room.code, secret, state="?m=400")    # a write keeps it alive
    clock.now += rooms.IDLE_SECONDS - 60
    assert store.get(room.code).state == "?m=400"
    clock.now += 120
    assert store.get(room.code) is None
    with pytest.raises(KeyError):
        store.write(room.code, secret, state="?m=500")


@pytest.mark.server
def test_redis_rooms_expire_when_idle(redis_server):
    store = rooms.RedisRooms(redis_server.url, idle=0.3)
    assert rooms.RedisRooms(redis_server.url).idle == rooms.IDLE_SECONDS
    room, _ = store.create(STATE)
    assert store.get(room.code) is not None
    deadline = time.monotonic() + 10
    while store.get(room.code) is not None:          # Redis expires it on its own clock
        assert time.monotonic() < deadline, "the idle room never expired"
        time.sleep(0.05)


def test_followers_count_only_while_they_poll(sqlite_store):
    store, clock = sqlite_store
    room, _ = store.create(STATE)
    store.seen(room.code, "client-one")
    assert store.seen(room.code, "client-two") == 2
    assert store.seen(room.code, "client-two") == 2   # one client, counted once
    clock.now += rooms.SEEN_SECONDS + 1
    assert store.followers(room.code) == 0


def test_attempts_are_counted_per_window(store):
    assert store.attempts("join:1.2.3.4", 60, 0) == 0
    for n in range(1, 4):
        assert store.attempts("join:1.2.3.4", 60) == n
    assert store.attempts("join:5.6.7.8", 60, 0) == 0


def test_typed_codes_are_read_as_the_store_keeps_them():
    assert rooms.normal_code(" ab3-kmz ") == rooms.normal_code("AB3KMZ") == "AB3KMZ"
    for bad in ("AB3KM0", "AB3KMI", "ABC", "AB3KMZZ", None, 12, "x" * 40):
        assert rooms.normal_code(bad) is None
    assert not set("0O1IL") & set(rooms.ALPHABET)


def test_a_store_that_is_down_says_so(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("")
    with pytest.raises(rooms.StoreUnavailable):
        rooms.SQLiteRooms(blocked / "rooms.sqlite3").create(STATE)


@pytest.mark.server
def test_a_redis_that_is_down_says_so_at_once():
    with RedisServer() as server:
        store = rooms.RedisRooms(server.url)
        room, _ = store.create(STATE)
    started = time.monotonic()
    with pytest.raises(rooms.StoreUnavailable):
        store.get(room.code)
    assert time.monotonic() - started < 3


def test_open_store_chooses_redis_only_when_a_url_is_set(tmp_path):
    assert isinstance(rooms.open_store("", tmp_path), rooms.SQLiteRooms)
    assert isinstance(rooms.open_store("redis://127.0.0.1:1/0", tmp_path), rooms.RedisRooms)


# --------------------------------------------------------------------------------- routes

@pytest.fixture
def client(store):
    """Flask's test client of a server with the class routes on ``store``."""
    app = type("App", (), {"server": flask.Flask(__name__)})()
    classroom._routes(app, store, "/")
    return app.server.test_client()


def start(client, state=STATE):
    r = client.post("/_class", json={"state": state, "base": "http://example.test/"})
    assert r.status_code == 200, r.get_data(as_text=True)
    return r.get_json()


def test_a_class_starts_with_a_code_a_join_link_and_its_qr_code(client):
    room = start(client, STATE + "&lang=ja&present=1&unknown=1")
    join = urlsplit(room["join"])
    assert parse_qs(join.query) == {"class": [room["code"]]}
    assert room["secret"] not in room["join"] and room["secret"] not in room["qr"]
    assert room["qr"].startswith("data:image/svg+xml")
    assert "unknown" not in room["state"] and "lang=ja" in room["state"]
    read = client.get(f"/_class/{room['code']}?teacher=1&role=teacher&token=abc")
    assert read.status_code == 200 and "secret" not in read.get_json()
    assert room["secret"] not in read.get_data(as_text=True)


def test_writes_without_the_secret_are_refused_and_change_nothing(client):
    room = start(client)
    code, before = room["code"], client.get(f"/_class/{room['code']}").get_json()
    for headers in ({}, {"X-Class-Secret": "not-the-secret-at-all-x"},
                    {"X-Class-Secret": room["ticket"] + "-" * 20},
                    {"X-Class-Secret": "é"}):
        for body in ({"state": "?m=500"}, {"end": True}, {"explore": True}):
            r = client.post(f"/_class/{code}", json=body, headers=headers)
            assert r.status_code == 403, (headers, body, r.status_code)
    assert client.get(f"/_class/{code}").get_json() == before
    ok = client.post(f"/_class/{code}", json={"state": "?m=500"},
                     headers={"X-Class-Secret": room["secret"]})
    assert ok.status_code == 200 and "m=500" in client.get(f"/_class/{code}").json["state"]


@pytest.mark.parametrize(("body", "named"), [
    ({"state": "?m=5000000"}, "m"),
    ({"state": "?zeta=abc"}, "ζ"),
    ({"state": "?view=admin"}, "view"),
    ({"state": "?cost=secret"}, "cost"),
    ({"state": "?" + "m=1&" * MAX_QUERY_CHARS}, "state"),
    ({"state": 12}, "state"),
    ({"state": "m=300"}, "state"),
    ({"state": "?m=300", "owner": "me"}, "owner"),
    ({"explore": "yes"}, "explore"),
    ({"end": 1}, "end"),
])
def test_a_malformed_or_oversized_state_gets_4xx_naming_it(client, body, named):
    room = start(client)
    before = client.get(f"/_class/{room['code']}").get_json()
    r = client.post(f"/_class/{room['code']}", json=body,
                    headers={"X-Class-Secret": room["secret"]})
    assert r.status_code == 400 and named in r.get_json()["error"], r.get_data(as_text=True)
    assert client.get(f"/_class/{room['code']}").get_json() == before


def test_bad_requests_get_4xx_never_5xx(client):
    room = start(client)
    cases = [client.post("/_class", data="not json", content_type="application/json"),
             client.post("/_class", json=[1, 2]),
             client.post("/_class", json={"state": STATE, "base": "javascript:alert(1)"}),
             client.post("/_class", json={"state": "?m=abc", "base": "http://x/"}),
             client.get(f"/_class/{room['code']}?client=a"),
             client.get(f"/_class/{room['code']}?following=yes"),
             client.post(f"/_class/{room['code']}", data="{", content_type="application/json",
                         headers={"X-Class-Secret": room["secret"]})]
    assert [r.status_code for r in cases] == [400] * len(cases)
    assert all(r.get_json()["error"] for r in cases)


def test_a_followers_read_is_the_same_for_the_class_and_marked_as_shared(client):
    """A joined follower's plain read holds nothing of that follower: it says when it was
    made (the page names the tenth of a second of its next read by it) and that a proxy may
    give it to the others; what differs per page (the count a reporting poll gets, the
    teacher's read, an error) is never marked."""
    room = start(client)
    read = f"/_class/{room['code']}?following=0&ticket={room['ticket']}"
    answers = [client.get(read + "&at=7"), client.get(read + "&at=8")]
    for r in answers:
        assert r.status_code == 200 and r.headers["X-Accel-Expires"] == "1"
        assert r.headers["Cache-Control"] == "no-store"          # browsers always ask
    body = answers[0].get_json()
    assert "followers" not in body and body["v"] == room["v"]
    assert abs(body["now"] / 1000 - time.time()) < 60
    for other in (client.get(f"/_class/{room['code']}"),
                  client.get(f"/_class/{room['code']}?client=abcdefgh&following=1"
                             f"&ticket={room['ticket']}"),
                  client.get(f"/_class/{room['code']}?following=0&ticket=wrong"),
                  client.get("/_class/AAAAAA")):
        assert "X-Accel-Expires" not in other.headers, other.get_json()


def test_unknown_codes_are_rate_limited(client):
    room = start(client)
    statuses = [client.get(f"/_class/{code}").status_code
                for code in ("AAAAAA", "BBBBBB", "CCCCCC", "DDDDDD", "not-a-code")
                * (classroom.JOIN_LIMIT // 4)]
    assert set(statuses[:classroom.JOIN_LIMIT]) <= {400, 404} and statuses[-1] == 429
    # once limited, no code can be tried from there: a real one gives nothing away ...
    assert client.get(f"/_class/{room['code']}").status_code == 429
    # ... but a page that has joined goes on following (it shows the room's ticket)
    again = client.get(f"/_class/{room['code']}?ticket={room['ticket']}&client=abcdefgh"
                       "&following=1")
    assert again.status_code == 200 and again.get_json()["followers"] == 1
    other = client.get("/_class/AAAAAA", environ_base={"REMOTE_ADDR": "10.9.8.7"})
    assert other.status_code == 404


def test_a_store_that_is_down_answers_that_sync_is_unavailable(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("")
    app = type("App", (), {"server": flask.Flask(__name__)})()
    classroom._routes(app, rooms.SQLiteRooms(blocked / "rooms.sqlite3"), "/")
    client = app.server.test_client()
    replies = [client.post("/_class", json={"state": STATE, "base": "http://x/"}),
               client.get("/_class/AAAAAA"),
               client.post("/_class/AAAAAA", json={"state": STATE},
                           headers={"X-Class-Secret": "a" * 43})]
    assert [(r.status_code, r.get_json()) for r in replies] == \
        [(200, {"sync": "unavailable"})] * 3


def test_the_store_settings_come_from_the_environment(tmp_path):
    from suspdash.ui.serving import Settings, SettingsError

    with pytest.raises(SettingsError, match="SUSPDASH_REDIS_URL"):
        Settings.from_env({"SUSPDASH_REDIS_URL": "http://127.0.0.1:6379"})
    settings = Settings.from_env({"SUSPDASH_REDIS_URL": "redis://cache:6379/0",
                                  "SUSPDASH_DATA_DIR": str(tmp_path)})
    assert (settings.redis_url, settings.data_dir) == ("redis://cache:6379/0", str(tmp_path))
    assert "cache:6379" not in repr(settings)          # a URL may hold a password
    assert isinstance(rooms.open_store(Settings.from_env({}).redis_url), rooms.SQLiteRooms)


@pytest.mark.parametrize("value", ["abc", "-1", "1.5", "6", "1 2", "²", "١"])
def test_a_proxy_count_that_is_no_small_whole_number_is_named(value):
    from suspdash.ui.serving import MAX_PROXIES, Settings, SettingsError

    with pytest.raises(SettingsError, match=rf"SUSPDASH_PROXIES .* 0 to {MAX_PROXIES}, "
                                            rf"got '{re.escape(value)}'"):
        Settings.from_env({"SUSPDASH_PROXIES": value})
    assert Settings.from_env({}).proxies == 0
    assert Settings.from_env({"SUSPDASH_PROXIES": " 1 "}).proxies == 1
