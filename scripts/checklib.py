"""What both HTTP check scripts in container_check.sh share: the target, a check counter
and a request helper that never raises (every answer, or its absence, is a check result)."""

import os
import urllib.error
import urllib.request
from base64 import b64encode

URL, USER, PW = os.environ["CHECK_URL"], os.environ["CHECK_USER"], os.environ["CHECK_PASSWORD"]
OPENER = urllib.request.build_opener(urllib.request.ProxyHandler({}))
COUNTS = {"checks": 0, "fails": 0}


def ok(cond, what):
    print(f"[container-check] {'ok  ' if cond else 'FAIL'} - {what}", flush=True)
    COUNTS["checks"] += 1
    COUNTS["fails"] += not cond
    return cond


def auth_header(user, password):
    return "Basic " + b64encode(f"{user}:{password}".encode()).decode()


def fetch(path, auth=(USER, PW), body=None, headers=None):
    """(status, headers, body bytes); status is a text when nothing answered."""
    req = urllib.request.Request(URL + path, data=body, headers=dict(headers or {}))
    if auth:
        req.add_header("Authorization", auth_header(*auth))
    if body is not None:
        req.add_header("Content-Type", "application/json")
    try:
        with OPENER.open(req, timeout=20) as r:
            return r.status, r.headers, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read()
    except (urllib.error.URLError, OSError) as e:
        return f"no response ({e})", {}, b""


def write_counts():
    with open(os.environ["CHECK_COUNTS"], "w") as f:
        f.write(f"{COUNTS['checks']} {COUNTS['fails']}\n")
    return 1 if COUNTS["fails"] else 0
