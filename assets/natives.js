// The engine's own String.prototype.trim, parseInt and parseFloat back. Dash's polyfill
// bundle (core-js 2) replaces them in Chromium with JavaScript versions because the
// engine no longer counts U+180E as white space (Unicode 6.3 dropped it); plotly.js calls
// them for every colour it parses, several thousand times a redraw, and the replacements
// cost ~8 ms of a ζ step. A fresh frame still holds the engine's functions.
(function () {
  var frame = document.createElement("iframe");
  frame.style.display = "none";
  frame.setAttribute("aria-hidden", "true");
  (document.body || document.documentElement).appendChild(frame);
  try {
    var w = frame.contentWindow;
    if (w && w.String && w.parseInt) {
      String.prototype.trim = w.String.prototype.trim;
      window.parseInt = Number.parseInt = w.parseInt;
      window.parseFloat = Number.parseFloat = w.parseFloat;
    }
  } finally {
    frame.remove();
  }
})();
