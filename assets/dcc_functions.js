// Slider tooltip transforms (Dash looks them up in window.dccFunctions).
window.dccFunctions = window.dccFunctions || {};
// b/a from the slider's exponent, written as the app writes it everywhere (format.fmt):
// 4 significant digits, powers of ten as 1.023×10⁵ kg².
window.dccFunctions.pow10 = function (exponent) {
  var sup = {"-": "⁻", "0": "⁰", "1": "¹", "2": "²", "3": "³", "4": "⁴", "5": "⁵", "6": "⁶",
             "7": "⁷", "8": "⁸", "9": "⁹"};
  var v = Math.pow(10, exponent);
  var e = Math.floor(Math.log10(v));
  var text;
  if (e >= -3 && e < 5) {
    text = String(Number(v.toPrecision(Math.max(4, e + 1))));
  } else {
    var parts = v.toExponential(3).split("e");
    var mant = parts[0].replace(/\.?0+$/, "");
    var exp = String(parseInt(parts[1], 10)).replace(/[-0-9]/g, function (c) { return sup[c]; });
    text = mant + "×10" + exp;
  }
  return text.replace("-", "−") + " kg²";
};
