"""The statistics of realizations (workflow/scripts/ensemble_stats.py) on synthetic data
with a known answer: the interval's formula, the recovery of a known paired difference,
its coverage, and the three verdict words."""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "workflow" / "scripts"))
import ensemble_stats as es  # noqa: E402


def test_estimate_is_the_student_t_interval_of_the_mean():
    e = es.estimate([1.0, 2.0, 3.0, 4.0, 5.0])
    assert e.n == 5 and e.mean == 3.0
    assert e.sd == pytest.approx(math.sqrt(2.5), rel=1e-12)
    # t(0.975, 4) = 2.7764451...: half-width t sd / sqrt(n)
    assert e.half_width == pytest.approx(2.7764451051977987 * math.sqrt(2.5) / math.sqrt(5), rel=1e-9)


def test_one_value_or_none_has_no_interval_and_non_finite_values_are_left_out():
    assert not es.estimate([4.0]).resolved and es.estimate([4.0]).mean == 4.0
    assert es.estimate([]).n == 0
    e = es.estimate([1.0, float("nan"), 3.0, float("inf")])
    assert e.n == 2 and e.mean == 2.0
    assert es.estimate([4.0]).text() == "4 (R = 1)"


def test_a_paired_difference_recovers_the_known_shift_that_the_skeleton_scatter_hides():
    skeleton = np.random.default_rng(7).normal(10.0, 3.0, size=8)  # shared by both variants of r
    noise = np.array([0.1, -0.1, 0.05, -0.05, 0.12, -0.12, 0.02, -0.02])  # mean exactly 0
    b = skeleton
    a = skeleton + 0.5 + noise                                   # A is B plus 0.5
    d = es.paired_difference(a, b)
    assert d.mean == pytest.approx(0.5, abs=1e-12)
    assert d.sd == pytest.approx(np.std(noise, ddof=1), rel=1e-9)
    assert d.lo > 0, "the pair removes the skeleton's scatter"
    unpaired = es.estimate(a).lo - es.estimate(b).hi
    assert unpaired < 0, "without the pairing the two intervals overlap"
    assert es.verdict(d, +1) == es.HOLDS and es.verdict(d, -1) == es.FAILS


def test_relative_paired_difference_divides_by_b_per_realization():
    d = es.paired_differences([11.0, 22.0], [10.0, 20.0], relative=True)
    assert np.allclose(d, [0.1, 0.1])
    with pytest.raises(ValueError, match="every realization"):
        es.paired_difference([1.0, 2.0], [1.0])


@pytest.mark.parametrize("n", [3, 5])
def test_the_95_percent_interval_covers_the_true_mean_difference_95_percent_of_the_time(n):
    rng = np.random.default_rng(2026 + n)
    trials, covered = 4000, 0
    for _ in range(trials):
        b = rng.normal(1.0, 1.0, size=n)
        a = b + 0.3 + rng.normal(0.0, 0.2, size=n)
        d = es.paired_difference(a, b)
        covered += d.lo <= 0.3 <= d.hi
    # binomial sd at p = 0.95: sqrt(0.95 * 0.05 / 4000) = 0.0034; +-4 sd
    assert abs(covered / trials - 0.95) < 0.014, covered / trials


def test_the_three_words():
    up = es.Estimate(5, 1.0, 0.5, 0.2, 1.8)
    down = es.Estimate(5, -1.0, 0.5, -1.8, -0.2)
    either = es.Estimate(5, 0.1, 0.5, -0.5, 0.7)
    alone = es.Estimate(1, 0.1, math.nan, math.nan, math.nan)
    assert es.verdict(up, +1) == "holds" and es.verdict(up, -1) == "fails"
    assert es.verdict(down, -1) == "holds" and es.verdict(down, +1) == "fails"
    assert es.verdict(either, +1) == "not resolved" and es.verdict(either, -1) == "not resolved"
    assert es.verdict(either, 0) == "holds" and es.verdict(up, 0) == "fails"
    assert es.verdict(alone, +1) == "not resolved" and es.verdict(alone, 0) == "not resolved"
    assert es.combine(["holds", "holds"]) == "holds"
    assert es.combine(["holds", "not resolved"]) == "not resolved"
    assert es.combine(["holds", "fails", "not resolved"]) == "fails"


def test_mean_curve_averages_on_the_common_strain_range():
    c1 = pd.DataFrame({"eps_a": [0.0, 0.001, 0.002, 0.003], "q": [0.0, 1.0, 2.0, 3.0]})
    c2 = pd.DataFrame({"eps_a": [0.0, 0.001, 0.002], "q": [0.0, 3.0, 4.0]})
    m = es.mean_curve([c1, c2])
    assert list(m["eps_a"]) == [0.0, 0.001, 0.002]
    assert np.allclose(m["q"], [0.0, 2.0, 3.0])
    assert np.allclose(m["q_sd"], [0.0, math.sqrt(2), math.sqrt(2)])
    assert np.isnan(es.mean_curve([c1])["q_sd"]).all()
