"""suspdash: the LQ optimal regulator of a 1-DOF vehicle suspension, in closed form.

References
----------
.. [1] 宮部 道夫, 阿知波 重春 (Miyabe and Achiwa), "サスペンション最適化の一考察"
   [A study of suspension optimisation]. The equation, figure and table numbers in
   suspdash, (3·6), Fig. 4-2, Table 4-1, are the paper's; docs/errata.md lists its
   misprints and the corrections implemented here. The journal, volume, year and pages
   are not in the text of the paper the project works from (an OCR).

Examples
--------
>>> import suspdash as sd
>>> s = sd.Suspension(m=300.0, f_n=1.0, zeta=0.3)
>>> r = sd.regulate(s, ba=1e5)
>>> round(float(r.kappa1), 6)   # κ₁ = R₁ − 1 (3·3)
0.452966
"""

from .comfort import (
    ComfortMetrics,
    comfort_bands,
    comfort_metrics,
    weighted_acceleration,
    weighted_metrics,
    wk_response,
)
from .errors import ParameterError
from .frequency import (
    acceleration_response,
    acceleration_spectrum,
    acceleration_state_space,
    half_sine_spectrum,
)
from .loop import ClosedLoop, closed_loop
from .lq import LQ_FORMS, LQResult, lq_regulate
from .metrics import ResponseMetrics, response_metrics
from .model import Suspension
from .regulator import (
    RegulatorResult,
    ZetaSweep,
    critical_ba,
    regulate,
    regulate_zeta,
    riccati_F,
)
from .response import HalfSineResponse, gain_response, half_sine_force, half_sine_response
from .timegrid import default_duration, response_grid

__all__ = [
    "LQ_FORMS",
    "ClosedLoop",
    "ComfortMetrics",
    "HalfSineResponse",
    "LQResult",
    "ParameterError",
    "RegulatorResult",
    "ResponseMetrics",
    "Suspension",
    "ZetaSweep",
    "acceleration_response",
    "acceleration_spectrum",
    "acceleration_state_space",
    "closed_loop",
    "comfort_bands",
    "comfort_metrics",
    "critical_ba",
    "default_duration",
    "gain_response",
    "half_sine_force",
    "half_sine_response",
    "half_sine_spectrum",
    "lq_regulate",
    "regulate",
    "regulate_zeta",
    "response_grid",
    "response_metrics",
    "riccati_F",
    "weighted_acceleration",
    "weighted_metrics",
    "wk_response",
]
