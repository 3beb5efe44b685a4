"""gunicorn.conf.py writes a response's head with its first body bytes, in one sendall.

A replica killed between a head and its body leaves nginx unable to pass the request
on (it has sent the head to the browser already): the user sees it fail. In one write
nginx gets the whole reply or nothing. Checked on gunicorn's own Response, driven as its
gthread worker drives it (start_response, write per item, close), with a socket that
records each sendall.
"""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest
from gunicorn.config import Config
from gunicorn.http import wsgi

runpy.run_path(str(Path(__file__).resolve().parents[1] / "gunicorn.conf.py"))


class Socket:
    def __init__(self) -> None:
        self.writes: list[bytes] = []

    def sendall(self, data) -> None:
        self.writes.append(bytes(data))


class Request:
    version = (1, 1)

    def __init__(self, method: str = "POST") -> None:
        self.method = method

    def should_close(self) -> bool:
        return False


def respond(status: str, headers: list, body: list[bytes], method: str = "POST") -> list:
    sock = Socket()
    resp = wsgi.Response(Request(method), sock, Config())
    resp.start_response(status, headers)
    for item in body:
        resp.write(item)
    resp.close()
    return sock.writes


def test_the_patch_is_on_gunicorn_s_response():
    assert wsgi.Response.suspdash_whole


def test_a_reply_is_one_write():
    body = b'{"multi":true,"response":{}}' * 300
    writes = respond("200 OK", [("Content-Type", "application/json"),
                                ("Content-Length", str(len(body)))], [body])
    assert len(writes) == 1
    head, _, rest = writes[0].partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 200 OK\r\n") and b"Content-Length: 8400" in head
    assert rest == body


@pytest.mark.parametrize(("status", "method"), [("204 No Content", "POST"),
                                                ("200 OK", "HEAD")])
def test_a_reply_without_a_body_is_its_head(status, method):
    writes = respond(status, [("Content-Length", "0")], [b""], method)
    assert len(writes) == 1 and writes[0].startswith(b"HTTP/1.1 " + status.encode())
    assert writes[0].endswith(b"\r\n\r\n")


def test_a_reply_in_parts_sends_the_head_with_the_first():
    writes = respond("200 OK", [("Content-Length", "6")], [b"abc", b"def"])
    assert len(writes) == 2 and writes[0].endswith(b"\r\n\r\nabc") and writes[1] == b"def"


def test_a_chunked_reply_keeps_its_framing():
    writes = respond("200 OK", [("Content-Type", "text/plain")], [b"abc", b"de"])
    data = b"".join(writes)
    head, _, rest = data.partition(b"\r\n\r\n")
    assert b"Transfer-Encoding: chunked" in head
    assert rest == b"3\r\nabc\r\n2\r\nde\r\n0\r\n\r\n"
