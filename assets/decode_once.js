// Typed arrays decoded once. The server sends arrays as {dtype, bdata} (base64), and
// plotly.js decodes every such object afresh on each Plotly.react, so react takes every
// typed-array trace for changed and redraws it, also when a Patch moved only a label.
// Here each {dtype, bdata} object (the one Dash keeps until a Patch replaces it) is decoded
// once into a typed array that is then passed on every call: an unchanged array is the
// same object, and Plotly.react redraws only what a step changed.
(function () {
  var TYPES = {
    f4: Float32Array, f8: Float64Array, i1: Int8Array, u1: Uint8Array, u1c: Uint8ClampedArray,
    i2: Int16Array, u2: Uint16Array, i4: Int32Array, u4: Uint32Array
  };
  var decoded = new WeakMap();

  function isSpec(v) {
    return v !== null && typeof v === "object" && typeof v.bdata === "string" &&
      TYPES.hasOwnProperty(v.dtype);
  }
  function decode(spec) {
    var hit = decoded.get(spec);
    if (hit) return hit;
    var bin = atob(spec.bdata);
    var bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    var Type = TYPES[spec.dtype];
    var flat = new Type(bytes.buffer);
    var out = flat;
    if (spec.shape) {   // "rows, columns": rows of views, as plotly.js decodes them
      var dims = String(spec.shape).split(",").map(Number);
      if (dims.length === 2 && dims[0] * dims[1] === flat.length) {
        out = [];
        for (var r = 0; r < dims[0]; r++) out.push(flat.subarray(r * dims[1], (r + 1) * dims[1]));
      } else {
        return spec;   // a shape this does not handle: plotly.js decodes it
      }
    }
    decoded.set(spec, out);
    return out;
  }
  // A copy of `obj` with its specs (two levels deep: x, marker.color, ...) decoded; the
  // objects Dash holds are never changed.
  function withArrays(obj, depth) {
    var copy = null;
    for (var key in obj) {
      if (!Object.prototype.hasOwnProperty.call(obj, key)) continue;
      var v = obj[key], nv = v;
      if (isSpec(v)) nv = decode(v);
      else if (depth > 0 && v !== null && typeof v === "object" && !Array.isArray(v)) {
        nv = withArrays(v, depth - 1);
      }
      if (nv !== v) {
        if (!copy) copy = Object.assign({}, obj);
        copy[key] = nv;
      }
    }
    return copy || obj;
  }
  function traces(data) {
    return Array.isArray(data) ? data.map(function (t) { return withArrays(t, 1); }) : data;
  }
  function wrap(Plotly) {
    if (!Plotly || typeof Plotly.react !== "function" || Plotly.react.__decodeOnce) return;
    var react = Plotly.react;
    Plotly.react = function (gd, data, layout, config) {
      if (data && !Array.isArray(data) && typeof data === "object" && data.data) {
        data = Object.assign({}, data, {data: traces(data.data)});   // react(gd, figure)
      } else {
        data = traces(data);
      }
      return react.call(this, gd, data, layout, config);
    };
    Plotly.react.__decodeOnce = true;
  }
  if (window.Plotly) {
    wrap(window.Plotly);
  } else {   // plotly.js loads after the assets: wrap it as it arrives
    var held;
    Object.defineProperty(window, "Plotly", {
      configurable: true,
      get: function () { return held; },
      set: function (v) { held = v; wrap(v); }
    });
  }
})();
