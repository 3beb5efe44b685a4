// The errata list, drawn in the browser from its store (suspdash/ui/layout.py,
// errata_items): each item words and equations, an equation given as MathML elements
// ([tag, attributes, ...children]) made in the MathML namespace, which Chromium draws.
(function () {
  var MATHML = "http://www.w3.org/1998/Math/MathML";
  function node(n) {
    if (typeof n === "string") return document.createTextNode(n);
    var el = document.createElementNS(MATHML, n[0]);
    for (var name in n[1] || {}) el.setAttribute(name, n[1][name]);
    n.slice(2).forEach(function (c) { el.appendChild(node(c)); });
    return el;
  }
  function item(parts) {
    var li = document.createElement("li");
    (parts || []).forEach(function (p) {
      if (typeof p === "string") { li.appendChild(document.createTextNode(p)); return; }
      // each equation in a box of its own, which scrolls sideways when wider than the line
      // (focusable: a keyboard scrolls it too)
      var box = document.createElement("span");
      box.className = "m";
      box.tabIndex = 0;
      box.appendChild(node(p));
      li.appendChild(box);
    });
    return li;
  }
  window.dash_clientside = Object.assign({}, window.dash_clientside, {
    mathml: {
      // the items (layout.errata_items) and the list's id
      draw: function (items, list) {
        var ul = document.getElementById(list);
        if (ul) ul.replaceChildren.apply(ul, (items || []).map(item));
      }
    }
  });
})();
