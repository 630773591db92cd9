"""Rowe's relation as Eq. 5 (workflow/scripts/stress_dilatancy.py): the smoothed rates are
exact where the series is quadratic, the range starts at the onset of dilation and ends
past the peak, and the slopes at several sigma3 give back a known cohesion and phi_cs,
zero for a cohesionless input."""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import stress_dilatancy as sd  # noqa: E402


def eq5_series(sigma3, phi_cs_deg, c, n=41, contract=0.3, dilate=-40.0, noise=0.0, seed=0):
    """A series obeying Eq. 5 exactly: e_v = contract e_a + dilate e_a^2 / 2 (compression
    positive), so de_v/de_1 = contract + dilate e_a crosses zero and the sample dilates
    ever faster; q grows with the dilatancy, so its peak is the last record."""
    ea = np.linspace(0.0, 0.001 * (n - 1), n)
    ev = contract * ea + 0.5 * dilate * ea * ea
    rng = np.random.default_rng(seed)
    ev = ev + noise * rng.standard_normal(n)
    t = math.tan(math.pi / 4 + math.radians(phi_cs_deg) / 2)
    D = 1 - (contract + dilate * ea)
    ratio = (t * t + 2 * c / sigma3 * t) * D
    return pd.DataFrame({"eps_a": ea, "eps_v": ev, "sigma_xx": sigma3, "sigma_yy": sigma3,
                         "sigma_zz": ratio * sigma3, "q": (ratio - 1) * sigma3})


def test_the_smoothed_rate_is_exact_on_a_quadratic_series_ends_included():
    df = eq5_series(1e6, 30, 0)
    rate = sd.dilatancy_rate(df["eps_a"], df["eps_v"], window=7)
    exact = 0.3 - 40.0 * df["eps_a"].to_numpy()
    assert np.allclose(rate, exact, rtol=0, atol=1e-10)
    with pytest.raises(ValueError, match="window 2"):
        sd.dilatancy_rate(df["eps_a"], df["eps_v"], window=2)


def test_the_range_runs_from_the_onset_of_dilation_to_past_the_peak():
    df = eq5_series(1e6, 30, 0)
    # a peak in the middle and a fall after it
    df.loc[30:, "q"] = df["q"].iloc[30] - np.arange(len(df) - 30) * 1e3
    D, R, ea = sd.stress_dilatancy_range(df, past_peak=0.005)
    rate = 0.3 - 40.0 * df["eps_a"].to_numpy()
    first = int(np.argmax(rate < 0))  # de_v/de_1 = 0 at e_a = 0.0075
    assert ea[0] == pytest.approx(df["eps_a"].iloc[first]) and ea[-1] == pytest.approx(0.030 + 0.005)
    assert (D > 1).all()
    # a series that never dilates before its peak has no range
    contracting = eq5_series(1e6, 30, 0, dilate=0.0)
    assert len(sd.stress_dilatancy_range(contracting)[0]) == 0


@pytest.mark.parametrize("c", [0.0, 50e3])
def test_the_slopes_at_several_sigma3_give_back_c_and_phi_cs(c):
    phi = 31.0
    sigma3 = [0.5e6, 1e6, 2e6, 4e6]
    K = []
    for s3 in sigma3:
        D, R, _ = sd.stress_dilatancy_range(eq5_series(s3, phi, c), past_peak=0.01)
        K.append(sd.fit_through_origin(D, R))
        # each line goes through the origin, whatever c: an intercept cannot show cohesion
        slope, intercept = sd.fit_line(D, R)
        assert abs(intercept) < 1e-6 * slope
    k_cs, B, c_fit, phi_fit = sd.cohesion_from_slopes(sigma3, K)
    assert phi_fit == pytest.approx(phi, abs=1e-9)
    assert c_fit == pytest.approx(c, abs=1e-6 * 1e6)
    if c == 0:
        assert abs(B) < 1e-9
    else:
        assert K[0] > K[-1]  # the slope grows as sigma3 falls


def test_one_confining_stress_cannot_tell_cohesion():
    with pytest.raises(ValueError, match="at least two confining stresses"):
        sd.cohesion_from_slopes([1e6, 1e6], [3.0, 3.0])


def test_noise_in_the_volume_is_smoothed_not_amplified():
    # 1e-6 strain noise on e_v: a plain central difference over 1e-3 strain records moves
    # the rate by ~1e-3; the 9-record parabola by half of that or less.
    df = eq5_series(1e6, 30, 0, noise=1e-6, seed=3)
    exact = 0.3 - 40.0 * df["eps_a"].to_numpy()
    plain = np.gradient(df["eps_v"].to_numpy(), df["eps_a"].to_numpy())
    smooth = sd.dilatancy_rate(df["eps_a"], df["eps_v"], window=9)
    inner = slice(3, -3)
    assert np.abs(smooth - exact)[inner].max() < 0.5 * np.abs(plain - exact)[inner].max()
