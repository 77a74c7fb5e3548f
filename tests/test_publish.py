"""``reflexctl publish`` and reflexctl.publish: a run folder's result files copied into a results
folder, paths made relative, then scored there (metrics.json, report/)."""

import json
import os

import pytest
import yaml

from reflexctl.cli import main
from reflexctl.publish import check_publishable, publish_run
from reflexctl.runfolder import InputError, evaluate_file

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAND = os.path.join(ROOT, "experiments", "results", "stand_upright", "best.yaml")


def _run(tmp_path, **camp):
    """A one-generation run (6 rollouts of 0.3 s) started from a copy of the upright stand kept
    under tmp_path/seeds; its run folder."""
    (tmp_path / "seeds").mkdir(exist_ok=True)
    (tmp_path / "seeds" / "init.yaml").write_text(open(STAND).read())
    doc = {"name": "pub", "simulation": {"duration": 0.3}, "measures": {"target_speed": 0.0},
           "controller": {"init_file": "seeds/init.yaml", "init_use": "best"},
           "optimizer": {"population": 6, "max_generations": 1, "seed": 1}, "workers": 1, "output": "runs", **camp}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(doc))
    assert main(["optimize", str(tmp_path / "c.yaml"), "--quiet"]) == 0
    (run,) = (tmp_path / "runs").iterdir()
    return run


def test_a_published_run_evaluates_from_its_own_folder_with_metrics_and_report(tmp_path, capsys):
    run = _run(tmp_path)
    into = tmp_path / "results"
    capsys.readouterr()
    assert main(["publish", str(run), "pub", "--into", str(into)]) == 0
    pub = into / "pub"
    assert capsys.readouterr().out.strip().endswith(f"wrote {pub}")
    assert sorted(p.name for p in pub.iterdir()) == ["best.yaml", "campaign.yaml", "history.csv", "metrics.json",
                                                    "report", "run.yaml"]
    assert (pub / "report" / "report.md").read_text().startswith("# Run report: pub")
    doc = yaml.safe_load((pub / "campaign.yaml").read_text())
    assert doc["controller"]["init_file"] == "../../seeds/init.yaml" and not os.path.isabs(doc["output"])
    assert (pub / "best.yaml").read_text() == (run / "best.yaml").read_text()
    metrics = json.loads((pub / "metrics.json").read_text())
    again, _, _ = evaluate_file(pub / "best.yaml", str(pub / "campaign.yaml"), record=False)
    assert metrics["cost"] == pytest.approx(again["cost"], rel=1e-12)
    assert again["cost"] == pytest.approx(yaml.safe_load((run / "best.yaml").read_text())["cost"], rel=1e-9)


def test_an_init_file_outside_the_folder_holding_the_results_is_copied_in(tmp_path):
    run = _run(tmp_path)
    pub = publish_run(run, "pub", tmp_path / "exp" / "results")
    assert yaml.safe_load((pub / "campaign.yaml").read_text())["controller"]["init_file"] == "init.yaml"
    assert (pub / "init.yaml").read_text() == (tmp_path / "seeds" / "init.yaml").read_text()
    assert main(["evaluate", str(pub), "--duration", "0.1"]) == 0


def test_a_fading_run_is_published_at_its_own_scale(tmp_path):
    """best.yaml with the campaign at its scale; --reached: the candidate that made the last step,
    with its campaign; each re-scores its own cost."""
    run = _run(tmp_path, controller={"feedforward_harmonics": 1, "feedforward_scale": 0.01},
               optimizer={"population": 4, "max_generations": 3, "seed": 3, "fade_to": 0.0, "fade_step": 0.005,
                          "fade_below": 1.0e9})
    for name, flags, scale in (("best", [], 0.0), ("reached", ["--reached"], 0.005)):
        assert main(["publish", str(run), name, "--into", str(tmp_path / "results"), "--no-report", *flags]) == 0
        pub = tmp_path / "results" / name
        assert sorted(p.name for p in pub.iterdir()) == ["best.yaml", "campaign.yaml", "history.csv", "run.yaml"]
        assert yaml.safe_load((pub / "campaign.yaml").read_text())["controller"]["feedforward_scale"] == scale
        best = yaml.safe_load((pub / "best.yaml").read_text())
        metrics, _, _ = evaluate_file(pub / "best.yaml", str(pub / "campaign.yaml"), record=False)
        assert best["feedforward_scale"] == scale and metrics["cost"] == pytest.approx(best["cost"], rel=1e-9)


def test_refusals_name_the_reason_and_write_nothing(tmp_path, capsys):
    run = _run(tmp_path)
    into = tmp_path / "results"
    capsys.readouterr()  # the run's own output

    def refused(argv, *words):
        code = main(["publish", *argv, "--into", str(into), "--no-report"])
        err = capsys.readouterr().err
        assert code == 2 and len(err.strip().splitlines()) == 1 and all(w in err for w in words), err
        assert not into.exists() or os.listdir(into) == ["kept"]

    refused([str(run), "x", "--reached"], "fade_reached")  # not a fading run
    refused([str(tmp_path / "nope"), "x"], "nope", "not a run folder")
    (tmp_path / "half").mkdir()
    (tmp_path / "half" / "best.yaml").write_text(open(STAND).read())
    refused([str(tmp_path / "half"), "x"], "half", "history.csv", "run.yaml", "campaign.yaml")
    refused([str(run), "a/b"], "NAME")
    refused([str(run), ".."], "NAME")
    assert main(["publish", str(run), "kept", "--into", str(into), "--no-report"]) == 0
    before = sorted(p.name for p in (into / "kept").iterdir())
    refused([str(run), "kept"], "already exists", "--force")
    assert sorted(p.name for p in (into / "kept").iterdir()) == before
    with pytest.raises(SystemExit) as exc:
        main(["publish", str(run), "x", "--into", str(into), "--duration", "0"])
    assert exc.value.code == 2 and "--duration" in capsys.readouterr().err and os.listdir(into) == ["kept"]


def test_force_replaces_an_earlier_publication(tmp_path):
    run = _run(tmp_path)
    pub = publish_run(run, "pub", tmp_path / "exp" / "results")
    (pub / "metrics.json").write_text("{}")
    with pytest.raises(InputError, match="already exists"):
        check_publishable(run, "pub", tmp_path / "exp" / "results")
    again = publish_run(run, "pub", tmp_path / "exp" / "results", force=True)
    assert again == pub and not (pub / "metrics.json").exists() and (pub / "init.yaml").is_file()


def test_a_run_whose_campaign_does_not_load_is_refused_before_writing(tmp_path, capsys):
    run = _run(tmp_path)
    (tmp_path / "seeds" / "init.yaml").unlink()  # the campaign's init file is gone
    into = tmp_path / "results"
    capsys.readouterr()
    assert main(["publish", str(run), "x", "--into", str(into)]) == 2
    err = capsys.readouterr().err
    assert "controller.init_file" in err and not (into / "x").exists()
