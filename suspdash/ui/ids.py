"""Component ids, in one place (a contract for external checks)."""

URL = "url"
GRAPH_LOCUS = "graph-locus"
GRAPH_KAPPA = "graph-kappa"
GRAPH_ACCEL = "graph-accel"
SLIDER_ZETA = "slider-zeta"
SLIDER_M = "slider-m"
SLIDER_FN = "slider-fn"
SLIDER_BA = "slider-ba"
SLIDER_FIN = "slider-fin"
INPUT_Z = "input-Z"
TOGGLE_CONTROL = "toggle-control"
BA_VALUE = "ba-value"
READOUTS = "readouts"
MESSAGE = "message"
VIEW_STORE = "view-store"
PRESET = "preset"          # pattern-matching type: {"type": PRESET, "index": name}

SLIDERS = {"zeta": SLIDER_ZETA, "m": SLIDER_M, "f_n": SLIDER_FN, "ba": SLIDER_BA,
           "f_in": SLIDER_FIN}
