"""A class follows the teacher: the room routes, the panel and its browser wiring.

The teacher's page creates a room (``POST _class``) and then writes its link query to it
with the room's secret in the ``X-Class-Secret`` header (``POST _class/<code>``); the
followers' pages poll ``GET _class/<code>`` (a few hundred bytes, no thread held between
polls) and apply the teacher's link as Back/Forward does, through the history store, so
their plots are drawn as any link's are (assets/classroom.js). A room's state is a link
query, validated as a link is and stored as the link the app itself would write.

Every answer is JSON; a bad request gets 4xx and a message naming the parameter; a store
that is down gets ``{"sync": "unavailable"}`` (200: the app answers, class sync is off).
"""

from __future__ import annotations

import hmac
import re
import time
from urllib.parse import urlsplit

from dash import ClientsideFunction, Input, State, dcc, html

from . import ids, rooms
from .i18n import tr
from .urlstate import (
    MAX_QUERY_CHARS,
    Search,
    encode_query,
    parse_choices,
    parse_design,
    parse_query,
)

__all__ = ["JOIN_LIMIT", "JOIN_WINDOW", "SHARED_READ_S", "create_room", "panel", "read_room",
           "register", "room_state", "shared_read", "write_room"]

#: Failed joins (no such code) one address may make per window before every join from it
#: is refused (429): codes cannot be enumerated. [attempts], [s]
JOIN_LIMIT, JOIN_WINDOW = 20, 60.0
#: How long a proxy may give a follower's read to the others asking the same [s]
#: (nginx's X-Accel-Expires: whole seconds, 1 the shortest).
SHARED_READ_S = 1
#: Rooms one address may create per window. [rooms], [s]
CREATE_LIMIT, CREATE_WINDOW = 30, 3600.0
_CLIENT = re.compile(r"[A-Za-z0-9_-]{8,40}")
_SECRET = re.compile(r"[A-Za-z0-9_-]{20,100}")


def room_state(query) -> tuple[str | None, str | None]:
    """(the link the app would write for ``query``, None), or (None, why it is refused).

    A room's state is a link query: every value is checked as a link's is, a rejected one
    refuses the state (a link would fall back to a default; a room must not); what a link
    does not carry (unknown keys) is dropped."""
    if not isinstance(query, str):
        return None, "'state' must be a link query string such as '?zeta=0.3&m=300'"
    if len(query) > MAX_QUERY_CHARS:
        return None, f"'state' is longer than {MAX_QUERY_CHARS} characters"
    if query and not query.startswith("?"):
        return None, "'state' must start with '?'"
    search = Search(query)
    values, problems = parse_query(search)
    design, more = parse_design(search)
    choices, rest = parse_choices(search, "en")
    problems += more + rest
    if problems:
        return None, "'state': " + problems[0].split("; ")[0]
    return encode_query(values, design, **choices), None


# ------------------------------------------------------------------------------ routes

UNAVAILABLE = (200, {"sync": "unavailable"})


def create_room(store, body, address: str) -> tuple[int, dict]:
    """(status, reply) of ``POST _class``: ``body`` holds the teacher's link ``state``
    and the page's address ``base`` (the join link is ``base?class=CODE``)."""
    if not isinstance(body, dict):
        return 400, {"error": "the body must be a JSON object {\"state\": ..., \"base\": ...}"}
    state, problem = room_state(body.get("state", ""))
    if problem:
        return 400, {"error": problem}
    base = body.get("base")
    parts = urlsplit(base) if isinstance(base, str) and len(base) <= 512 else None
    if parts is None or parts.scheme not in ("http", "https") or not parts.netloc \
            or parts.query or parts.fragment:
        return 400, {"error": "'base' must be the page's http(s) address without a query"}
    try:
        if store.attempts("create:" + address, CREATE_WINDOW) > CREATE_LIMIT:
            return 429, {"error": "too many classes started from this address; wait an hour"}
        room, secret = store.create(state)
    except rooms.StoreUnavailable:
        return UNAVAILABLE
    join = f"{base}?class={room.code}"
    return 200, {**room.public(), "secret": secret, "join": join, "qr": qr_data_uri(join)}


