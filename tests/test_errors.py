"""Bad input: every public function raises ParameterError naming parameter, unit, range, value.

The message format is ``{name} must be {allowed} [{unit}], got {repr(value)}`` (errors.py),
e.g. ``m must be a finite number > 0 [kg], got -3.0``.
"""

import dataclasses
import math

import numpy as np
import pytest

import suspdash as sd

S = sd.Suspension(m=300.0, f_n=1.0, zeta=0.3)
RESP = sd.half_sine_response(S, 1e5, 2.0)

# parameter → (call with that parameter set to v, unit, allowed-range text, lower-bound kind)
#   kind: "strict" (> 0), "closed" (>= 0), "none" (any finite number)
PARAMETERS = {
    "Suspension.m": (lambda v: sd.Suspension(m=v, f_n=1.0, zeta=0.3), "m", "kg", "strict"),
    "Suspension.f_n": (lambda v: sd.Suspension(m=300.0, f_n=v, zeta=0.3), "f_n", "Hz", "strict"),
    "Suspension.zeta": (lambda v: sd.Suspension(m=300.0, f_n=1.0, zeta=v), "zeta", "-", "closed"),
    "regulate.ba": (lambda v: sd.regulate(S, v), "ba", "kg²", "closed"),
    "regulate.a": (lambda v: sd.regulate(S, 1e5, a=v), "a", "1/(N²·s)", "strict"),
    "riccati_F.ba": (lambda v: sd.riccati_F(S, v), "ba", "kg²", "closed"),
    "half_sine_response.ba": (lambda v: sd.half_sine_response(S, v, 2.0), "ba", "kg²", "closed"),
    "half_sine_response.f_in": (lambda v: sd.half_sine_response(S, 1e5, v), "f_in", "Hz",
                                "strict"),
    "half_sine_response.Z": (lambda v: sd.half_sine_response(S, 1e5, 2.0, Z=v), "Z", "N", "none"),
    "half_sine_response.t": (lambda v: sd.half_sine_response(S, 1e5, 2.0, t=v), "t", "s", "none"),
    "half_sine_force.t": (lambda v: sd.half_sine_force(v, 2.0), "t", "s", "none"),
    "half_sine_force.f_in": (lambda v: sd.half_sine_force(0.1, v), "f_in", "Hz", "strict"),
    "half_sine_force.Z": (lambda v: sd.half_sine_force(0.1, 2.0, Z=v), "Z", "N", "none"),
    "default_duration.ba": (lambda v: sd.default_duration(S, v, 2.0), "ba", "kg²", "closed"),
    "default_duration.f_in": (lambda v: sd.default_duration(S, 1e5, v), "f_in", "Hz", "strict"),
    "response_metrics.ba": (lambda v: sd.response_metrics(RESP, ba=v), "ba", "kg²", "closed"),
    "response_metrics.a": (lambda v: sd.response_metrics(RESP, a=v), "a", "1/(N²·s)", "strict"),
    "response_grid.f_in": (lambda v: sd.response_grid(sd.regulate(S, 1e5), v), "f_in", "Hz",
                           "strict"),
}
ALLOWED = {"strict": "a finite number > 0", "closed": "a finite number >= 0",
           "none": "a finite number"}

BAD_VALUES = {   # kind → (value, applies to which lower-bound kinds)
    "negative": (-3.0, {"strict", "closed"}),
    "negative-int": (-1, {"strict", "closed"}),
    "zero": (0.0, {"strict"}),
    "nan": (math.nan, {"strict", "closed", "none"}),
    "+inf": (math.inf, {"strict", "closed", "none"}),
    "-inf": (-math.inf, {"strict", "closed", "none"}),
    "numpy-nan": (np.float64("nan"), {"strict", "closed", "none"}),
    "string": ("300", {"strict", "closed", "none"}),
    "none": (None, {"strict", "closed", "none"}),
    "bool": (True, {"strict", "closed", "none"}),
    "numpy-bool": (np.True_, {"strict", "closed", "none"}),
    "complex": (1 + 0j, {"strict", "closed", "none"}),
    "list-of-strings": (["1", "2"], {"strict", "closed", "none"}),
}

CASES = []
for pname, (call, name, unit, kind) in PARAMETERS.items():
    for bad, (value, kinds) in BAD_VALUES.items():
        if kind not in kinds:
            continue
        if value is None and pname in ("half_sine_response.t", "response_metrics.ba"):
            continue                      # None means the default (window; own b/a)
        CASES.append(pytest.param(call, name, unit, kind, value, id=f"{pname}-{bad}"))


def _check_message(err, name, unit, allowed_start, shown):
    msg = str(err)
    assert msg.startswith(f"{name} must be {allowed_start}"), msg
    assert f"[{unit}]" in msg, msg
    assert msg.endswith(f"got {shown}"), msg
    assert err.name == name and err.unit == unit


@pytest.mark.parametrize(("call", "name", "unit", "kind", "value"), CASES)
def test_bad_scalar_is_rejected_with_a_full_message(call, name, unit, kind, value):
    with pytest.raises(sd.ParameterError) as info:
        call(value)
    assert isinstance(info.value, ValueError)
    _check_message(info.value, name, unit, ALLOWED[kind], repr(value))


def test_parameter_error_is_a_value_error():
    assert issubclass(sd.ParameterError, ValueError)
    with pytest.raises(ValueError, match=r"^m must be a finite number > 0 \[kg\], got -3\.0$"):
        sd.Suspension(m=-3.0, f_n=1.0, zeta=0.3)


