"""Tests for racemj.guidance.sticks: strict stick CSV reading and resampling to the control rate."""

from __future__ import annotations

import numpy as np
import pytest

from racemj.errors import RacemjError
from racemj.guidance.sticks import STICK_COLUMNS, load_sticks, read_sticks, resample_sticks


def _write(tmp_path, text, name="sticks.csv"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def _ramp_csv(t, cols, header):
    lines = [",".join(header)]
    for k in range(len(t)):
        lines.append(",".join(repr(float(v)) for v in [t[k], *[c[k] for c in cols]]))
    return "\n".join(lines) + "\n"


def test_linear_ramps_resample_exactly(tmp_path):
    # irregular recording times, linear sticks: linear interpolation is exact at any rate
    rng = np.random.default_rng(0)
    t = np.concatenate([[0.25], 0.25 + np.cumsum(rng.uniform(0.002, 0.03, 60))])
    lin = [lambda s: 0.1 + 0.4 * (s - 0.25), lambda s: -0.5 + 0.6 * (s - 0.25),
           lambda s: 0.3 - 0.5 * (s - 0.25), lambda s: 0.2 * (s - 0.25) - 0.1]
    cols = [f(t) for f in lin]
    path = _write(tmp_path, _ramp_csv(t, cols, ["time_s", "throttle", "roll", "pitch", "yaw"]))
    for rate in (100.0, 500.0, 1000.0, 333.0):
        out = load_sticks(path, rate)
        n = int(np.floor((t[-1] - t[0]) * rate + 1e-9)) + 1
        assert out.shape == (n, 4) and out.dtype == np.float64 and out.flags.c_contiguous
        tk = t[0] + np.arange(n) / rate
        assert tk[-1] <= t[-1] + 1e-12
        for j, f in enumerate(lin):
            np.testing.assert_allclose(out[:, j], f(tk), rtol=0, atol=1e-12)


def test_column_order_and_t_name(tmp_path):
    text = "yaw,t,pitch,throttle,roll\n0.1,0,0.2,0.3,0.4\n0.1,1,0.2,0.3,0.4\n"
    times, values = read_sticks(_write(tmp_path, text))
    np.testing.assert_array_equal(times, [0.0, 1.0])
    np.testing.assert_array_equal(values[0], [0.3, 0.4, 0.2, 0.1])   # throttle, roll, pitch, yaw


def test_microseconds_conversion(tmp_path):
    text = ("time_s,throttle_us,roll_us,pitch_us,yaw_us\n"
            "0.0,1000,1000,1500,2000\n"
            "0.1,2000,1750,1250,1500\n"
            "0.2,1350,1500,1500,1500\n")
    _, values = read_sticks(_write(tmp_path, text))
    np.testing.assert_allclose(values, [[0.0, -1.0, 0.0, 1.0], [1.0, 0.5, -0.5, 0.0], [0.35, 0.0, 0.0, 0.0]])
    # mixed units per column are allowed: each column says its own
    text = "time_s,throttle_us,roll,pitch,yaw_us\n0,1500,0.5,-0.25,1600\n"
    _, values = read_sticks(_write(tmp_path, text))
    np.testing.assert_allclose(values, [[0.5, 0.5, -0.25, 0.2]])


def test_sample_and_hold(tmp_path):
    text = "t,throttle,roll,pitch,yaw\n0.0,0.0,0,0,0\n0.01,0.5,1,0,0\n0.025,1.0,-1,0,0\n0.03,0.2,0,0,0\n"
    path = _write(tmp_path, text)
    out = load_sticks(path, 200.0, hold=True)   # samples at 0, .005, .01, .015, .02, .025, .03
    np.testing.assert_allclose(out[:, 0], [0.0, 0.0, 0.5, 0.5, 0.5, 1.0, 0.2])
    np.testing.assert_allclose(out[:, 1], [0, 0, 1, 1, 1, -1, 0])
    lin = load_sticks(path, 200.0)
    np.testing.assert_allclose(lin[:, 0], [0.0, 0.25, 0.5, 2 / 3 * 0.5 + 1 / 3 * 1.0, 1 / 3 * 0.5 + 2 / 3 * 1.0,
                                           1.0, 0.2], atol=1e-12)


def test_single_sample_and_blank_lines(tmp_path):
    out = load_sticks(_write(tmp_path, "t,throttle,roll,pitch,yaw\n\n0.5,0.4,0,0,0\n\n"), 1000.0)
    np.testing.assert_array_equal(out, [[0.4, 0.0, 0.0, 0.0]])


def test_utf8_bom_accepted(tmp_path):
    path = _write(tmp_path, "\ufefft,throttle,roll,pitch,yaw\n0,0,0,0,0\n".encode("utf-8"))
    assert read_sticks(path)[1].shape == (1, 4)


H = "time_s,throttle,roll,pitch,yaw\n"
BAD = [
    # (file content, substrings the message must contain)
    ("", ["empty file"]),
    ("   \n\n", ["empty file"]),
    (H, ["no samples"]),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", ["binary file", "offset"]),
    ("time_s,throttle,roll,pitch,yaw\n0,0.5,0,0,0\n".encode("latin-1") + b"1,0.5,0,\xe9,0\n", ["not UTF-8", "0xe9"]),
    ("throttle,roll,pitch,yaw\n0.5,0,0,0\n", ["line 1", "time column"]),
    ("t,time_s,throttle,roll,pitch,yaw\n0,0,0.5,0,0,0\n", ["line 1", "exactly one time column"]),
    ("time_s,throttle,roll,pitch\n0,0.5,0,0\n", ["line 1", "yaw or yaw_us"]),
    ("time_s,throttle,throttle_us,roll,pitch,yaw\n0,0.5,1500,0,0,0\n", ["only one of throttle and throttle_us"]),
    ("time_s,throttle,roll,pitch,yaw,aux1\n0,0.5,0,0,0,1\n", ["line 1, column 6", "'aux1'", "unknown column"]),
    ("time_s,throttle,roll,roll,pitch,yaw\n0,0.5,0,0,0,0\n", ["line 1, column 4", "used once"]),
    (H + "0,0.5,0,0,0\n0.1,0.5,0,0\n", ["line 3", "5 comma-separated values"]),
    (H + "0,0.5,0,0,0\n0.1,0.5,nan,0,0\n", ["line 3, column roll", "'nan'", "finite"]),
    (H + "0,0.5,0,inf,0\n", ["line 2, column pitch", "finite"]),
    (H + "0,0.5,0,abc,0\n", ["line 2, column pitch", "'abc'", "a number"]),
    (H + "0,0.5,0,,0\n", ["line 2, column pitch", "a number"]),
    (H + "0,0.5,0,0,0\n0.2,0.5,0,0,0\n0.1,0.5,0,0,0\n", ["line 4, column time_s", "'0.1'", "strictly increasing"]),
    (H + "0,0.5,0,0,0\n0,0.5,0,0,0\n", ["line 3, column time_s", "strictly increasing"]),
    (H + "0,1.5,0,0,0\n", ["line 2, column throttle", "'1.5'", "0..1"]),
    (H + "0,-0.5,0,0,0\n", ["line 2, column throttle", "0..1"]),
    (H + "0,0.5,-1.01,0,0\n", ["line 2, column roll", "-1..1"]),
    (H + "0,0.5,0,0,1200\n", ["line 2, column yaw", "'1200'", "yaw_us"]),
    ("time_s,throttle_us,roll_us,pitch_us,yaw_us\n0,990,1500,1500,1500\n", ["line 2, column throttle_us", "'990'",
                                                                           "1000..2000"]),
    ("time_s,throttle_us,roll_us,pitch_us,yaw_us\n0,1000,1500,2012,1500\n", ["line 2, column pitch_us", "1000..2000"]),
]


@pytest.mark.parametrize("content, parts", BAD)
def test_bad_inputs(tmp_path, content, parts):
    path = _write(tmp_path, content)
    with pytest.raises(RacemjError) as err:
        load_sticks(path, 500.0)
    msg = str(err.value)
    assert msg.startswith(str(path))
    for part in parts:
        assert part in msg, msg


def test_missing_file(tmp_path):
    with pytest.raises(RacemjError, match="cannot read"):
        load_sticks(tmp_path / "nope.csv", 500.0)


@pytest.mark.parametrize("rate", [0.0, -10.0, float("nan"), "500", True])
def test_bad_rate(tmp_path, rate):
    path = _write(tmp_path, H + "0,0.5,0,0,0\n1,0.5,0,0,0\n")
    with pytest.raises(RacemjError, match="rate_hz"):
        load_sticks(path, rate)


def test_resample_arrays_directly():
    t = np.array([0.0, 1.0])
    v = np.array([[0.0, -1.0, 0.0, 1.0], [1.0, 1.0, 0.5, -1.0]])
    out = resample_sticks(t, v, 4.0)
    np.testing.assert_allclose(out[:, 0], [0, 0.25, 0.5, 0.75, 1.0])
    np.testing.assert_allclose(out[:, 3], [1, 0.5, 0, -0.5, -1])
    assert STICK_COLUMNS == ("throttle", "roll", "pitch", "yaw")
