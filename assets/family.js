// A b/a step drawn in the browser from the b/a family (suspdash/ui/family.py): the
// server computed every number at each of the slider's positions; this selects the
// position of the slider's value and hands each part to its component (set_props). A
// step off the positions, before the family has come, or off the live tab is the
// server's: it goes there through the b/a step store.
(function () {
  var decoded = new WeakMap();    // a family's typed arrays, decoded once per family
  var handed = 0;

  function bytes(spec) {
    var bin = atob(spec.bdata);
    var out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out.buffer;
  }
  function floats(spec) { return new Float32Array(bytes(spec)); }
  function arrays(family) {
    var hit = decoded.get(family);
    if (hit) return hit;
    var y = floats(family.y), width = y.length / family.n, rows = [];
    for (var k = 0; k < family.n; k++) rows.push(y.subarray(k * width, (k + 1) * width));
    hit = {t: floats(family.t), passive: floats(family.passive), rows: rows};
    decoded.set(family, hit);
    return hit;
  }
  // The family's position of exponent x, or -1 when x is none of them.
  function position(family, x) {
    var k = Math.round((x - family.x0) / family.dx);
    if (k < 0 || k >= family.n || Math.abs(family.x0 + k * family.dx - x) > 1e-9) return -1;
    return k;
  }
  function patch(ops) {
    var p = new window.dash_clientside.Patch();
    ops.forEach(function (op) { p.assign(op[0], op[1]); });
    return p;
  }
  function sameKey(a, b) { return JSON.stringify(a) === JSON.stringify(b); }

  function draw(family, k, x, drag, store, link, toggle) {
    var set = window.dash_clientside.set_props, a = arrays(family);
    set("graph-locus", {figure: patch(family.locus[k]).build()});
    set("graph-kappa", {figure: patch(family.kappa[k]).build()});
    var accel = new window.dash_clientside.Patch();
    if (store.grid !== "family") {     // the server drew another grid: the family's now
      accel.assign(["data", 0, "x"], a.t).assign(["data", 0, "y"], a.passive)
        .assign(["data", 1, "x"], a.t);
    }
    accel.assign(["data", 1, "y"], a.rows[k]).assign(["data", 1, "name"], family.name);
    set("graph-accel", {figure: accel.build()});
    // the tables now, not after the plots (the store's callback runs after them)
    window.dash_clientside.readouts.draw(family.readouts[k], "live", "readout-tables");
    set("readouts", {data: family.readouts[k]});
    var alts = family.alts[k];
    set("graph-locus-box", {"aria-label": alts.locus});
    set("graph-kappa-box", {"aria-label": alts.kappa});
    set("graph-accel-box", {"aria-label": alts.accel});
    set("ba-value", {children: family.label[k]});
    set("input-ba", {value: family.box[k]});
    if (store.msg) set("message", {children: []});
    if (store.notice) set("notice", {children: []});      // a preset's: until the next step
    if (!drag && typeof link === "string") {    // a drag writes the link on release
      set("link-store", {data: link.replace(/([?&]ba=)[^&]*/,
                                            "$1" + encodeURIComponent(family.box[k]))});
    }
    if (!(Array.isArray(toggle) && toggle.indexOf("on") >= 0)) {
      set("toggle-control", {value: ["on"]});   // b/a moved: the regulator is on
    }
    if (store.params.ba === 0) set("control-ba", {"data-off": null});   // its thumb too
    var params = Object.assign({}, store.params, {ba: family.ba[k]});
    set("view-store", {data: Object.assign({}, store, {
      params: params, x: x, grid: "family", msg: false, notice: false, dragged: drag})});
  }

  // A family is asked for once the state asking for it has stayed this long [ms].
  var ASK_AFTER_MS = 400;
  var lastAsk = null;

  window.dash_clientside = Object.assign({}, window.dash_clientside, {
    family: {
      ask: function (request) {
        lastAsk = request;
        return new Promise(function (resolve) {
          setTimeout(function () {
            resolve(lastAsk === request ? request : window.dash_clientside.no_update);
          }, ASK_AFTER_MS);
        });
      },
      baStep: function (value, dragValue, family, store, link, toggle, view) {
        var ctx = window.dash_clientside.callback_context;
        var fired = ((ctx && ctx.triggered) || []).map(function (t) { return t.prop_id; });
        var drag = fired.indexOf("slider-ba.drag_value") >= 0 &&
          fired.indexOf("slider-ba.value") < 0;
        var x = drag ? dragValue : value;
        if (typeof x !== "number" || !store || !store.params) return;  // the first render
        // a release that lags its drag's last move (dcc.Slider after a fast touch drag
        // commits the value of the move before): the thumb is at the drag's value, so
        // that is the step, and the slider's value follows it
        if (!drag && fired.indexOf("slider-ba.drag_value") >= 0 &&
            typeof dragValue === "number" && dragValue !== value) {
          x = dragValue;
          window.dash_clientside.set_props("slider-ba", {value: x});
        }
        if (drag && dragValue === value) return;      // the slider syncing drag_value
        // shown already (a link, a preset, Back set the slider; a release after a drag
        // still writes the link)
        if (store.x === x && !(store.dragged && !drag)) return;
        var k = family && view === "live" && sameKey(family.key, store.fkey)
          ? position(family, x) : -1;
        if (k < 0) {
          window.dash_clientside.set_props("ba-step",
                                           {data: {value: x, drag: drag, n: ++handed}});
          return;
        }
        draw(family, k, x, drag, store, link, toggle);
      }
    }
  });
})();
