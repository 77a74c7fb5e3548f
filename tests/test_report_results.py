"""The report's figures for the two committed results, a standing run (stand_upright) and the
published gait (walk_track87), each replayed for a few seconds: what each figure holds (its
series, the best so far, the weighted terms, the per-limb panels), and which figures a standing
run skips and says so in report.md."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from reflexctl import report as rp
from reflexctl.runfolder import evaluate_file, load_target

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"
DURATIONS = {"stand_upright": 2.0, "walk_track87": 7.0}  # s: the walk's steady strides start after 2 s


def replayed(name: str, tmp_path_factory) -> dict:
    """The result replayed for DURATIONS[name] s, and its report written into a copy of its run
    folder (history.csv, campaign.yaml)."""
    params, campaign = load_target(RESULTS / name, duration=DURATIONS[name])
    metrics, rec, gait = evaluate_file(params, campaign)
    run = tmp_path_factory.mktemp(name)
    for f in ("history.csv", "campaign.yaml"):
        shutil.copy(RESULTS / name / f, run / f)
    path = rp.write_report(run, rec, gait, metrics)
    return {"run": run, "text": path.read_text(), "metrics": metrics, "rec": rec, "gait": gait,
            "history": rp.read_history(run / "history.csv"), "weights": rp.campaign_weights(run)}


@pytest.fixture(scope="module")
def stand(tmp_path_factory) -> dict:
    return replayed("stand_upright", tmp_path_factory)


@pytest.fixture(scope="module")
def walk(tmp_path_factory) -> dict:
    return replayed("walk_track87", tmp_path_factory)


def lines_by_label(ax) -> dict:
    return {ln.get_label(): ln for ln in ax.lines}


def test_standing_run_skips_the_stride_figures_in_one_line_each(stand):
    text, out = stand["text"], stand["run"] / "report"
    assert sum(stand["gait"].strides.values()) == 0
    for key in ("convergence", "contacts"):
        assert (out / rp.FIGURES[key]).is_file() and f"]({rp.FIGURES[key]})" in text
    for key in ("footfalls", "grf", "joint_angles", "stride_vs_speed"):
        assert not (out / rp.FIGURES[key]).exists()
        assert f"### {rp.TITLES[key]}\n\n_Skipped: {rp.NO_STRIDES}" in text
    assert "run point unavailable" not in text and "extrapolated" not in text
    assert "No steady strides. Time in stance: LH 100 %, LF 100 %, RF 100 %, RH 100 %." in text


def test_convergence_of_the_standing_run(stand):
    """Best so far monotone down to the history's lowest best; the terms panel holds exactly the
    campaign's non-zero weights (gait, mcot, joint_limit), each term times its weight."""
    h, w = stand["history"], stand["weights"]
    fig = rp.plot_convergence(h, w, 0.0)
    cost, terms = lines_by_label(fig.axes[0]), lines_by_label(fig.axes[1])
    so_far = cost["best so far"].get_ydata()
    assert np.all(np.diff(so_far) <= 0) and so_far[-1] == np.nanmin(h["best"])
    assert so_far[-1] < h["best"][-1]  # the last generation's best is not the best so far
    assert set(terms) == {"gait × 100", "mcot × 0.1", "joint_limit × 0.1"}
    np.testing.assert_allclose(terms["mcot × 0.1"].get_ydata(), 0.1 * h["best_mcot"])
    assert "best_periodicity" in h  # an old column no weight asks for: not drawn
    measures = [ln.get_label() for ax in fig.axes[2:] for ln in ax.lines]
    assert "mean speed (m/s)" in measures and "time simulated (s)" in measures


def test_contacts_of_the_standing_run(stand):
    """No strides: the first seconds, every hoof in one whole stance, each limb its own panel."""
    fig = rp.plot_contacts(stand["rec"], stand["gait"])
    bars, *panels = fig.axes
    assert len(panels) == 4 and "no steady strides" in bars.get_title()
    assert all(len(c.get_paths()) == 1 for c in bars.collections)
    loads = [float(np.median(ax.lines[0].get_ydata())) for ax in panels]  # BW: LH, LF, RF, RH
    assert 0.9 < sum(loads) < 1.1 and loads[1] > loads[0] and loads[2] > loads[3]  # fore carry more


def test_published_gait_draws_every_figure(walk):
    text, out = walk["text"], walk["run"] / "report"
    assert min(walk["gait"].strides.values()) >= 2
    for key, name in rp.FIGURES.items():
        assert (out / name).is_file() and f"]({name})" in text, key
    assert "_Skipped" not in text and "failed" not in text


