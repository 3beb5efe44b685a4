"""Class rooms: a teacher's state that followers read, in a store shared by every worker.

One small API, :class:`RoomStore`, with two implementations: :class:`SQLiteRooms` (a file
in the app's data directory: every gunicorn worker of one server shares it, nothing to
install) and :class:`RedisRooms` (every replica shares it). :func:`open_store` picks one
from the settings.

A room holds the teacher's link query (validated by the caller as a link is), a version
that grows with every write, whether the class may explore, a "bring everyone back"
counter and whether the class has ended. Only the holder of the room's secret writes; the
store keeps the secret's SHA-256, never the secret. A room nobody has written to for
:data:`IDLE_SECONDS` is gone. Any failure of the store itself raises
:class:`StoreUnavailable` (the caller answers that class sync is off, solo use goes on).
"""

from __future__ import annotations

import hashlib
import hmac
import os
import re
import secrets
import sqlite3
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

__all__ = ["ALPHABET", "CODE_LENGTH", "IDLE_SECONDS", "Forbidden", "RedisRooms", "Room",
           "RoomStore", "SQLiteRooms", "StoreUnavailable", "normal_code", "open_store"]

#: The code's letters and digits: none that reads as another (no 0/O, 1/I/L, U/V).
ALPHABET = "ABCDEFGHJKMNPQRSTWXYZ23456789"
CODE_LENGTH = 6
#: A room unwritten for this long is gone. [s]
IDLE_SECONDS = 12 * 3600
#: A follower counts as following while it has polled within this. [s]
SEEN_SECONDS = 25
_CODE = re.compile(f"[{ALPHABET}]{{{CODE_LENGTH}}}")


class StoreUnavailable(RuntimeError):
    """The store cannot be reached or used."""


class Forbidden(PermissionError):
    """A write without the room's secret."""


@dataclass(frozen=True)
class Room:
    """What a follower reads.

    ``v`` grows with every write, ``gather`` with every "bring everyone back".
    """

    code: str
    v: int
    state: str
    explore: bool = False
    gather: int = 0
    ended: bool = False
    ticket: str = ""      # what a follower that has joined shows when it polls (no secret)

    def public(self) -> dict:
        """Return the fields a follower may read (no secret)."""
        return {"code": self.code, "v": self.v, "state": self.state, "explore": self.explore,
                "gather": self.gather, "ended": self.ended, "ticket": self.ticket}


def normal_code(text) -> str | None:
    """Return a typed code as stored (upper case, spaces and dashes dropped), or None."""
    if not isinstance(text, str) or len(text) > 32:
        return None
    code = re.sub(r"[\s-]", "", text).upper()
    return code if _CODE.fullmatch(code) else None


def _new_code() -> str:
    return "".join(secrets.choice(ALPHABET) for _ in range(CODE_LENGTH))


def _digest(secret) -> str:
    return hashlib.sha256(secret.encode()).hexdigest() if isinstance(secret, str) else ""


def _same(stored: str, secret) -> bool:
    return bool(stored) and hmac.compare_digest(stored, _digest(secret))


class RoomStore(Protocol):
    """The rooms, shared by every worker that opens the same store."""

    def create(self, state: str) -> tuple[Room, str]:
        """Create a room holding ``state``; return it and its secret (≥ 128 random bits)."""

    def get(self, code: str) -> Room | None:
        """Return the room of ``code``, or None (never made, or expired)."""

    def write(self, code: str, secret: str, *, state: str | None = None,
              explore: bool | None = None, gather: bool = False,
              end: bool = False) -> Room:
        """Change a room and return it.

        :class:`Forbidden` without its secret (nothing changes), KeyError for no room.
        """

    def seen(self, code: str, client: str) -> int:
        """Note that ``client`` follows; how many followed within SEEN_SECONDS."""

    def followers(self, code: str) -> int:
        """How many followed within SEEN_SECONDS."""

    def attempts(self, key: str, window: float, add: int = 1) -> int:
        """Count ``add`` attempts under ``key`` (0: only look).

        Returns how many are counted in the current ``window`` [s].
        """


# ------------------------------------------------------------------------------ SQLite

