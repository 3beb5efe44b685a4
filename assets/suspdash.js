// Clientside callbacks: they need no server round trip (see suspdash/ui/callbacks.py).
window.dash_clientside = Object.assign({}, window.dash_clientside, {
  suspdash: {
    // Play/pause: the interval runs while playing.
    sweepToggle: function (nClicks, disabled) {
      var play = disabled !== false;
      return [!play, play ? "sweep-button playing" : "sweep-button", play ? "true" : "false"];
    },
    // One tick: move the b/a exponent by `step` decades, turning round at 10⁰ and 10¹⁰.
    sweepTick: function (n, value, direction, step) {
      var dir = direction === -1 ? -1 : 1;
      var x = (typeof value === "number" ? value : 5) + dir * (step || 0.1);
      if (x >= 10) { x = 10; dir = -1; }
      if (x <= 0) { x = 0; dir = 1; }
      return [Math.round(x * 100) / 100, dir];
    },
    // The page title and <html lang> follow the language (the titles are
    // i18n.TEXT["page_title"]; the first page already comes with both, see app.py).
    setTitle: function (lang) {
      var ja = lang === "ja";
      document.title = ja ? "suspdash: LQ 最適サスペンション レギュレータ"
                          : "suspdash: LQ optimal suspension regulator";
      document.documentElement.lang = ja ? "ja" : "en";
    },
    // Presentation mode on: ask for the full screen (the click allows it); off: leave it.
    fullScreen: function () {
      var page = document.getElementById("page");
      var turningOn = !(page && page.classList.contains("present"));
      var doc = document.documentElement;
      if (turningOn && !document.fullscreenElement && doc.requestFullscreen) {
        doc.requestFullscreen().catch(function () { /* refused: the mode works without */ });
      } else if (!turningOn && document.fullscreenElement && document.exitFullscreen) {
        document.exitFullscreen().catch(function () {});
      }
    },
    // Presentation mode: the other sliders open over the plots, and close again.
    moreControls: function (nClicks, className) {
      var open = !(className || "").split(" ").includes("expanded");
      return [open ? "panel controls expanded" : "panel controls", open ? "true" : "false"];
    }
  }
});
