// SHIM over Dash's own components of dash 4.5.2 (dcc 4.5.5: Slider, RadioItems,
// Checklist, Tabs), which take no aria props;
// tests/test_shims.py pins these versions. It fixes, for WCAG 2.1 AA
// (tests/test_browser_a11y.py fails without it; tests/test_browser_shims.py watches
// Dash's own components for each condition on a plain page, to drop the part Dash fixes):
// - sliders(): a slider's thumb has no name: named by the slider's
//   <label id="<slider>-label"> (the <label for> of the number box beside it); the b/a
//   thumb also says its value in kg² (aria-valuetext), or at b/a = 0, which is not on
//   the slider, the text the server puts in its control's data-off (the regulator off);
// - optionLists(): RadioItems and Checklist render role=listbox with role=option labels
//   around native inputs (an interactive role holding a focusable control): they become
//   a radiogroup / group of plain labelled inputs, named by <label for=<id>>;
// - tabs() and the keydown listener: the tabs of dcc.Tabs are divs no key reaches:
//   role=tab, focusable, Enter or Space selects, the arrow keys (Home, End) move along.
// Applied on every change of the page outside the plots and readouts (a MutationObserver),
// each fix only when missing. What it costs a step is within the noise of bench/shims.py
// (without it: b/a 0.95–0.96×, ζ 0.93× the time and CPU, 3–4 rounds of 8 faster).
(function () {
  function set(el, name, value) {
    if (el.getAttribute(name) !== value) el.setAttribute(name, value);
  }
  function labelOf(id) {
    return id ? document.getElementById(id + "-label") : null;
  }
  function sliders() {
    document.querySelectorAll(".dash-slider-container[id]").forEach(function (box) {
      var label = labelOf(box.id);
      box.querySelectorAll("[role=slider], input").forEach(function (el) {
        if (label) set(el, "aria-labelledby", label.id);
        var now = el.getAttribute("aria-valuenow");
        var off = box.id === "slider-ba" && box.closest("[data-off]");
        if (off) {
          set(el, "aria-valuetext", off.getAttribute("data-off"));
        } else if (box.id === "slider-ba" && now !== null && window.dccFunctions &&
                   window.dccFunctions.pow10) {
          set(el, "aria-valuetext", window.dccFunctions.pow10(parseFloat(now)));
        }
      });
    });
  }
  function optionLists() {
    document.querySelectorAll(".dash-options-list").forEach(function (list) {
      set(list, "role", list.classList.contains("dash-radioitems") ? "radiogroup" : "group");
      var label = labelOf(list.id);
      if (label) set(list, "aria-labelledby", label.id);
    });
    document.querySelectorAll(".dash-options-list-option[role], .dash-options-list-option" +
                              "[aria-selected]").forEach(function (option) {
      option.removeAttribute("role");
      option.removeAttribute("aria-selected");
    });
  }
  function tabs() {
    document.querySelectorAll(".tab-container").forEach(function (list) {
      set(list, "role", "tablist");
      list.querySelectorAll(".tab").forEach(function (tab) {
        set(tab, "role", "tab");
        set(tab, "tabindex", "0");
        set(tab, "aria-selected", tab.classList.contains("tab--selected") ? "true" : "false");
      });
    });
  }
  function fix() {
    sliders();
    optionLists();
    tabs();
  }
  var KEYS = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 };
  document.addEventListener("keydown", function (event) {
    var tab = event.target.closest && event.target.closest(".tab-container .tab");
    if (!tab) return;
    var all = Array.prototype.slice.call(tab.parentNode.querySelectorAll(".tab"));
    var i = all.indexOf(tab), next = null;
    if (event.key === "Enter" || event.key === " ") {
      event.preventDefault();
      tab.click();
      return;
    }
    if (KEYS[event.key]) next = all[(i + KEYS[event.key] + all.length) % all.length];
    if (event.key === "Home") next = all[0];
    if (event.key === "End") next = all[all.length - 1];
    if (next) {
      event.preventDefault();
      next.focus();
    }
  });
  // Changes inside a plot or the readout tables need no fix (a slider step redraws three
  // plots and a table: thousands of nodes).
  var QUIET = ".js-plotly-plot, .readouts";
  function onChange(records) {
    for (var i = 0; i < records.length; i++) {
      var t = records[i].target;
      if (!(t.closest && t.closest(QUIET))) { fix(); return; }
    }
  }
  function start() {
    fix();
    new MutationObserver(onChange).observe(document.body, {
      childList: true, subtree: true, attributes: true,
      // no "class": Plotly changes classes all the time; a tab selected swaps the content
      attributeFilter: ["aria-valuenow", "aria-selected", "role", "data-off"]
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
