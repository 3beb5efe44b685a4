// Clientside callbacks: they need no server round trip (see suspdash/ui/callbacks.py).
(function () {
  // The link in the address bar. A change by the control that made the current history
  // entry, within SETTLE_MS of the last change (a key held down, a sweep, a drag),
  // replaces that entry; a change after a pause, or by another control (a preset right
  // after a key press), makes a new one: Back goes to the state before a run of one
  // control's steps, not through each, and never skips another control's.
  var SETTLE_MS = 1000;
  var last = 0;          // when the link was last changed (0: the next change is an entry)
  var written = false;   // the first render's link: it completes the opened one
  var n = 0;
  var control = null;    // the id of the control the user last worked
  var entryControl = null;   // ... when the current entry was made or last replaced
  function worked(event) {
    var el = event.target && event.target.closest ? event.target.closest("[id]") : null;
    control = el ? el.id : null;
  }
  // a press, a key, a committed text box (it commits when it loses the focus)
  ["pointerdown", "keydown", "change"].forEach(function (type) {
    document.addEventListener(type, worked, true);
  });
  window.addEventListener("popstate", function () {
    last = 0;
    written = true;
    // Back/Forward is a link change: the main callback takes it from the history store
    if (window.dash_clientside && window.dash_clientside.set_props) {
      window.dash_clientside.set_props("history-store",
                                       {data: {search: window.location.search, n: ++n}});
    }
  });
  // a message's close button empties it (the next accepted step would too)
  document.addEventListener("click", function (event) {
    var button = event.target.closest && event.target.closest(".message-close");
    var box = button && button.closest(".message[id]");
    if (box && window.dash_clientside && window.dash_clientside.set_props) {
      window.dash_clientside.set_props(box.id, {children: []});
    }
  });
  // All parameters, opened over the plots, close with Esc (the focus back on the button
  // that opened them) or a click outside them.
  function closeControls() {
    var panel = document.getElementById("controls");
    if (!panel || !panel.classList.contains("expanded")) return false;
    var set = window.dash_clientside && window.dash_clientside.set_props;
    if (!set) return false;
    set("controls", {className: "panel controls"});
    set("more-controls", {"aria-expanded": "false"});
    set("more-controls-bar", {"aria-expanded": "false"});
    return true;
  }
  document.addEventListener("keydown", function (event) {
    if (event.key !== "Escape" || !closeControls()) return;
    var opener = ["more-controls-bar", "more-controls"].map(function (id) {
      return document.getElementById(id);
    }).filter(function (el) { return el && el.offsetParent !== null; })[0];
    if (opener) opener.focus();
  });
  document.addEventListener("click", function (event) {
    var panel = document.getElementById("controls");
    if (panel && event.target instanceof Node && !panel.contains(event.target)) closeControls();
  });
  window.suspdashLink = function (query) {
    if (typeof query !== "string") return;
    if (!written) {          // the first render completes the link it was opened with
      written = true;
      if (query !== window.location.search) window.history.replaceState(null, "", query);
      return;
    }
    if (query === window.location.search) return;
    var now = Date.now();
    if (now - last > SETTLE_MS || control !== entryControl) {
      window.history.pushState(null, "", query);
    } else {
      window.history.replaceState(null, "", query);
    }
    last = now;
    entryControl = control;
  };
})();
window.dash_clientside = Object.assign({}, window.dash_clientside, {
  suspdash: {
    writeLink: function (query) { window.suspdashLink(query); },
    // Play/pause: the interval runs while playing.
    sweepToggle: function (nClicks, disabled) {
      var play = disabled !== false;
      return [!play, play ? "sweep-button playing" : "sweep-button", play ? "true" : "false"];
    },
    // One tick: move the b/a exponent by `step` decades, turning round at 10⁰ and 10¹⁰.
    // A tick the timer fired just before a pause took effect moves nothing.
    sweepTick: function (n, value, direction, step, paused) {
      if (paused) return [window.dash_clientside.no_update, window.dash_clientside.no_update];
      var dir = direction === -1 ? -1 : 1;
      var x = (typeof value === "number" ? value : 5) + dir * (step || 0.1);
      if (x >= 10) { x = 10; dir = -1; }
      if (x <= 0) { x = 0; dir = 1; }
      return [Math.round(x * 100) / 100, dir];
    },
    // The page title and <html lang> follow the language (the titles are
    // i18n.TEXT["page_title"]; the first page already comes with both, see app.py).
    setTitle: function (lang) {
      var ja = lang === "ja";
      document.title = ja ? "suspdash: LQ 最適サスペンション レギュレータ"
                          : "suspdash: LQ optimal suspension regulator";
      document.documentElement.lang = ja ? "ja" : "en";
    },
    // Presentation mode on: ask for the full screen (the click allows it); off: leave it.
    fullScreen: function () {
      var page = document.getElementById("page");
      var turningOn = !(page && page.classList.contains("present"));
      var doc = document.documentElement;
      if (turningOn && !document.fullscreenElement && doc.requestFullscreen) {
        doc.requestFullscreen().catch(function () { /* refused: the mode works without */ });
      } else if (!turningOn && document.fullscreenElement && document.exitFullscreen) {
        document.exitFullscreen().catch(function () {});
      }
    },
    // All parameters (presentation mode's button, the phone's in the b/a bar): they open
    // over the plots, and close again (also by Esc or a click outside, below).
    moreControls: function (nClicks, barClicks, className) {
      var open = !(className || "").split(" ").includes("expanded");
      var expanded = open ? "true" : "false";
      return [open ? "panel controls expanded" : "panel controls", expanded, expanded];
    }
  }
});
