// Slider tooltip transforms (Dash looks them up in window.dccFunctions).
window.dccFunctions = window.dccFunctions || {};
window.dccFunctions.pow10 = function (exponent) {
  var v = Math.pow(10, exponent);
  return v.toExponential(2).replace("e+", "×10^").replace("e-", "×10^-") + " kg²";
};