def read_room(store, code: str, args, address: str) -> tuple[int, dict]:
    """(status, reply) of ``GET _class/<code>``: ``args`` may name the polling ``client``,
    whether it is ``following`` (0 or 1) and the room's ``ticket`` (it has joined: no
    join attempt is counted). Unknown codes count against ``address``. The reply holds
    how many follow unless it is a joined page's plain read, which is the same for every
    follower of the room: it holds the server's time ``now`` [ms since the epoch]
    instead, and :func:`shared_read` says a proxy may give it to the class."""
    client, following = args.get("client"), args.get("following", "0")
    if client is not None and not _CLIENT.fullmatch(client):
        return 400, {"error": "'client' must be 8 to 40 letters, digits, '-' or '_'"}
    if following not in ("0", "1"):
        return 400, {"error": "'following' must be 0 or 1"}
    code, key = rooms.normal_code(code), "join:" + address
    try:
        room = store.get(code) if code else None
        joined = room is not None and bool(args.get("ticket")) and \
            hmac.compare_digest(args.get("ticket", ""), room.ticket)
        if not joined and store.attempts(key, JOIN_WINDOW, 0) >= JOIN_LIMIT:
            return 429, {"error": "too many attempts to join with an unknown code; "
                                  "wait a minute"}
        if room is None:
            store.attempts(key, JOIN_WINDOW)
            if code is None:
                return 400, {"error": f"'code' must be {rooms.CODE_LENGTH} of the letters "
                                      f"and digits {rooms.ALPHABET}"}
            return 404, {"error": "no class has this code"}
        if client and following == "1":
            count = store.seen(room.code, client)
        elif joined:                        # a follower's read: one look at the store
            return 200, {**room.public(), "now": int(time.time() * 1000)}
        else:
            count = store.followers(room.code)
    except rooms.StoreUnavailable:
        return UNAVAILABLE
    return 200, {**room.public(), "followers": count}


def shared_read(status: int, reply: dict) -> bool:
    """Whether a reply of :func:`read_room` is a joined follower's read (the same bytes
    for every follower asking in the same moment)."""
    return status == 200 and "now" in reply


def _write_problem(body) -> str | None:
    if not isinstance(body, dict):
        return "the body must be a JSON object"
    unknown = sorted(set(body) - {"state", "explore", "gather", "end"})
    if unknown:
        return f"'{unknown[0][:40]}' is no field of a class write"
    for name in ("explore", "gather", "end"):
        if name in body and not isinstance(body[name], bool):
            return f"'{name}' must be true or false"
    return None


def write_room(store, code: str, secret: str, body) -> tuple[int, dict]:
    """(status, reply) of ``POST _class/<code>`` with the room's ``secret`` (the
    X-Class-Secret header): ``body`` may set ``state``, ``explore``, ``gather`` (bring
    everyone back) and ``end``. Without the secret: 403 and nothing changes."""
    if not _SECRET.fullmatch(secret or ""):
        return 403, {"error": "only the teacher's page may change a class "
                              "(header 'X-Class-Secret')"}
    problem = _write_problem(body)
    state = None
    if problem is None and "state" in body:
        state, problem = room_state(body["state"])
    if problem:
        return 400, {"error": problem}
    code = rooms.normal_code(code)
    try:
        if code is None:
            raise KeyError(code)
        room = store.write(code, secret, state=state, explore=body.get("explore"),
                           gather=body.get("gather") is True, end=body.get("end") is True)
        count = store.followers(code)
    except rooms.Forbidden:
        return 403, {"error": "only the teacher's page may change a class"}
    except KeyError:
        return 404, {"error": "no class has this code"}
    except rooms.StoreUnavailable:
        return UNAVAILABLE
    return 200, {**room.public(), "followers": count}


def _routes(app, store, prefix: str) -> None:
    from flask import Response, json, request

    def answer(reply: tuple[int, dict]) -> Response:
        status, body = reply
        headers = {"Cache-Control": "no-store"}     # browsers: always ask
        if shared_read(status, body):
            # the shipped nginx gives it to every identical read for up to a second
            # (nginx's header, not passed on; the page's URL names a tenth of a second)
            headers["X-Accel-Expires"] = str(SHARED_READ_S)
        return Response(json.dumps(body), status=status, mimetype="application/json",
                        headers=headers)

    def body():
        return request.get_json(silent=True) if request.is_json else None

    @app.server.route(prefix + "_class", methods=["POST"])
    def class_create():
        return answer(create_room(store, body(), request.remote_addr or "-"))

    @app.server.route(prefix + "_class/<path:code>", methods=["GET"])
    def class_read(code):
        return answer(read_room(store, code, request.args, request.remote_addr or "-"))

    @app.server.route(prefix + "_class/<path:code>", methods=["POST"])
    def class_write(code):
        return answer(write_room(store, code, request.headers.get("X-Class-Secret", ""),
                                 body()))


def qr_data_uri(text: str) -> str:
    """The QR code of ``text`` as an SVG data URI (black on white, a 4-module border)."""
    import segno

    return segno.make(text, error="m").svg_data_uri(scale=10, border=4, dark="#000",
                                                   light="#fff")


# ------------------------------------------------------------------------------- panel

def _text(key: str, cls: str, tag=html.Span, **props):
    return tag(tr("en", key), id={"type": ids.I18N, "key": key}, className=cls, **props)


def _button(key: str, bid: str, cls: str = ""):
    return html.Button(html.Span(tr("en", key), id={"type": ids.I18N, "key": key}), id=bid,
                       n_clicks=0, className=f"class-button {cls}".strip(), type="button")


