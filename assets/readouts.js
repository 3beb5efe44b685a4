// The live readout tables, drawn in the browser from their store (suspdash/ui/readouts.py:
// the data the server sends, the container, the clientside callback). The elements are
// the ones readouts.tables() builds from the same data for the report: table, caption,
// thead, th scope=row, td.
(function () {
  function el(tag, text, attrs) {
    var node = document.createElement(tag);
    if (text) node.textContent = text;
    for (var name in attrs || {}) node.setAttribute(name, attrs[name]);
    return node;
  }
  function row(r) {
    var tr = el("tr");
    tr.appendChild(el("th", r[0], {scope: "row"}));
    r[1].forEach(function (cell) { tr.appendChild(el("td", cell)); });
    tr.appendChild(el("td", r[2], {"class": "unit"}));
    return tr;
  }
  function table(t) {
    var node = el("table", null, {"class": "readout-table", id: t.id});
    node.appendChild(el("caption", t.caption));
    if (t.head) {
      var head = el("tr");
      t.head.forEach(function (c) { head.appendChild(el("th", c)); });
      node.appendChild(el("thead")).appendChild(head);
    }
    var body = node.appendChild(el("tbody"));
    t.rows.forEach(function (r) { body.appendChild(row(r)); });
    return node;
  }
  var shown = new WeakMap();      // container → the data drawn in it (as JSON)
  window.dash_clientside = Object.assign({}, window.dash_clientside, {
    readouts: {
      // the tables' data (readouts.readout_data), the tab shown, the container's id; a
      // container not in the page yet (the tab just shown) is drawn once it is. A b/a
      // step drawn from the b/a family calls this at once, and its store's callback
      // then finds the tables drawn already.
      draw: function (data, view, container) {
        var tries = 0, json = JSON.stringify(data || []);
        (function fill() {
          var box = document.getElementById(container);
          if (box && shown.get(box) !== json) {
            box.replaceChildren.apply(box, (data || []).map(table));
            shown.set(box, json);
          } else if (!box && view === "live" && ++tries < 30) {
            window.requestAnimationFrame(fill);
          }
        })();
      }
    }
  });
})();