_SCHEMA = """
CREATE TABLE IF NOT EXISTS rooms (code TEXT PRIMARY KEY, secret TEXT NOT NULL,
    v INTEGER NOT NULL, state TEXT NOT NULL, explore INTEGER NOT NULL, gather INTEGER NOT NULL,
    ended INTEGER NOT NULL, touched REAL NOT NULL, ticket TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS followers (code TEXT NOT NULL, client TEXT NOT NULL,
    seen REAL NOT NULL, PRIMARY KEY (code, client));
CREATE TABLE IF NOT EXISTS attempts (key TEXT NOT NULL, slot INTEGER NOT NULL,
    n INTEGER NOT NULL, PRIMARY KEY (key, slot));
"""


class SQLiteRooms:
    """Rooms in one SQLite file: every process of one server that opens it shares them.

    One connection per thread of each process (opened after gunicorn's fork, kept: a poll
    costs a read and, now and then, a write). ``clock`` returns seconds (time.time);
    ``idle`` [s] is how long an unwritten room lives.
    """

    def __init__(self, path, clock=time.time, idle: float = IDLE_SECONDS) -> None:
        self.path, self.clock, self.idle = Path(path), clock, idle
        self._local = threading.local()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self._db() as db:
                db.execute("PRAGMA journal_mode=WAL")
                db.executescript(_SCHEMA)
        except StoreUnavailable:
            pass       # reported by each call, so that a store that comes back is used
        except OSError:
            pass

    def _db(self):
        held = getattr(self._local, "db", None)
        if held is not None and held[0] == os.getpid():
            return _Connection(held[1], self._local)
        try:
            db = sqlite3.connect(self.path, timeout=2.0, isolation_level=None,
                                 check_same_thread=False)
            db.execute("PRAGMA synchronous=NORMAL")    # WAL: durable enough for rooms
        except (sqlite3.Error, OSError) as err:
            raise StoreUnavailable(f"the room store {self.path.name} cannot be opened: "
                                   f"{err}") from None
        self._local.db = (os.getpid(), db)
        return _Connection(db, self._local)

    def _room(self, db, code: str) -> Room | None:
        row = db.execute("SELECT v, state, explore, gather, ended, touched, ticket FROM rooms "
                         "WHERE code = ?", (code,)).fetchone()
        if row is None or row[5] < self.clock() - self.idle:
            return None
        return Room(code, row[0], row[1], bool(row[2]), row[3], bool(row[4]), row[6])

    def create(self, state: str) -> tuple[Room, str]:
        """Create a room holding ``state``; return it and its secret."""
        secret, ticket = secrets.token_urlsafe(32), secrets.token_urlsafe(9)
        now = self.clock()
        with self._db() as db:
            db.execute("DELETE FROM rooms WHERE touched < ?", (now - self.idle,))
            for _ in range(20):
                code = _new_code()
                cur = db.execute("INSERT OR IGNORE INTO rooms VALUES (?, ?, 1, ?, 0, 0, 0, ?, ?)",
                                 (code, _digest(secret), state, now, ticket))
                if cur.rowcount:
                    return Room(code, 1, state, ticket=ticket), secret
        raise StoreUnavailable("no free room code")

    def get(self, code: str) -> Room | None:
        """Return the room of ``code``, or None."""
        with self._db() as db:
            return self._room(db, code)

    def write(self, code, secret, *, state=None, explore=None, gather=False, end=False):
        """Change a room (see :meth:`RoomStore.write`)."""
        with self._db() as db:
            db.execute("BEGIN IMMEDIATE")
            room = self._room(db, code)
            if room is None:
                raise KeyError(code)
            stored = db.execute("SELECT secret FROM rooms WHERE code = ?", (code,)).fetchone()
            if not _same(stored[0], secret):
                raise Forbidden(code)
            room = Room(code, room.v + 1, room.state if state is None else state,
                        room.explore if explore is None else bool(explore),
                        room.gather + (1 if gather else 0), room.ended or end, room.ticket)
            db.execute("UPDATE rooms SET v = ?, state = ?, explore = ?, gather = ?, ended = ?, "
                       "touched = ? WHERE code = ?",
                       (room.v, room.state, int(room.explore), room.gather, int(room.ended),
                        self.clock(), code))
            return room

    def seen(self, code: str, client: str) -> int:
        """Note that ``client`` follows; return how many follow."""
        now = self.clock()
        with self._db() as db:
            db.execute("INSERT OR REPLACE INTO followers VALUES (?, ?, ?)", (code, client, now))
            if secrets.randbelow(50) == 0:     # the table stays small, the polls cheap
                db.execute("DELETE FROM followers WHERE seen < ?", (now - SEEN_SECONDS,))
            return self._count(db, code, now)

    def followers(self, code: str) -> int:
        """Return how many follow."""
        with self._db() as db:
            return self._count(db, code, self.clock())

    @staticmethod
    def _count(db, code: str, now: float) -> int:
        return db.execute("SELECT COUNT(*) FROM followers WHERE code = ? AND seen >= ?",
                          (code, now - SEEN_SECONDS)).fetchone()[0]

    def attempts(self, key: str, window: float, add: int = 1) -> int:
        """Count ``add`` attempts under ``key``; return the count in this ``window`` [s]."""
        slot = int(self.clock() // window)
        with self._db() as db:
            if add:
                db.execute("DELETE FROM attempts WHERE slot < ?", (slot - 1,))
                db.execute("INSERT INTO attempts VALUES (?, ?, ?) ON CONFLICT (key, slot) "
                           "DO UPDATE SET n = n + ?", (key, slot, add, add))
            row = db.execute("SELECT n FROM attempts WHERE key = ? AND slot = ?",
                             (key, slot)).fetchone()
        return row[0] if row else 0


class _Connection:
    """A thread's connection for one ``with`` block: committed (or rolled back) on leaving
    it, dropped after an error; sqlite3's errors as StoreUnavailable."""

    def __init__(self, db, local) -> None:
        self.db, self.local = db, local

    def __enter__(self):
        return self

    def execute(self, *args):
        try:
            return self.db.execute(*args)
        except sqlite3.Error as err:
            raise StoreUnavailable(f"the room store failed: {err}") from None

    def executescript(self, script):
        try:
            return self.db.executescript(script)
        except sqlite3.Error as err:
            raise StoreUnavailable(f"the room store failed: {err}") from None

    def __exit__(self, kind, err, tb):
        try:
            if self.db.in_transaction:
                self.db.execute("ROLLBACK" if kind else "COMMIT")
        except sqlite3.Error:
            kind = StoreUnavailable
        if kind is StoreUnavailable:      # the next call opens the file again
            self.local.db = None
            self.db.close()
        return False


# ------------------------------------------------------------------------------- Redis

class RedisRooms:
    """Rooms in Redis: every replica that opens the same URL shares them.

    A room is a hash ``suspdash:room:<code>`` that expires ``idle`` [s] after its last
    write; its followers a sorted set (client → when seen). Timeouts are short, so that
    a Redis that is down costs a request half a second, not a thread.
    """

    PREFIX = "suspdash:"
    #: a write: the secret checked and the room changed in one step (no other writer
    #: between); returns the new fields, or an error naming why not
    _WRITE = """
local key = KEYS[1]
if redis.call('EXISTS', key) == 0 then return {err = 'NOROOM'} end
if redis.call('HGET', key, 'secret') ~= ARGV[1] then return {err = 'FORBIDDEN'} end
if ARGV[2] ~= '' then redis.call('HSET', key, 'state', ARGV[2]) end
if ARGV[3] ~= '' then redis.call('HSET', key, 'explore', ARGV[3]) end
if ARGV[4] == '1' then redis.call('HINCRBY', key, 'gather', 1) end
if ARGV[5] == '1' then redis.call('HSET', key, 'ended', '1') end
redis.call('HINCRBY', key, 'v', 1)
redis.call('PEXPIRE', key, ARGV[6])
return redis.call('HMGET', key, 'v', 'state', 'explore', 'gather', 'ended', 'ticket')
"""

    def __init__(self, url: str, idle: float = IDLE_SECONDS, clock=time.time) -> None:
        import redis

        self._errors = (redis.RedisError, OSError)
        self.url, self.idle, self.clock = url, idle, clock
        self.r = redis.Redis.from_url(url, socket_connect_timeout=0.5, socket_timeout=0.5,
                                      decode_responses=True)
        self._write = self.r.register_script(self._WRITE)

    def _call(self, fn, *args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except self._errors as err:
            if "NOROOM" in str(err):
                raise KeyError(args) from None
            if "FORBIDDEN" in str(err):
                raise Forbidden(args) from None
            raise StoreUnavailable(f"Redis: {err}") from None

    def _key(self, code: str) -> str:
        return f"{self.PREFIX}room:{code}"

    def create(self, state: str) -> tuple[Room, str]:
        """Create a room holding ``state``; return it and its secret."""
        secret, ticket = secrets.token_urlsafe(32), secrets.token_urlsafe(9)
        fields = {"secret": _digest(secret), "v": 1, "state": state, "explore": 0,
                  "gather": 0, "ended": 0, "ticket": ticket}
        for _ in range(20):
            code = _new_code()
            key = self._key(code)
            if self._call(self.r.hsetnx, key, "secret", fields["secret"]):
                pipe = self.r.pipeline()
                pipe.hset(key, mapping=fields)
                pipe.pexpire(key, int(self.idle * 1000))
                self._call(pipe.execute)
                return Room(code, 1, state, ticket=ticket), secret
        raise StoreUnavailable("no free room code")

    @staticmethod
    def _room(code: str, values) -> Room | None:
        v, state, explore, gather, ended, ticket = values
        if v is None:
            return None
        return Room(code, int(v), state or "", explore == "1", int(gather or 0), ended == "1",
                    ticket or "")

    def get(self, code: str) -> Room | None:
        """Return the room of ``code``, or None."""
        return self._room(code, self._call(self.r.hmget, self._key(code), "v", "state",
                                           "explore", "gather", "ended", "ticket"))

    def write(self, code, secret, *, state=None, explore=None, gather=False, end=False):
        """Change a room (see :meth:`RoomStore.write`)."""
        args = [_digest(secret) or "-", "" if state is None else state,
                "" if explore is None else ("1" if explore else "0"),
                "1" if gather else "0", "1" if end else "0", int(self.idle * 1000)]
        values = self._call(self._write, keys=[self._key(code)], args=args)
        return self._room(code, values)

    def seen(self, code: str, client: str) -> int:
        """Note that ``client`` follows; return how many follow."""
        now = self.clock()
        key = self._key(code) + ":followers"
        pipe = self.r.pipeline()
        pipe.zadd(key, {client: now})
        pipe.zremrangebyscore(key, "-inf", now - SEEN_SECONDS)
        pipe.zcard(key)
        pipe.expire(key, SEEN_SECONDS * 6)
        return int(self._call(pipe.execute)[2])

    def followers(self, code: str) -> int:
        """Return how many follow."""
        key = self._key(code) + ":followers"
        return int(self._call(self.r.zcount, key, self.clock() - SEEN_SECONDS, "+inf"))

    def attempts(self, key: str, window: float, add: int = 1) -> int:
        """Count ``add`` attempts under ``key``; return the count in this ``window`` [s]."""
        slot = int(self.clock() // window)
        name = f"{self.PREFIX}attempts:{key}:{slot}"
        if not add:
            return int(self._call(self.r.get, name) or 0)
        pipe = self.r.pipeline()
        pipe.incrby(name, add)
        pipe.expire(name, int(window) + 1)
        return int(self._call(pipe.execute)[0])


def open_store(redis_url: str = "", data_dir=None) -> RoomStore:
    """Redis when ``redis_url`` is set, else SQLite in ``data_dir`` (when none is given:
    a folder of this user's in the temporary directory, which every worker shares)."""
    if redis_url:
        return RedisRooms(redis_url)
    folder = Path(data_dir) if data_dir else \
        Path(tempfile.gettempdir()) / f"suspdash-{os.getuid()}"
    return SQLiteRooms(folder / "rooms.sqlite3")