def panel() -> html.Section:
    """The class panel. assets/classroom.js sets its state as a class of the panel
    (``s-idle``, ``s-teacher``, ``s-following``, ``s-left``, ``s-explore``, ``s-ended``,
    ``s-unavailable``, ``s-unknown``, ``s-limited``; the teacher's also ``s-gathered`` or
    ``s-exploring``, ``s-folded`` or ``s-unfolded``); assets/classroom.css shows the parts
    of that state. In presentation mode it floats over the plots' corner (they stay on one
    screen), and the teacher folds the code and the QR code away once the class has
    joined."""
    return html.Section(id=ids.CLASS_PANEL, className="class-panel s-idle",
                        **{"aria-labelledby": ids.CLASS_PANEL + "-title"}, children=[
        html.H2(html.Span(tr("en", "class_title"), id={"type": ids.I18N, "key": "class_title"}),
                id=ids.CLASS_PANEL + "-title", className="class-title"),
        html.Div(className="when-idle when-unknown when-limited when-ended when-unavailable",
                 children=[
            _button("class_start", ids.CLASS_START, "class-start"),
            html.Label(html.Span(tr("en", "class_join_label"),
                                 id={"type": ids.I18N, "key": "class_join_label"}),
                       htmlFor=ids.CLASS_JOIN_CODE, className="class-join-label"),
            dcc.Input(id=ids.CLASS_JOIN_CODE, type="text", debounce=True, maxLength=12,
                      autoComplete="off", className="class-join-code", n_submit=0),
            _button("class_join", ids.CLASS_JOIN),
        ]),
        html.Div(className="class-teacher when-teacher", children=[
            html.Div(className="class-show", children=[
                html.Div(className="class-code-box", children=[
                    _text("class_code_label", "class-code-label"),
                    html.Output(id=ids.CLASS_CODE, className="class-code",
                                **{"aria-live": "polite"}),
                ]),
                html.Img(id=ids.CLASS_QR, className="class-qr", src="data:,",
                         **{"aria-labelledby": ids.CLASS_QR + "-label"}),
                html.Span(_text("class_qr_alt", ""), id=ids.CLASS_QR + "-label",
                          className="visually-hidden"),
            ]),
            html.P(className="class-link-row", children=[
                _text("class_link_label", "class-link-label"), " ",
                html.A(id=ids.CLASS_LINK, className="class-link", href="#", target="_blank",
                       rel="noopener")]),
            html.P(className="class-count-row", children=[
                _text("class_count_label", ""), " ",
                html.Output(id=ids.CLASS_COUNT, className="class-count", children="0")]),
            html.Div(className="class-actions", children=[
                _button("class_fold", ids.CLASS_FOLD, "when-unfolded"),
                _button("class_unfold", ids.CLASS_UNFOLD, "when-folded"),
                _button("class_explore", ids.CLASS_EXPLORE, "when-gathered"),
                _button("class_gather", ids.CLASS_GATHER, "when-exploring"),
                _button("class_end", ids.CLASS_END, "class-end"),
            ]),
        ]),
        html.Div(className="class-status", role="status", children=[
            _text("class_following", "when-following", tag=html.P),
            _text("class_left", "when-left", tag=html.P),
            _text("class_exploring", "when-explore", tag=html.P),
            _text("class_ended", "when-ended", tag=html.P),
            _text("class_unavailable", "when-unavailable", tag=html.P),
            _text("class_unknown", "when-unknown", tag=html.P),
            _text("class_limited", "when-limited", tag=html.P),
        ]),
        html.Div(className="when-left", children=[
            _button("class_follow", ids.CLASS_FOLLOW)]),
    ])


def register(app, store, prefix: str) -> None:
    """The room routes under ``prefix`` and the panel's browser wiring."""
    _routes(app, store, prefix)
    app.clientside_callback(ClientsideFunction("classroom", "start"),
                            Input(ids.CLASS_START, "n_clicks"), State(ids.LINK, "data"),
                            prevent_initial_call=True)
    app.clientside_callback(ClientsideFunction("classroom", "join"),
                            Input(ids.CLASS_JOIN, "n_clicks"),
                            Input(ids.CLASS_JOIN_CODE, "n_submit"),
                            State(ids.CLASS_JOIN_CODE, "value"), prevent_initial_call=True)
    app.clientside_callback(ClientsideFunction("classroom", "follow"),
                            Input(ids.CLASS_FOLLOW, "n_clicks"), prevent_initial_call=True)
    for bid, kind in ((ids.CLASS_EXPLORE, "explore"), (ids.CLASS_GATHER, "gather"),
                      (ids.CLASS_END, "end"), (ids.CLASS_FOLD, "fold"),
                      (ids.CLASS_UNFOLD, "unfold")):
        app.clientside_callback(ClientsideFunction("classroom", kind),
                                Input(bid, "n_clicks"), prevent_initial_call=True)
    # the teacher's link goes to the room; a follower's link that is not the teacher's
    # (a control moved) stops following
    # (a state of its own: a callback with no output is known by its inputs and states,
    # and the link's own writer has the same input)
    app.clientside_callback(ClientsideFunction("classroom", "linkChanged"),
                            Input(ids.LINK, "data"), State(ids.CLASS_PANEL, "id"),
                            prevent_initial_call=True)