def test_convergence_of_the_published_gait_is_what_the_optimiser_summed(walk):
    """The weighted terms of each generation's best add up to its cost (the history's best): the
    panel shows what CMA-ES saw. Best so far monotone, its end marked."""
    h, w = walk["history"], walk["weights"]
    fig = rp.plot_convergence(h, w, 1.25)
    terms = lines_by_label(fig.axes[1])
    assert set(terms) == {f"{t} × {w[t]:g}" for t in ("gait", "mcot", "joint_limit", "stepping", "alternation",
                                                        "antiphase")}
    np.testing.assert_allclose(sum(ln.get_ydata() for ln in terms.values()), h["best"], rtol=1e-9)
    stepping, alternation = terms["stepping × 30"], terms["alternation × 30"]  # nearly equal all run
    assert np.allclose(stepping.get_ydata(), alternation.get_ydata(), atol=1.0)
    assert stepping.get_linestyle() != alternation.get_linestyle()  # so both show
    cost = lines_by_label(fig.axes[0])
    so_far = cost["best so far"].get_ydata()
    assert np.all(np.diff(so_far) <= 0)
    (star,) = [ln for label, ln in cost.items() if label.startswith("best ")
               and label != "best so far"]
    assert star.get_ydata()[0] == so_far[-1] == np.nanmin(h["best"])
    assert {"generation best", "generation median", "search mean"} <= set(cost)


def test_contacts_of_the_published_gait(walk):
    """Three LH strides (a few seconds), a panel per limb: the left and right traces, nearly the same
    in this symmetric gait, never share an axis; hind toe taps after lift-off marked."""
    fig = rp.plot_contacts(walk["rec"], walk["gait"])
    bars, *panels = fig.axes
    lo, hi = panels[-1].get_xlim()
    assert 2.5 < hi - lo < 4.0
    for limb, ax in zip(("LH", "LF", "RF", "RH"), panels):
        assert ax.get_ylabel().startswith(limb)
        assert sum(ln.get_linestyle() == "-" for ln in ax.lines) == 1
    assert any(ln.get_marker() == "x" for ln in panels[0].lines)  # LH re-contacts after lift-off


def test_grf_of_the_published_gait_flags_what_the_mean_hides(walk):
    """Per limb its own panels; the fore limbs' touchdown spikes and the hind toes' re-contacts after
    lift-off are drawn and counted, and report.md has the same counts."""
    rec, gait = walk["rec"], walk["gait"]
    events = rp.all_contact_events(rec, gait)
    fig = rp.plot_grf(rec, gait)
    for j, limb in enumerate(rp.LIMBS):
        ev, ax = events[limb], fig.axes[j]
        assert ev.n == gait.strides[limb]
        assert ax.get_title().startswith(f"{limb}: n={ev.n}, {ev.n_transients} touchdown transients")
        np.testing.assert_allclose(lines_by_label(ax)["mean ± 1 SD"].get_ydata(), gait.grf_z_mean[j], atol=1e-9)
        recontacts = f"| {ev.n_recontact_strides} ({ev.n_recontacts}) |"
        assert any(line.startswith(f"| {limb} | {ev.n} | {ev.n_transients}") and recontacts in line
                   for line in walk["text"].splitlines())
    for limb in ("LF", "RF"):
        assert events[limb].n_transients == events[limb].n  # an impact spike at every fore touchdown
        assert events[limb].n_recontacts == 0
    for limb in ("LH", "RH"):
        assert events[limb].n_recontact_strides == events[limb].n  # hind toes tap after lift-off
        assert "re-contact after lift-off" in lines_by_label(fig.axes[rp.LIMBS.index(limb)])


def test_joint_angles_of_the_published_gait(walk):
    """Flexion positive, each limb over its own stride: the carpus flexes in the fore swing (after
    lift-off), well beyond its stance angle."""
    fig = rp.plot_joint_angles(walk["rec"], walk["gait"])
    fore, hind = fig.axes[:2]
    carpus = lines_by_label(fore)["carpus"].get_ydata()
    duty = walk["gait"].duty_factor["LF"]
    x = np.linspace(0, 100, carpus.size)
    assert carpus[x > 100 * duty].max() > 30.0 > carpus[x < 100 * duty].max()
    assert {"hip", "stifle", "hock"} <= set(lines_by_label(hind))
    assert all("flexion +" in ax.get_ylabel() for ax in (fore, hind))


def test_stride_vs_speed_of_the_published_gait(walk):
    fig = rp.plot_stride_vs_speed({"mean_speed": walk["gait"].mean_speed, "stride_length": walk["gait"].stride_length})
    (point,) = [ln for ln in fig.axes[0].lines if ln.get_label() == "this run"]
    assert point.get_xdata()[0] == pytest.approx(walk["gait"].mean_speed)
    assert 1.0 < point.get_ydata()[0] < 1.4
