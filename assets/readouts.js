// The live readout tables as one Dash component, suspdash_components.ReadoutTables
// (suspdash/ui/readouts.py): the same elements as readouts.tables() builds from the same
// data (table, caption, thead, th scope=row, td), drawn by React from one prop. As 83
// html components they cost every store update of a step a selector each.
(function () {
  function h() {
    return window.React.createElement.apply(null, arguments);
  }
  function row(r, i) {
    var cells = r[1].map(function (c, j) { return h("td", {key: j}, c); });
    return h("tr", {key: i}, h("th", {scope: "row"}, r[0]), cells,
             h("td", {className: "unit"}, r[2]));
  }
  function table(t) {
    var head = t.head ? h("thead", null, h("tr", null, t.head.map(function (c, i) {
      return h("th", {key: i}, c);
    }))) : null;
    return h("table", {key: t.id, id: t.id, className: "readout-table"},
             h("caption", null, t.caption), head, h("tbody", null, t.rows.map(row)));
  }
  function ReadoutTables(props) {
    return h("div", {id: props.id, className: props.className},
             (props.data || []).map(table));
  }
  window.suspdash_components = Object.assign(window.suspdash_components || {},
                                             {ReadoutTables: ReadoutTables});
})();
