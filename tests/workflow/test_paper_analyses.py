"""The paper's two cohesion analyses (Mohr-Coulomb of peak states, Fig. 9; Rowe
stress-dilatancy, Fig. 12) recover known values from synthetic triaxial series, and the
paper-vs-ours claims over realizations say "holds" for a cohesionless input and "fails"
for a cohesive one, and trends are judged by paired differences."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import paper_vs_ours  # noqa: E402
import triaxial_metrics  # noqa: E402


def passive_ratio(phi_deg):
    return math.tan(math.radians(45 + phi_deg / 2)) ** 2


def series_with_peak(s3, s1_peak, n=21, peak_at=12):
    """A series whose q peaks at record `peak_at` with sigma_zz = s1_peak there."""
    ea = np.linspace(0, 0.15, n)
    shape = np.minimum(ea / ea[peak_at], 1.0) - 0.3 * np.maximum(ea - ea[peak_at], 0.0) / 0.15
    s1 = s3 + (s1_peak - s3) * shape
    return pd.DataFrame({"eps_a": ea, "eps_v": -0.1 * ea, "sigma_xx": s3, "sigma_yy": s3, "sigma_zz": s1, "q": s1 - s3})


def mohr_coulomb_frames(phi_deg, c, variant):
    N = passive_ratio(phi_deg)
    return {f"{variant}/{s3}": series_with_peak(s3, s3 * N + 2 * c * math.sqrt(N)) for s3 in (0.5e6, 1e6, 2e6, 4e6)}


def test_mohr_coulomb_fit_recovers_the_envelope_of_the_peak_circles():
    frames = mohr_coulomb_frames(31.0, 75e3, "x")
    peaks = [triaxial_metrics.peak_principal_stresses(d) for d in frames.values()]
    phi, c = triaxial_metrics.fit_mohr_coulomb([a for a, _ in peaks], [b for _, b in peaks])
    assert phi == pytest.approx(31.0, abs=1e-9)
    assert c == pytest.approx(75e3, rel=1e-9)
    assert all(math.isnan(v) for v in triaxial_metrics.fit_mohr_coulomb([3e6], [1e6]))


def rows_for(frames):
    """paper_vs_ours' Mohr-Coulomb rows of frames keyed 'variant/sigma3/r'."""
    paths = list(frames)
    labels = [f"r{p.split('/')[2]}/loose_{p.split('/')[1]}/{p.split('/')[0]}" for p in paths]
    return paper_vs_ours.mohr_coulomb_rows(paths, labels, read=frames.__getitem__)


def realizations_of(phi_deg, c, variant, scatter):
    """Three realizations whose friction angles scatter by +-scatter degrees about phi."""
    out = {}
    for r, dphi in zip((1, 2, 3), (-scatter, 0.0, scatter)):
        out.update({f"{k}/{r}": v for k, v in mohr_coulomb_frames(phi_deg + dphi, c, variant).items()})
    return out


def test_mohr_coulomb_rows_hold_for_frictional_strength_and_fail_for_cohesion():
    frames = {**realizations_of(22.0, 0.0, "clean", 0.5), **realizations_of(30.0, 0.0, "k0.2_d0.75", 0.7)}
    numbers, claims = rows_for(frames)
    assert len(numbers) == 2 and "φ = 30" in numbers[1]
    assert all(t.rstrip().endswith("|") for t in claims)
    raise_phi = [c for c in claims if "raise the apparent friction" in c]
    assert len(raise_phi) == 1 and raise_phi[0].endswith("**holds** |") and "| 3 |" in raise_phi[0]
    intercepts = [c for c in claims if "meets the origin" in c]
    assert len(intercepts) == 2 and all(c.endswith("**holds** |") for c in intercepts)
    # cohesion instead of friction: same clean sand, hydrates add c = 200-400 kPa at 22°
    coh = {}
    for r, c in zip((1, 2, 3), (200e3, 300e3, 400e3)):
        coh.update({f"{k}/{r}": v for k, v in mohr_coulomb_frames(22.0 + 0.1 * r, c, "k0.2_d0.75").items()})
    _, claims = rows_for({**realizations_of(22.0, 0.0, "clean", 0.5), **coh})
    hyd_c = [c for c in claims if "c of k0.2_d0.75 − 0" in c]
    assert hyd_c[0].endswith("**fails** |")
    added = [c for c in claims if "add no cohesion" in c]
    assert added[0].endswith("**fails** |")
    assert [c for c in claims if "raise the apparent friction" in c][0].endswith("**not resolved** |")


