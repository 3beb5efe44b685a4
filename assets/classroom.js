// A class follows the teacher (suspdash/ui/classroom.py). The teacher's page sends its link
// to the room with the room's secret (kept in this tab's sessionStorage, nowhere else);
// a follower's page polls the room and applies the teacher's link as Back/Forward does
// (the history store), in its own language and presentation mode, so its plots are drawn
// as any link's are. A b/a step alone moves the follower's b/a slider instead: the b/a
// family draws it with no request. A follower's link that is none the teacher sent means
// the student moved a control: the page stops following until "Follow the teacher".
(function () {
  var POLL_MS = 400;          // a follower sees a step within this plus one drawing
  // who follows is told every REPORT_EVERY polls (10 s; the count holds for 25 s) and at
  // once when it changes; the other polls only read
  var REPORT_EVERY = 25;      // polls [1]
  // A follower's read names the server's tenth of a second (SHARE_MS) it is made in: the
  // reads of one class in one tenth are one URL, which nginx answers once for all (the
  // reply may be as old as that tenth; a class of 200 makes 50 reads in one).
  var SHARE_MS = 100;
  var KEY = "suspdash-class"; // sessionStorage: the teacher's {code, secret}
  var opened = new URLSearchParams(window.location.search).get("class");
  var me = {
    role: null, code: null, secret: null, ticket: "", following: false, v: 0,
    gather: null, applied: [], timer: null, started: false,
    sent: null, sending: false, pending: null, explore: false, exploring: false,
    folded: false, polls: 0, writes: 0, skew: null, told: null,
    client: randomId()
  };

  function randomId() {
    var a = new Uint8Array(12);
    window.crypto.getRandomValues(a);
    return Array.prototype.map.call(a, function (b) { return (b % 36).toString(36); }).join("");
  }
  function set(id, props) { window.dash_clientside.set_props(id, props); }
  function prefix() {
    var config = document.getElementById("_dash-config");
    try { return JSON.parse(config.textContent).requests_pathname_prefix || "/"; }
    catch (e) { return "/"; }
  }
  function show(states) {
    set("class-panel", {className: "class-panel " + states.map(function (s) {
      return "s-" + s; }).join(" ")});
  }
  // A link without what each page keeps its own (language, presentation mode), numbers
  // as numbers: two links of one state compare equal.
  function canon(query) {
    var p = new URLSearchParams(query || ""), out = [];
    p.forEach(function (value, key) {
      if (key === "lang" || key === "present") return;
      var x = Number(value);
      out.push([key, value !== "" && isFinite(x) ? String(x) : value]);
    });
    out.sort(function (a, b) { return a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : 0; });
    return JSON.stringify(out);
  }
  function own(query) {
    var p = new URLSearchParams(query || ""), mine = new URLSearchParams(window.location.search);
    p.delete("lang"); p.delete("present");
    ["lang", "present"].forEach(function (k) { if (mine.get(k)) p.set(k, mine.get(k)); });
    return "?" + p.toString();
  }
  function send(method, body) {
    var headers = {"Content-Type": "application/json"};
    if (me.secret) headers["X-Class-Secret"] = me.secret;
    return fetch(prefix() + "_class" + (me.code ? "/" + me.code : ""), {
      method: method, headers: headers, body: JSON.stringify(body),
      credentials: "same-origin", cache: "no-store"
    }).then(function (r) { return r.json(); });
  }

  // -- the teacher
  function showRoom(room) {
    set("class-code", {children: room.code});
    set("class-link", {href: room.join, children: room.join});
    if (room.qr) set("class-qr", {src: room.qr});
  }
  function teacherState() {
    show(["teacher", me.explore ? "exploring" : "gathered", me.folded ? "folded" : "unfolded"]);
  }
  function publish(link) {
    if (me.sending) { me.pending = link; return; }
    if (canon(link) === me.sent) return;
    me.sending = true;
    var sent = canon(link);
    send("POST", {state: link}).then(function (room) {
      if (me.role !== "teacher") return;        // the class ended meanwhile
      if (room.sync === "unavailable") show(["teacher", "unavailable"]);
      else if (room.v) { me.sent = sent; teacherState(); }
    }).catch(function () {
      if (me.role === "teacher") show(["teacher", "unavailable"]);
    }).then(function () {
      me.sending = false;
      var next = me.pending;
      me.pending = null;
      if (next !== null) publish(next);
    });
  }
  function teacherWrite(body) {
    // only the last write's answer shows (Gather then End: End's, whichever comes first)
    var write = ++me.writes;
    send("POST", body).then(function (room) {
      if (write !== me.writes || me.role !== "teacher") return;
      if (room.sync === "unavailable") return show(["teacher", "unavailable"]);
      if (room.ended) {
        try { window.sessionStorage.removeItem(KEY); } catch (e) { /* private mode */ }
        me.role = null; me.code = null; me.secret = null;
        return show(["idle"]);
      }
      me.explore = room.explore;
      teacherState();
    }).catch(function () {
      if (write === me.writes && me.role === "teacher") show(["teacher", "unavailable"]);
    });
  }

  // -- a follower
  function apply(state) {
    me.applied.push(canon(state));
    if (me.applied.length > 40) me.applied.shift();
    var now = new URLSearchParams(window.location.search), next = new URLSearchParams(state);
    var ba = Number(next.get("ba")), was = Number(now.get("ba"));
    next.set("ba", now.get("ba") || "");
    if (ba > 0 && was > 0 && ba !== was && canon(next.toString()) === canon(now.toString())) {
      // b/a alone: the slider moves, and the b/a family draws the step
      var x = Math.log10(ba), on = Math.round(x * 10) / 10;
      set("slider-ba", {value: Number(Math.pow(10, on).toPrecision(6)) === ba ? on : x});
      return;
    }
    // n: the room's version, the same on every follower's page (so the callbacks they
    // send for one state are the same, and the shipped nginx answers them once)
    set("history-store", {data: {search: own(state), n: me.v}});
  }
  function follow(room) {
    if (room.ended) {            // no more polls: the page is an ordinary link now
      me.role = null; me.code = null;
      return show(["ended"]);
    }
    me.ticket = room.ticket;
    if (me.gather !== null && room.gather !== me.gather) me.following = true;
    me.gather = room.gather;
    me.exploring = room.explore;
    if (room.explore) {
      me.v = 0;                  // when the teacher brings everyone back: the state again
      return show(["explore"]);
    }
    if (!me.following) return show(["left"]);
    show(["following"]);
    if (room.v !== me.v) {
      me.v = room.v;
      if (canon(room.state) !== canon(window.location.search)) apply(room.state);
      else me.applied.push(canon(room.state));
    }
  }

  function poll() {
    me.timer = null;
    if (!me.code) return;
    var report = me.polls++ % REPORT_EVERY === 0 || me.told !== me.following;
    var query = "";
    if (me.role === "follower") {
      query = "?" + (report ? "client=" + me.client + "&following=" + (me.following ? "1" : "0")
                            : "following=0") +
        (me.ticket ? "&ticket=" + encodeURIComponent(me.ticket) : "");
      if (!report && me.ticket && me.skew !== null) {
        query += "&at=" + Math.floor((Date.now() + me.skew) / SHARE_MS);
      }
      if (report) me.told = me.following;
    }
    var asked = me.code, role = me.role;
    fetch(prefix() + "_class/" + me.code + query, {cache: "no-store",
                                                   credentials: "same-origin"})
      .then(function (r) {
        return r.json().then(function (body) { return {status: r.status, body: body}; });
      })
      .then(function (got) {
        // the class this poll asked about ended, or the page joined another, meanwhile
        if (me.code !== asked || me.role !== role) return;
        var room = got.body;
        if (got.status === 404 || got.status === 400) {
          if (me.role === "teacher") return show(["teacher", "unavailable"]);
          me.code = null;
          return show(["unknown"]);
        }
        if (got.status === 429) { me.code = null; return show(["limited"]); }
        if (room.sync === "unavailable" || got.status !== 200) {
          return show([me.role === "teacher" ? "teacher" : "idle", "unavailable"]);
        }
        // the server's clock less this one's: a shared reply is older than it says,
        // so the largest difference seen is the nearest
        if (typeof room.now === "number") {
          var skew = room.now - Date.now();
          me.skew = me.skew === null ? skew : Math.max(me.skew, skew);
        }
        if (me.role === "teacher") {
          set("class-count", {children: String(room.followers)});
          me.explore = room.explore;
          return teacherState();
        }
        follow(room);
      })
      .catch(function () {
        if (me.code === asked) show([me.role === "teacher" ? "teacher" : "idle", "unavailable"]);
      })
      .then(function () {
        if (me.code && me.code === asked && !me.timer) me.timer = setTimeout(poll, POLL_MS);
      });
  }
  function join(code) {
    me.role = "follower"; me.code = code; me.following = true; me.v = 0; me.gather = null;
    me.polls = 0;
    me.applied = []; me.ticket = "";
    show(["following"]);
    if (me.timer) { clearTimeout(me.timer); me.timer = null; }
    poll();
  }

  // the first render is done (its link came): the page can follow, or lead again
  function begin() {
    me.started = true;
    var saved = null;
    try { saved = JSON.parse(window.sessionStorage.getItem(KEY) || "null"); }
    catch (e) { saved = null; }
    if (saved && saved.code && saved.secret && (!opened || opened === saved.code)) {
      me.role = "teacher"; me.code = saved.code; me.secret = saved.secret;
      showRoom(saved);
      teacherState();
      poll();
    } else if (opened) {
      join(opened.replace(/[\s-]/g, "").toUpperCase());
    }
  }

  window.dash_clientside = Object.assign({}, window.dash_clientside, {
    classroom: {
      start: function (n, link) {
        if (me.role === "teacher") return;
        var base = window.location.origin + window.location.pathname;
        me.code = null; me.secret = null;
        send("POST", {state: typeof link === "string" ? link : "", base: base})
          .then(function (room) {
            if (!room.secret) return show(["idle", "unavailable"]);
            me.role = "teacher"; me.code = room.code; me.secret = room.secret;
            me.sent = canon(link); me.explore = false;
            try {
              window.sessionStorage.setItem(KEY, JSON.stringify({
                code: room.code, secret: room.secret, join: room.join, qr: room.qr}));
            } catch (e) { /* private mode: this page only */ }
            showRoom(room);
            teacherState();
            poll();
          })
          .catch(function () { show(["idle", "unavailable"]); });
      },
      join: function (n, submits, typed) {
        var code = String(typed || "").replace(/[\s-]/g, "").toUpperCase();
        if (code) join(code);
      },
      follow: function () {
        if (me.role !== "follower") return;
        me.following = true; me.v = 0; me.polls = 0;
        if (me.timer) { clearTimeout(me.timer); me.timer = null; }
        poll();
      },
      explore: function () { if (me.role === "teacher") teacherWrite({explore: true}); },
      gather: function () {
        if (me.role === "teacher") teacherWrite({explore: false, gather: true});
      },
      end: function () { if (me.role === "teacher") teacherWrite({end: true}); },
      fold: function () { me.folded = true; if (me.role === "teacher") teacherState(); },
      unfold: function () { me.folded = false; if (me.role === "teacher") teacherState(); },
      linkChanged: function (link) {
        if (!me.started) return begin();
        if (typeof link !== "string") return;
        if (me.role === "teacher") return publish(link);
        if (me.role === "follower" && me.following && !me.exploring && me.applied.length &&
            me.applied.indexOf(canon(link)) < 0) {
          me.following = false;      // the student moved a control
          show(["left"]);
        }
      }
    }
  });
})();
