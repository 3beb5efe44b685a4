// The errata list and the Equations tab, drawn in the browser from their stores
// (suspdash/ui/layout.py errata_items, suspdash/ui/equations.py equations_doc): words and
// equations, an equation given as MathML elements ([tag, attributes, ...children]) made
// in the MathML namespace, which the browser draws itself (no script typesets them).
(function () {
  var MATHML = "http://www.w3.org/1998/Math/MathML";
  function node(n) {
    if (typeof n === "string") return document.createTextNode(n);
    var el = document.createElementNS(MATHML, n[0]);
    for (var name in n[1] || {}) el.setAttribute(name, n[1][name]);
    n.slice(2).forEach(function (c) { el.appendChild(node(c)); });
    return el;
  }
  // each equation in a box of its own, which scrolls sideways when wider than its line
  // (focusable: a keyboard scrolls it too)
  function box(tag, className, equation) {
    var el = document.createElement(tag);
    el.className = className;
    el.tabIndex = 0;
    el.appendChild(node(equation));
    return el;
  }
  function sentence(el, parts) {
    (parts || []).forEach(function (p) {
      el.appendChild(typeof p === "string" ? document.createTextNode(p) : box("span", "m", p));
    });
    return el;
  }
  function item(parts) { return sentence(document.createElement("li"), parts); }
  function element(tag, className, text) {
    var el = document.createElement(tag);
    if (className) el.className = className;
    if (text) el.textContent = text;
    return el;
  }
  function section(sec) {
    var el = element("section", "eqs");
    el.id = "eq-" + sec.key;
    el.appendChild(element("h3", "", sec.title));
    sec.items.forEach(function (it) {
      if (it.math) {
        var eq = element("div", "eq");
        eq.appendChild(box("div", "math", it.math));
        if (it.tag) eq.appendChild(element("span", "tag", "(" + it.tag + ")"));
        el.appendChild(eq);
      } else if (it.note) {
        el.appendChild(element("p", "note", it.note));
      } else if (it.erratum) {
        el.appendChild(sentence(element("p", "erratum"), it.erratum));
      }
    });
    return el;
  }
  window.dash_clientside = Object.assign({}, window.dash_clientside, {
    mathml: {
      // the items (layout.errata_items) and the list's id
      draw: function (items, list) {
        var ul = document.getElementById(list);
        if (ul) ul.replaceChildren.apply(ul, (items || []).map(item));
      },
      // the Equations tab (equations_doc) into the element ``id``
      equations: function (doc, id) {
        var panel = document.getElementById(id);
        if (!panel || !doc) return;
        panel.replaceChildren.apply(panel, [element("p", "intro", doc.intro)]
          .concat(doc.sections.map(section)));
      }
    }
  });
})();