def test_one_realization_resolves_nothing():
    numbers, claims = rows_for({**{f"{k}/1": v for k, v in mohr_coulomb_frames(22.0, 0.0, "clean").items()},
                                **{f"{k}/1": v for k, v in mohr_coulomb_frames(30.0, 0.0, "k0.2").items()}})
    assert all(c.endswith("**not resolved** |") for c in claims), claims
    assert "(R = 1)" in numbers[0]


def rowe_series(K, b, s3=1e6, n=41, peak_at=25):
    """eps_v quadratic in eps_a (np.gradient exact inside), so D = 1 - d eps_v/d eps_a is
    known; sigma1/sigma3 = K D + b up to the peak record, falling after it."""
    ea = np.linspace(0, 0.1, n)
    ev = 0.2 * ea - 4.0 * ea ** 2          # compaction first, then dilation
    D = 1 - (0.2 - 8.0 * ea)
    R = K * D + b
    R[peak_at + 1:] = R[peak_at] - 0.5 * (ea[peak_at + 1:] - ea[peak_at]) / 0.1
    return pd.DataFrame({"eps_a": ea, "eps_v": ev, "sigma_xx": s3, "sigma_yy": s3, "sigma_zz": R * s3, "q": (R - 1) * s3})


def test_rowe_fit_recovers_slope_intercept_and_phi_cs():
    D, R = triaxial_metrics.rowe_points(rowe_series(2.5, 0.3))
    assert len(D) == 25  # records 1..peak
    K, b, phi_cs = triaxial_metrics.fit_rowe(D, R)
    assert K == pytest.approx(2.5, rel=1e-9) and b == pytest.approx(0.3, abs=1e-9)
    assert passive_ratio(phi_cs) == pytest.approx(2.5, rel=1e-9)


def test_rowe_rows_hold_through_the_origin_and_fail_with_an_intercept():
    frames, labels = {}, []
    for r, db in zip((1, 2, 3), (-0.02, 0.0, 0.02)):
        for name, b, variant in (("a", 0.0, "k0.2_p0.5"), ("c", 1.2, "k0.2_p0.5_pf0")):
            frames[f"{name}{r}"] = rowe_series(2.5, b + db)
            labels.append(f"r{r}/clumped_1MPa/{variant}")
    rows = paper_vs_ours.rowe_rows(list(frames), labels, read=frames.__getitem__)
    assert len(rows) == 2
    assert "with pore filling" in rows[0] and rows[0].endswith("**holds** |")
    assert "0 % pore filling" in rows[1] and rows[1].endswith("**fails** |")
    assert "K = 2.5" in rows[1] and "| 3 | 1.2 [" in rows[1]


def eq5_frames(phi_cs, c, variant, reals=(1, 2, 3), scatter=0.3):
    """Fig. 9-like series that obey Eq. 5 at sigma3 = 0.5, 1, 2, 4 MPa, per realization
    phi_cs shifted by -scatter, 0, +scatter degrees: (frames, labels)."""
    frames, labels = {}, []
    for r, dphi in zip(reals, (-scatter, 0.0, scatter)):
        t = math.tan(math.pi / 4 + math.radians(phi_cs + dphi) / 2)
        for s3 in (0.5e6, 1e6, 2e6, 4e6):
            ea = np.linspace(0, 0.04, 41)
            ev = 0.3 * ea - 20.0 * ea ** 2
            ratio = (t * t + 2 * c / s3 * t) * (1 - (0.3 - 40.0 * ea))
            key = f"{variant}/{r}/{s3:g}"
            frames[key] = pd.DataFrame({"eps_a": ea, "eps_v": ev, "sigma_xx": s3, "sigma_yy": s3,
                                        "sigma_zz": ratio * s3, "q": (ratio - 1) * s3})
            labels.append(f"r{r}/loose_{s3 / 1e6:g}MPa/{variant}")
    return frames, labels


def test_eq5_rows_find_cohesion_from_the_slopes_and_none_without_it():
    clean, clean_labels = eq5_frames(31.0, 0.0, "clean")
    hyd, hyd_labels = eq5_frames(33.0, 0.0, "k0.2_d0.75")
    frames = {**clean, **hyd}
    rows = paper_vs_ours.stress_dilatancy_rows(list(frames), clean_labels + hyd_labels, read=frames.__getitem__)
    assert len(rows) == 3 and all(r.endswith("**holds** |") for r in rows), rows
    # cemented: the same hydrates with c = 50-70 kPa
    coh = {}
    coh_labels = []
    for r, c in zip((1, 2, 3), (50e3, 60e3, 70e3)):
        f, lab = eq5_frames(33.0, c, "k0.2_d0.75", reals=(r,))
        coh.update(f)
        coh_labels += lab
    frames = {**clean, **coh}
    rows = paper_vs_ours.stress_dilatancy_rows(list(frames), clean_labels + coh_labels, read=frames.__getitem__)
    hyd_row = [r for r in rows if "of k0.2_d0.75 − 0" in r][0]
    assert hyd_row.endswith("**fails** |") and "| 60 kPa [35.2, 84.8] |" in hyd_row
    assert [r for r in rows if "add no cohesion" in r][0].endswith("**fails** |")