# ------------------------------------------------------------------ arrays
ARRAY_PARAMETERS = {   # the parameters that take a 1-D array: (call, name, unit, kind)
    "regulate.ba": PARAMETERS["regulate.ba"],
    "riccati_F.ba": PARAMETERS["riccati_F.ba"],
    "half_sine_response.t": PARAMETERS["half_sine_response.t"],
    "half_sine_force.t": PARAMETERS["half_sine_force.t"],
}
BAD_ARRAYS = {   # kind → (array, the element or object the message must show)
    "element-nan": (np.array([1.0, np.nan, 2.0]), "nan"),
    "element-+inf": (np.array([1.0, np.inf]), "inf"),
    "element--inf": ([1.0, -np.inf], "-inf"),
    "element-negative": (np.array([1.0, -2.0, -5.0]), "-2.0"),
    "2-d": (np.ones((2, 2)), None),
    "empty": (np.array([]), None),
    "strings": (np.array(["1", "2"]), None),
    "ragged": ([1.0, [2.0, 3.0]], None),
    "bools": (np.array([True, False]), None),
}
ARRAY_CASES = []
for pname, (call, name, unit, kind) in ARRAY_PARAMETERS.items():
    for bad, (value, shown) in BAD_ARRAYS.items():
        if bad == "element-negative" and kind == "none":
            continue                                      # negative times are allowed
        marks = []
        ARRAY_CASES.append(pytest.param(call, name, unit, kind, value, shown,
                                        id=f"{pname}-{bad}", marks=marks))


@pytest.mark.parametrize(("call", "name", "unit", "kind", "value", "shown"), ARRAY_CASES)
def test_bad_array_is_rejected_with_a_full_message(call, name, unit, kind, value, shown):
    with pytest.raises(sd.ParameterError) as info:
        call(value)
    if shown is None:          # the whole object is shown (repr, cut to 60 characters)
        text = repr(value)
        shown = text if len(text) <= 60 else text[:57] + "..."
    _check_message(info.value, name, unit, ALLOWED[kind], shown)


@pytest.mark.parametrize("call", [
    pytest.param(lambda v: sd.half_sine_response(S, v, 2.0), id="half_sine_response"),
    pytest.param(lambda v: sd.default_duration(S, v, 2.0), id="default_duration"),
])
def test_ba_must_be_a_single_number_for_a_response(call):
    ba = [1e4, 1e5]
    with pytest.raises(sd.ParameterError) as info:
        call(ba)
    _check_message(info.value, "ba", "kg²", "a single finite number >= 0", repr(ba))


def test_long_value_is_shortened_in_the_message():
    value = "x" * 200
    with pytest.raises(sd.ParameterError) as info:
        sd.Suspension(m=value, f_n=1.0, zeta=0.3)
    assert str(info.value).endswith("got " + repr(value)[:57] + "...")


# ------------------------------------------------------------------ response_grid.n
@pytest.mark.parametrize("n", [100, 0, -5, 2001.0, True, "2001", None],
                         ids=["below-101", "zero", "negative", "float", "bool", "string", "none"])
def test_response_grid_n(n):
    with pytest.raises(sd.ParameterError) as info:
        sd.response_grid(sd.regulate(S, 1e5), 2.0, n=n)
    _check_message(info.value, "n", "samples", "an integer >= 101", repr(n))


# ------------------------------------------------------------------ objects, not numbers
def test_critical_ba_takes_a_validated_suspension():
    """critical_ba has no numeric parameter: a Suspension cannot hold a bad value."""
    with pytest.raises(sd.ParameterError, match=r"^zeta must be a finite number >= 0 \[-\]"):
        dataclasses.replace(S, zeta=-0.1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        S.zeta = -0.1  # type: ignore[misc]
    with pytest.raises(TypeError, match="s must be a Suspension, got dict"):
        sd.critical_ba({"m": 300.0, "f_n": 1.0, "zeta": 0.3})


@pytest.mark.parametrize(("call", "message"), [
    (lambda: sd.regulate((300.0, 1.0, 0.3), 1e5), "s must be a Suspension, got tuple"),
    (lambda: sd.riccati_F(None, 1e5), "s must be a Suspension, got NoneType"),
    (lambda: sd.half_sine_response("s", 1e5, 2.0), "s must be a Suspension, got str"),
    (lambda: sd.default_duration(3, 1e5, 2.0), "s must be a Suspension, got int"),
    (lambda: sd.response_metrics(S), "resp must be a HalfSineResponse, got Suspension"),
], ids=["regulate", "riccati_F", "half_sine_response", "default_duration", "response_metrics"])
def test_wrong_object_is_a_type_error(call, message):
    with pytest.raises(TypeError, match=message):
        call()


def test_valid_edge_values_are_accepted():
    """The closed ends of the ranges: ζ = 0, b/a = 0, Z = 0 or negative, t < 0, ints."""
    sd.Suspension(m=1, f_n=1, zeta=0)
    assert sd.regulate(S, 0).k1 == 0
    assert np.all(sd.half_sine_response(S, 1e5, 2.0, Z=0.0).acceleration == 0)
    assert sd.half_sine_response(S, 1e5, 2.0, Z=-1.0).force.min() < 0
    assert sd.half_sine_force(-1.0, 2.0)[0] == 0
    assert sd.response_metrics(RESP, ba=0.0).cost > 0          # a·u² only
