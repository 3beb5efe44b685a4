"""Component ids, in one place (a contract for external checks)."""

URL = "url"                    # dcc.Location: the link the page was opened with
LINK = "link-store"            # the link of the state shown (assets/suspdash.js writes it)
HISTORY = "history-store"      # {search, n}: set on Back/Forward (assets/suspdash.js)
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
READOUTS = "readouts"          # dcc.Store: the live readout tables' data (readouts.py)
READOUT_TABLES = "readout-tables"   # where they are drawn from it (assets/readouts.js)
MESSAGE = "message"
NOTICE = "notice"              # what else a preset set (no error: a polite notice)
VIEW_STORE = "view-store"
BA_STEP = "ba-step"            # {value, drag, n}: a b/a step the browser hands to the server
FAMILY = "family-store"        # the b/a family of the state shown (suspdash/ui/family.py)
FAMILY_REQUEST = "family-request"   # {params, lang, present}: the family a settled step needs
FAMILY_ASK = "family-ask"      # that request, once the state has stayed settled a moment
PRESET = "preset"          # pattern-matching type: {"type": PRESET, "index": name}

SLIDERS = {"zeta": SLIDER_ZETA, "m": SLIDER_M, "f_n": SLIDER_FN, "ba": SLIDER_BA,
           "f_in": SLIDER_FIN}
#: Each slider's number box (a text input: what was typed reaches the app as typed).
BOXES = {"zeta": "input-zeta", "m": "input-m", "f_n": "input-fn", "ba": "input-ba",
         "f_in": "input-fin"}

LANG_SWITCH = "lang-switch"
TABS = "tabs"
TAB_LIVE, TAB_PAPER, TAB_EQUATIONS = "tab-live", "tab-paper", "tab-equations"
EQUATIONS = "equations"
PAPER_STORE = "paper-store"          # the view store, passed on only while its tab is shown
EQUATIONS_STORE = "equations-store"
EQUATIONS_DOC = "equations-doc"      # the Equations tab's MathML (equations.equations_doc)
SWEEP_BUTTON = "sweep-button"
SWEEP_SPEED = "sweep-speed"
SWEEP_INTERVAL = "sweep-interval"
SWEEP_STORE = "sweep-store"          # direction of the b/a sweep (+1 up, −1 down)
EXPORT = "export"                    # pattern-matching type: {"type": EXPORT, "index": kind}
DOWNLOAD = "download"
I18N = "i18n"                        # pattern-matching type: {"type": I18N, "key": text key}

#: The paper's figures shown in the "Paper figures" tab, in the paper's order.
PAPER_KEYS = ("2-1", "3-1", "3-2", "3-3", "3-4", "3-5", "3-6", "3-7",
              "4-2", "4-3", "4-4", "4-5", "4-6", "4-7")


def graph_box(gid: str) -> str:
    """Id of the box around graph ``gid`` (it carries the graph's text alternative)."""
    return f"{gid}-box"


def paper_graph(key: str) -> str:
    """Graph id of the paper's figure ``key``, e.g. ``graph-paper-3-4``."""
    return f"graph-paper-{key}"

# the Design tab (cost formulation, comfort, frequency response)
TAB_DESIGN = "tab-design"
DESIGN_STORE = "design-store"
DESIGN_FORM = "design-form"
SLIDER_STROKE = "slider-stroke"
INPUT_STROKE = "input-stroke"       # its number box
INPUT_ZETA_MIN = "input-zeta-min"
INPUT_TS = "input-ts"
#: Every number box: each commits its text on Enter or on leaving it (n_submit, n_blur).
NUMBER_BOXES = (*BOXES.values(), INPUT_Z, INPUT_STROKE, INPUT_ZETA_MIN, INPUT_TS)
CHECK_WK = "check-wk"
DESIGN_READOUTS = "design-readouts"
DESIGN_MESSAGE = "design-message"
GRAPH_DESIGN = {"locus": "graph-design-locus", "accel": "graph-design-accel",
                "weighted": "graph-design-weighted", "frequency": "graph-design-frequency"}

# presentation mode and the phone's control bar
PAGE = "page"
PRESENT_BUTTON = "present-button"
MORE_CONTROLS = "more-controls"      # presentation mode: the other sliders, one tap away
MORE_CONTROLS_BAR = "more-controls-bar"   # the same from the phone's b/a bar
CONTROLS = "controls"
BA_CONTROL = "control-ba"

# the errata, at the foot of every view
ERRATA = "errata"                    # the <details> element (also the link's #errata)
ERRATA_LIST = "errata-list"          # its list, drawn in the language shown
ERRATA_STORE = "errata-store"        # the list's items (words and MathML), by language

# a class follows the teacher (suspdash/ui/classroom.py, assets/classroom.js)
CLASS_PANEL = "class-panel"
CLASS_START = "class-start"          # start a class: the teacher's page
CLASS_CODE = "class-code"            # the room's code, large
CLASS_QR = "class-qr"                # the QR code of the join link (an SVG image)
CLASS_LINK = "class-link"            # the join link
CLASS_COUNT = "class-count"          # how many follow
CLASS_EXPLORE = "class-explore"      # let the class explore
CLASS_GATHER = "class-gather"        # bring everyone back to the teacher's state
CLASS_END = "class-end"              # end the class
CLASS_FOLD = "class-fold"            # fold the code and the QR code away (and back)
CLASS_UNFOLD = "class-unfold"
CLASS_JOIN_CODE = "class-join-code"  # a code typed on a student's page
CLASS_JOIN = "class-join"
CLASS_FOLLOW = "class-follow"        # follow the teacher again