def test_eq5_numbers_show_c_over_other_windows_and_ranges():
    frames, labels = eq5_frames(31.0, 40e3, "k0.2_d0.75")
    rows = paper_vs_ours.stress_dilatancy_numbers(list(frames), labels, read=frames.__getitem__)
    assert len(rows) == 1
    # Eq. 5 input: every window and range gives the same c, 40 kPa
    assert rows[0].count("40 kPa [40, 40]") == len(paper_vs_ours.EQ5_VARIANTS), rows[0]


def summary_of(values):
    """A summary.csv frame: {variant: [peak_q per realization]} on sample 's'."""
    rows = [{"sample": "s", "variant": v, "realization": r + 1, "peak_q": q}
            for v, qs in values.items() for r, q in enumerate(qs)]
    return paper_vs_ours.Runs(pd.DataFrame(rows))


def test_a_trend_is_judged_end_to_end_and_step_by_step_on_paired_differences():
    # the skeleton (realization) moves every variant alike; the trend is +10 % per step
    skeleton = [1.0, 1.4, 0.8]
    runs = summary_of({"a": skeleton, "b": [1.1 * x for x in skeleton], "c": [1.21 * x for x in skeleton]})
    rows = paper_vs_ours.trend_rows(runs, "rises", "s", ["a", "b", "c"], ["a", "b", "c"], "peak_q", +1)
    assert len(rows) == 3
    assert rows[0].startswith("| rises, end to end (steps: holds) | c − a | 3 | 21 % [21, 21]")
    assert rows[0].endswith("**holds** |") and rows[1].endswith("**holds** |")
    # a step that the realizations disagree on is not resolved; the paper's side wrong fails
    runs = summary_of({"a": [1.0, 1.0, 1.0], "b": [1.05, 0.97, 1.01], "c": [0.9, 0.91, 0.89]})
    rows = paper_vs_ours.trend_rows(runs, "rises", "s", ["a", "b", "c"], ["a", "b", "c"], "peak_q", +1)
    assert "(steps: fails)" in rows[0] and rows[0].endswith("**fails** |")
    assert rows[1].endswith("**not resolved** |") and rows[2].endswith("**fails** |")


def test_compare_summaries_reports_each_runs_difference_by_kind(tmp_path):
    """tools/compare_summaries.py: the largest difference is the run that moved, clean and
    hydrate runs apart, and runs in only one summary are left out."""
    cols = ["peak_q", "stiffness_E01", "phi_peak_deg", "strain_at_peak", "max_dilatancy", "eps_v_end"]
    old = pd.DataFrame({"sample": ["a", "a", "a", "b"], "variant": ["clean", "k0.2_d0.75", "k0.2_d0.3", "clean"],
                        **{c: [1.0, 2.0, 4.0, 8.0] for c in cols}})
    new = old.copy()
    new.loc[1, "peak_q"] = 2.2      # +10 % on a hydrate run
    new.loc[0, "eps_v_end"] = 1.5   # +0.5 absolute on a clean run
    new = new.drop(index=3)         # only in the old summary
    (tmp_path / "old.csv").write_text(old.to_csv(index=False))
    (tmp_path / "new.csv").write_text(new.to_csv(index=False))
    sys.path.insert(0, str(ROOT / "tools"))
    import compare_summaries
    t = compare_summaries.table(compare_summaries.differences(old, new)).set_index(["runs", "quantity"])
    assert t.loc[("hydrate", "peak_q (relative)"), "largest"] == pytest.approx(0.1)
    assert t.loc[("hydrate", "peak_q (relative)"), "where"] == "a/k0.2_d0.75"
    assert t.loc[("hydrate", "peak_q (relative)"), "median"] == pytest.approx(0.05)
    assert t.loc[("clean", "eps_v_end"), "largest"] == pytest.approx(0.5)
    assert t.loc[("clean", "peak_q (relative)"), "n"] == 1
    r = subprocess.run(["/usr/bin/python3", str(ROOT / "tools/compare_summaries.py"), str(tmp_path / "old.csv"),
                        str(tmp_path / "missing.csv")], capture_output=True, text=True)
    assert r.returncode != 0 and "missing.csv" in r.stderr
