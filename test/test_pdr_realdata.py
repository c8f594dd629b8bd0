"""PDR on the real data: Oxford step counts, HCU Zero2four against the authors' PDR, IPIN 2023 landmarks.

Figures are printed (``pytest -s``) and copied into docs/traces.md."""

from types import SimpleNamespace

import numpy as np
import pytest

from pednav.core.pdr import PdrParams, run_pdr
from pednav.core.pdr.reference_errors import reference_errors
from pednav.core.traces import load_trace
from pednav.core.traces.model import dead_reckon

pytestmark = pytest.mark.realdata

HCU = "ipin21data-hcu-hamburg/"
DECLINATION = {"hamburg": 3.0, "nuremberg": 3.8}  # degrees east, WMM for 2021/2023 (no offline model here)


@pytest.mark.parametrize("name", ["user1_hand_1506421989895.csv", "user1_frontpocket_1506422223341.csv"])
def test_oxford_step_count_within_2_percent(data_dir, name):
    trace = load_trace(data_dir / "oxford-step-counter-validation" / name)
    steps = run_pdr(trace, 1.75)
    error = 100.0 * (len(steps) - trace.step_count) / trace.step_count
    app = 100.0 * (trace.meta["app_step_count"] - trace.step_count) / trace.step_count
    print(f"\n{name}: {len(steps)} steps detected, ground truth {trace.step_count}: {error:+.2f} % "
          f"(the app's own detector {app:+.2f} %)")
    assert abs(error) <= 2.0
    # the count over time follows the ground truth too (no burst of false steps)
    gt_times = trace.meta["step_times"]
    half = np.searchsorted(steps.t, gt_times[len(gt_times) // 2])
    assert abs(half - len(gt_times) // 2) <= 0.02 * len(gt_times)


def _segment_masks(ref):
    return {"EG (ground floor, before the stairs)": ref.t < 26.0,
            "1OG": (ref.level == 1) & (ref.t > 50.0) & (ref.t < 96.0),
            "4OG": (ref.level == 4) & (ref.t > 114.0),
            "whole walk": np.ones(len(ref), bool)}


def test_hcu_zero2four_against_the_authors_pdr(data_dir):
    trace = load_trace(data_dir / HCU / "SensorLog/Zero2fourExperiment",
                       reference=data_dir / HCU / "GroundTruthZero2Four.csv")
    steps = run_pdr(trace, 1.75, PdrParams(declination_deg=DECLINATION["hamburg"]))
    ours = reference_errors(trace, steps).error
    ref = trace.reference
    # the authors' per-step PDR: one step per ground-truth row, heading counter-clockwise from east
    lengths = np.loadtxt(data_dir / HCU / "Zero2fourStepLengths.csv")
    headings = np.loadtxt(data_dir / HCU / "Zero2fourStepHeadigs.csv")
    xy = dead_reckon(SimpleNamespace(length=lengths, heading=np.pi / 2 - headings), (ref.x[0], ref.y[0]))[1:]
    theirs = np.hypot(xy[:, 0] - ref.x, xy[:, 1] - ref.y)
    print(f"\nHCU Zero2four: {len(steps)} steps (ground truth {len(ref)}), {steps.length.sum():.1f} m")
    figures = {}
    for name, m in _segment_masks(ref).items():
        figures[name] = (ours[m].mean(), np.percentile(ours[m], 75), theirs[m].mean(), np.percentile(theirs[m], 75))
        print("  {:38s} PedNav mean {:5.1f} m p75 {:5.1f} m | authors' PDR mean {:5.1f} m p75 {:5.1f} m".format(
            name, *figures[name]))
    eg = figures["EG (ground floor, before the stairs)"]
    assert eg[0] < eg[2] and eg[1] < eg[3]
    whole = figures["whole walk"]
    assert whole[0] < whole[2] and whole[1] < whole[3]
    assert abs(len(steps) - len(ref)) <= 0.03 * len(ref)
    segs = [(s["mode"], s["levels"]) for s in steps.meta["vertical_segments"]]
    print(f"  vertical segments: {segs}")
    assert segs == [("stairs", 1), ("elevator", 3)]  # EG → 1OG by the stairs, 1OG → 4OG by the lift


@pytest.mark.parametrize("trial,max_mean", [("IPIN2023_T3_TrainingTrial01_repetition01.txt", 12.0),
                                            ("IPIN2023_T3_TrainingTrial51_repetition02.txt", 6.0)])
def test_ipin2023_landmarks_and_levels(data_dir, trial, max_mean):
    trace = load_trace(data_dir / "ipin2023-track3-nuremberg/logfiles" / trial)
    steps = run_pdr(trace, 1.75, PdrParams(declination_deg=DECLINATION["nuremberg"]))
    err = reference_errors(trace, steps)
    print(f"\n{trial}: {len(steps)} steps; error at POSI landmarks 1..{len(err.error)} (m): "
          + " ".join(f"{e:.1f}" for e in err.error)
          + f"\n  mean {err.mean:.1f} m, p75 {err.percentile(75):.1f} m, max {err.error.max():.1f} m"
          + f"\n  reference levels {err.ref_level.astype(int).tolist()}\n  PDR levels       "
          + f"{err.pdr_level.astype(int).tolist()}")
    assert np.array_equal(err.pdr_level, err.ref_level)  # every level change at the right landmark
    assert err.mean < max_mean
