"""Campaign schema: defaults, round trips, every kind of error, ranges, sweeps and seeds."""

import math
import pickle
from pathlib import Path

import pytest
import yaml

from reflexctl.config import (
    DEFAULT_WEIGHTS,
    Campaign,
    ConfigError,
    campaign_from_dict,
    format_errors,
    load_campaign,
)

MUSCLES = ["l_flexor", "l_extensor", "r_flexor", "r_extensor"]
JOINTS = ["hip_l", "knee_l", "hip_r", "knee_r"]


def errors_of(data, **kwargs) -> dict[str, str]:
    """Validate `data`, expecting failure; returns {key: reason}."""
    with pytest.raises(ConfigError) as info:
        campaign_from_dict(data, **kwargs)
    return dict(info.value.errors)


def sweep_errors(field: str, values: list, **kwargs) -> dict[str, str]:
    """Problems of a minimal campaign sweeping `field` over `values`."""
    return errors_of({"name": "x", "sweep": {"field": field, "values": values}}, **kwargs)


def write(tmp_path: Path, text: str, name: str = "campaign.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# ------------------------------------------------------------------ defaults, round trips


def test_minimal_campaign_gets_every_default(tmp_path):
    c = campaign_from_dict({"name": "x"}, base_dir=tmp_path)
    assert c.model.variant == "17D50M"
    assert (c.simulation.duration, c.simulation.dt, c.simulation.control_dt) == (10.0, 0.001, 0.005)
    assert c.simulation.control_steps == 5
    assert c.simulation.initial_state.joint_offsets == {}
    assert c.simulation.termination.min_com_height == 0.75
    assert c.controller.length_offset == "none" and c.controller.free == ("*",)
    assert c.controller.init_file is None and c.controller.init_use == "mean"
    assert c.measures.weights == dict(DEFAULT_WEIGHTS)
    assert c.measures.speed_range == pytest.approx((1.4, 1.6))
    assert c.optimizer.population is None and c.optimizer.seed == 123
    assert c.optimizer.population_size(36) == 4 + 10  # 4 + floor(3 ln 36)
    assert c.workers is None and c.worker_count() >= 1
    assert c.output == tmp_path / "runs" and c.output.is_absolute()
    assert c.sweep is None and c.seeds is None


def test_given_weights_replace_defaults_key_by_key():
    c = campaign_from_dict({"name": "x", "measures": {"weights": {"effort": 0.5, "gait": 10}}})
    assert c.measures.weights == {"gait": 10.0, "mcot": 0.1, "joint_limit": 0.01, "effort": 0.5, "stepping": 0.0,
                                  "alternation": 0.0, "antiphase": 0.0, "feedforward": 0.0, "clearance": 0.0, "drag": 0.0, "hard_stop": 0.0, "grf_dip": 0.0, "lag": 0.0,
                                  "tracking": 0.0}
    # every registered cost term is a weight, in the registry's order
    from reflexctl.costs import CORE_TERMS, SHAPING_TERMS
    assert tuple(c.measures.weights) == CORE_TERMS + SHAPING_TERMS


def test_int_accepted_for_float_and_stored_as_float():
    c = campaign_from_dict({"name": "x", "simulation": {"duration": 20}})
    assert c.simulation.duration == 20.0 and isinstance(c.simulation.duration, float)


def test_to_dict_round_trips_through_from_dict_and_yaml(tmp_path):
    (tmp_path / "init.par").write_text("x 1 1 0.1\n")
    data = {
        "name": "trot-1.5",
        "model": {"variant": "19D50M"},
        "controller": {
            "init_file": "init.par",
            "init_use": "best",
            "delay_overrides": {"l_flexor": 0.02},
        },
        "simulation": {"initial_state": {"joint_offsets": {"hip_l": 0.1}}},
        "optimizer": {"population": 16, "target_fitness": -1.0},
        "sweep": {"field": "measures.target_speed", "values": [1, 2]},
        "seeds": [1, 2],
        "workers": 4,
    }
    c = campaign_from_dict(data, base_dir=tmp_path, muscles=MUSCLES, joints=JOINTS)
    d = c.to_dict()
    assert d["controller"]["init_file"] == str(tmp_path / "init.par")
    assert isinstance(d["output"], str) and d["controller"]["free"] == ["*"]
    assert Campaign.from_dict(d) == c
    assert campaign_from_dict(yaml.safe_load(c.to_yaml())) == c
    assert c.sweep.values == (1.0, 2.0)  # normalised to the field's type


def test_load_campaign_resolves_paths_against_its_folder_and_writes_nothing(tmp_path):
    (tmp_path / "exp").mkdir()
    (tmp_path / "exp" / "best.par").write_text("x 1 1 0.1\n")
    text = "name: x\ncontroller:\n  init_file: best.par\noutput: ../results\n"
    path = write(tmp_path / "exp", text)
    before = sorted(p.name for p in tmp_path.rglob("*"))
    c = load_campaign(path)
    assert c.controller.init_file == (tmp_path / "exp" / "best.par").resolve()
    assert c.output == (tmp_path / "results").resolve()
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_yaml_exponent_without_dot_is_a_float(tmp_path):
    text = "name: x\noptimizer:\n  min_progress: 1e-4\n  flat_fitness_tol: 1E-12\n"
    c = load_campaign(write(tmp_path, text))
    assert c.optimizer.min_progress == 1e-4 and c.optimizer.flat_fitness_tol == 1e-12


def test_empty_section_means_defaults(tmp_path):
    c = load_campaign(write(tmp_path, "name: x\nsimulation:\n  # dt: 0.002\n"))
    assert c.simulation.dt == 0.001


# --------------------------------------------------------------------------- errors


def test_error_str_has_file_key_and_reason(tmp_path):
    path = write(tmp_path, "name: x\noptimizer:\n  population: 1\n")
    with pytest.raises(ConfigError) as info:
        load_campaign(path)
    err = info.value
    assert (err.file, err.key) == (str(path), "optimizer.population")
    assert err.reason == "must be >= 2 and <= 10000, got 1"
    assert str(err) == f"{path}: optimizer.population: {err.reason}"


def test_several_errors_are_reported_together(tmp_path):
    path = write(
        tmp_path,
        "name: x\nsimulation:\n  duration: -1\n  dt: 0.001\n  control_dt: 0.0025\n"
        "optimizer:\n  population: 1\n  popsize: 8\nworkers: 0\n",
    )
    with pytest.raises(ConfigError) as info:
        load_campaign(path)
    err = info.value
    keys = [k for k, _ in err.errors]
    assert set(keys) == {
        "simulation.duration",
        "simulation.control_dt",
        "optimizer.population",
        "optimizer.popsize",
        "workers",
    }
    assert (err.key, err.reason) == err.errors[0]
    lines = str(err).splitlines()
    assert len(lines) == 5 and all(line.startswith(f"{path}: ") for line in lines)
    cli = format_errors(err)
    assert cli.splitlines()[0] == f"{path}: 5 problems:" and "  workers: must be >= 1 and <= 1024, got 0" in cli


@pytest.mark.parametrize(
    ("data", "key", "hint"),
    [
        ({"optimiser": {}}, "optimiser", "did you mean 'optimizer'"),
        ({"optimizer": {"popsize": 8}}, "optimizer.popsize", "did you mean 'population'"),
        ({"simulation": {"duraton": 5}}, "simulation.duraton", "did you mean 'duration'"),
        ({"population": 8}, "population", "did you mean 'optimizer.population'"),
        ({"controler": {}}, "controler", "did you mean 'controller'"),
    ],
)
def test_unknown_keys_suggest_the_intended_one(data, key, hint):
    errors = errors_of({"name": "x", **data})
    assert key in errors and errors[key].startswith("unknown key") and hint in errors[key]


@pytest.mark.parametrize(
    ("data", "key", "text"),
    [
        ({"workers": True}, "workers", "must be an integer or null, got boolean true"),
        ({"optimizer": {"max_generations": 10.0}}, "optimizer.max_generations", "an integer"),
        ({"simulation": {"duration": "10 s"}}, "simulation.duration", "got string '10 s'"),
        ({"controller": {"symmetric": "yes"}}, "controller.symmetric", "must be true or false"),
        ({"controller": {"free": "*"}}, "controller.free", "must be a list of glob patterns"),
        ({"simulation": [1, 2]}, "simulation", "must be a mapping, got a list"),
        ({"measures": {"target_speed": float("nan")}}, "measures.target_speed", "finite"),
        ({"measures": {"effort_exponent": 2.0}}, "measures.effort_exponent", "must be one of 2, 3"),
    ],
)
def test_wrong_types(data, key, text):
    errors = errors_of({"name": "x", **data})
    assert text in errors[key]


@pytest.mark.parametrize(
    ("data", "key", "text"),
    [
        ({"simulation": {"duration": -1.0}}, "simulation.duration", "must be > 0 and <= 3600 s, got -1.0"),
        ({"simulation": {"dt": 0.02}}, "simulation.dt", "<= 0.01 s"),
        (
            {"simulation": {"termination": {"min_com_height": 1.0}}},
            "simulation.termination.min_com_height",
            "< 1",
        ),
        ({"optimizer": {"population": 1}}, "optimizer.population", "must be >= 2 and <= 10000, got 1"),
        ({"optimizer": {"progress_window": 1}}, "optimizer.progress_window", ">= 2"),
        ({"measures": {"slow_twitch": 1.5}}, "measures.slow_twitch", "<= 1"),
        ({"controller": {"length_offset": "lin"}}, "controller.length_offset", "none, free, rect"),
        ({"controller": {"init_use": "median"}}, "controller.init_use", "mean, best"),
        ({"measures": {"speed_from": "trunk"}}, "measures.speed_from", "com, support"),
        ({"simulation": {"termination": {"height_reference": "floor"}}}, "simulation.termination.height_reference",
         "initial, stand"),
        ({"name": "my run"}, "name", "letters, digits"),
        ({"model": {"variant": "21D50M"}}, "model.variant", "one of 17D50M, 19D50M"),
    ],
)
def test_impossible_values(data, key, text):
    errors = errors_of({"name": "x", **data})
    assert text in errors[key]


@pytest.mark.parametrize(
    ("measures", "duration", "key", "text"),
    [({"antiphase_start": 5.0, "weights": {"antiphase": 10.0}}, 4.0, "measures.antiphase_start",
      "when the antiphase weight is > 0"),
     ({"antiphase_floor": 0.0}, 4.0, "measures.antiphase_floor", "must be > 0"),
     ({"speed_start": 4.0}, 4.0, "measures.speed_start", "must be < simulation.duration"),
     ({"speed_start": -1.0}, 4.0, "measures.speed_start", "must be >= 0")],
)
def test_scoring_windows_must_fit(measures, duration, key, text):
    errors = errors_of({"name": "x", "simulation": {"duration": duration}, "measures": measures})
    assert text in errors[key]
    # an unweighted term may have a window beyond the run (it then scores 1)
    c = campaign_from_dict({"name": "x", "simulation": {"duration": 1.0}, "measures": {"antiphase_start": 2.0}})
    assert c.measures.antiphase_start == 2.0


def test_name_is_required():
    assert errors_of({"model": {}}) == {"name": "is required"}


@pytest.mark.parametrize(
    ("control_dt", "text"),
    [(0.0025, "integer multiple of simulation.dt"), (0.0005, "must be >= simulation.dt")],
)
def test_control_dt_must_be_a_whole_number_of_steps(control_dt, text):
    errors = errors_of({"name": "x", "simulation": {"dt": 0.001, "control_dt": control_dt}})
    assert text in errors["simulation.control_dt"]


def test_control_dt_multiple_tolerates_float_rounding():
    c = campaign_from_dict({"name": "x", "simulation": {"dt": 0.0001, "control_dt": 0.0003}})
    assert c.simulation.control_steps == 3


def test_missing_init_file_names_the_resolved_path(tmp_path):
    path = write(tmp_path, "name: x\ncontroller:\n  init_file: gone.par\n")
    with pytest.raises(ConfigError) as info:
        load_campaign(path)
    assert info.value.key == "controller.init_file"
    assert "file not found" in info.value.reason and str(tmp_path / "gone.par") in info.value.reason


def test_unknown_muscle_and_joint_names():
    data = {
        "name": "x",
        "controller": {"delay_overrides": {"l_foo": 0.01, "l_flexr": 0.02, "r_flexor": 0.5}},
        "simulation": {"initial_state": {"joint_offsets": {"hip": 0.1}}},
    }
    errors = errors_of(data, muscles=MUSCLES, joints=JOINTS)
    assert errors["controller.delay_overrides.l_foo"].startswith("unknown muscle 'l_foo'")
    assert "did you mean 'l_flexor'" in errors["controller.delay_overrides.l_flexr"]
    assert "< 0.2 s" in errors["controller.delay_overrides.r_flexor"]
    assert errors["simulation.initial_state.joint_offsets.hip"].startswith("unknown joint 'hip'")
    # Without name lists only the values are checked.
    assert set(errors_of(data)) == {"controller.delay_overrides.r_flexor"}


def test_unknown_weight_key():
    weights = {"efort": 1.0, "speed": 1.0, "gait": -1}
    errors = errors_of({"name": "x", "measures": {"weights": weights}})
    assert "did you mean 'effort'" in errors["measures.weights.efort"]
    assert "gait, mcot, joint_limit, effort" in errors["measures.weights.speed"]
    assert ">= 0" in errors["measures.weights.gait"]


def test_default_variant_missing_from_the_callers_list():
    errors = errors_of({"name": "x"}, variants=("A", "B"))
    assert errors["model.variant"].endswith("(the default)")


def test_top_level_must_be_a_mapping(tmp_path):
    for text in ("- a\n- b\n", ""):
        with pytest.raises(ConfigError) as info:
            load_campaign(write(tmp_path, text))
        assert info.value.key == "<root>" and "must be a mapping" in info.value.reason


def test_yaml_syntax_error_gives_file_and_line(tmp_path):
    path = write(tmp_path, "name: x\nsimulation:\n  dt: 0.001\n   control_dt: 0.005\n")
    with pytest.raises(ConfigError) as info:
        load_campaign(path)
    assert info.value.key == "<yaml>" and info.value.reason.startswith("line 4,")
    assert str(info.value).startswith(f"{path}: <yaml>: line 4")


def test_repeated_yaml_key_is_an_error(tmp_path):
    with pytest.raises(ConfigError) as info:
        load_campaign(write(tmp_path, "name: x\noptimizer:\n  seed: 1\n  seed: 2\n"))
    assert info.value.key == "<yaml>" and "duplicate key 'seed'" in info.value.reason
    assert "line 4" in info.value.reason


def test_unreadable_file(tmp_path):
    with pytest.raises(ConfigError) as info:
        load_campaign(tmp_path / "nope.yaml")
    assert info.value.key == "<file>" and str(tmp_path / "nope.yaml") in str(info.value)


def test_config_error_pickles_with_all_problems():
    with pytest.raises(ConfigError) as info:
        campaign_from_dict({"name": "x", "workers": 0, "seeds": []})
    copy = pickle.loads(pickle.dumps(info.value))
    assert copy.errors == info.value.errors and str(copy) == str(info.value)


# ------------------------------------------------------------- sweeps, seeds, with_value


def test_sweep_field_must_exist_and_be_a_single_field():
    assert "did you mean 'measures.target_speed'" in sweep_errors("measures.target_sped", [1])[
        "sweep.field"
    ]
    assert "is a section" in sweep_errors("simulation", [1])["sweep.field"]
    assert "'seeds'" in sweep_errors("optimizer.seed", [1])["sweep.field"]
    errors = sweep_errors("controller.delay_overrides.l_fo", [0.01], muscles=MUSCLES)
    assert "unknown muscle 'l_fo'" in errors["sweep.field"]


def test_sweep_values_are_validated_for_their_field():
    errors = sweep_errors("measures.target_speed", [1.0, -1, "fast"])
    assert set(errors) == {"sweep.values[1]", "sweep.values[2]"}
    assert errors["sweep.values[1]"].startswith("-1 is invalid for measures.target_speed")
    assert ">= 0" in errors["sweep.values[1]"]
    # A value that breaks a cross-field rule names the rule's key.
    errors = sweep_errors("simulation.dt", [0.001, 0.002])
    assert set(errors) == {"sweep.values[1]"}
    assert "simulation.control_dt" in errors["sweep.values[1]"]
    assert "non-empty" in sweep_errors("measures.target_speed", [])["sweep.values"]
    assert "repeats" in sweep_errors("measures.target_speed", [1, 1.0])["sweep.values[1]"]


def test_bad_seeds():
    errors = errors_of({"name": "x", "seeds": [1, 1, -2, True]})
    assert set(errors) == {"seeds[1]", "seeds[2]", "seeds[3]"}


def test_expand_runs_seeds_outer_sweep_inner():
    sweep = {"field": "measures.target_speed", "values": [1.0, 1.5, 2]}
    c = campaign_from_dict({"name": "walk", "seeds": [7, 8], "sweep": sweep})
    runs = c.expand_runs()
    assert [name for name, _ in runs] == [
        "walk_target_speed-1.0_seed-7",
        "walk_target_speed-1.5_seed-7",
        "walk_target_speed-2.0_seed-7",
        "walk_target_speed-1.0_seed-8",
        "walk_target_speed-1.5_seed-8",
        "walk_target_speed-2.0_seed-8",
    ]
    settings = [(r.optimizer.seed, r.measures.target_speed) for _, r in runs]
    assert settings[:4] == [(7, 1.0), (7, 1.5), (7, 2.0), (8, 1.0)]
    assert all(r.sweep is None and r.seeds is None for _, r in runs)


def test_expand_runs_without_sweep_or_seeds():
    runs = campaign_from_dict({"name": "walk", "optimizer": {"seed": 5}}).expand_runs()
    assert [name for name, _ in runs] == ["walk_seed-5"]
    sweep = {"field": "measures.weights.effort", "values": [0, 0.1]}
    runs = campaign_from_dict({"name": "walk", "sweep": sweep}).expand_runs()
    assert [name for name, _ in runs] == ["walk_effort-0.0_seed-123", "walk_effort-0.1_seed-123"]
    assert runs[1][1].measures.weights == {**DEFAULT_WEIGHTS, "effort": 0.1}


def test_with_value_replaces_and_validates(tmp_path):
    c = campaign_from_dict({"name": "x"}, base_dir=tmp_path, muscles=MUSCLES)
    assert c.with_value("optimizer.population", 12).optimizer.population == 12
    assert c.optimizer.population is None  # the original is untouched
    with pytest.raises(ConfigError) as info:
        c.with_value("optimizer.population", 1)
    assert info.value.key == "optimizer.population"
    with pytest.raises(ConfigError) as info:
        c.with_value("optimizer.popsize", 12)
    assert "did you mean 'population'" in info.value.reason
    with pytest.raises(ConfigError) as info:
        c.with_value("controller.delay_overrides.l_foo", 0.01)
    assert info.value.key == "controller.delay_overrides.l_foo"
    (tmp_path / "best.par").write_text("x 1 1 0.1\n")
    continued = c.with_value("controller.init_file", "best.par")
    assert continued.controller.init_file == tmp_path / "best.par"


def test_initial_velocities_need_the_initial_state_parameters():
    errors = errors_of({"name": "x", "controller": {"optimize_initial_state": False,
                                                   "optimize_initial_velocities": True}})
    assert "optimize_initial_state: true" in errors["controller.optimize_initial_velocities"]
    c = campaign_from_dict({"name": "x", "controller": {"optimize_initial_velocities": True},
                            "simulation": {"initial_state": {"stance_at_rest": True,
                                                             "joint_velocities": {"hip_l": 1.5}}}},
                           joints=JOINTS)
    assert c.simulation.initial_state.stance_at_rest and c.simulation.initial_state.joint_velocities == {"hip_l": 1.5}
    errors = errors_of({"name": "x", "simulation": {"initial_state": {"joint_velocities": {"hip": 1.0}}}},
                       joints=JOINTS)
    assert errors["simulation.initial_state.joint_velocities.hip"].startswith("unknown joint 'hip'")


def test_antiphase_signal_is_velocity_or_position():
    assert campaign_from_dict({"name": "x"}).measures.antiphase_signal == "velocity"
    errors = errors_of({"name": "x", "measures": {"antiphase_signal": "speed"}})
    assert "velocity" in errors["measures.antiphase_signal"] and "position" in errors["measures.antiphase_signal"]


def test_clearance_target_must_be_positive():
    errors = errors_of({"name": "x", "measures": {"clearance_target": 0.0, "weights": {"clearance": 10}}})
    assert set(errors) == {"measures.clearance_target"} and "> 0" in errors["measures.clearance_target"]
    c = campaign_from_dict({"name": "x", "measures": {"clearance_target": 0.05, "weights": {"clearance": 10}}})
    assert c.measures.clearance_target == 0.05 and c.measures.weights["clearance"] == 10.0


# ------------------------------------------------------------------ ranges


@pytest.mark.parametrize(
    ("data", "key", "text"),
    [
        ({"simulation": {"duration": 3601}}, "simulation.duration", "must be > 0 and <= 3600 s, got 3601.0"),
        ({"simulation": {"dt": 0.0}}, "simulation.dt", "must be > 0 and <= 0.01 s"),
        ({"simulation": {"control_dt": 0.2}}, "simulation.control_dt", "must be > 0 and <= 0.1 s"),
        ({"simulation": {"initial_state": {"forward_speed": 25}}}, "simulation.initial_state.forward_speed",
         ">= -20 and <= 20 m/s"),
        ({"simulation": {"initial_state": {"joint_offsets": {"hip_l": 4.0}}}},
         "simulation.initial_state.joint_offsets.hip_l", ">= -pi and <= pi rad, got 4.0"),
        ({"simulation": {"termination": {"max_pitch": 4.0}}}, "simulation.termination.max_pitch", "<= pi rad"),
        ({"model": {"muscle_strength": 11}}, "model.muscle_strength", "must be > 0 and <= 10"),
        ({"controller": {"feedforward_harmonics": 5}}, "controller.feedforward_harmonics", ">= 0 and <= 4"),
        ({"controller": {"init_std_scale": 0}}, "controller.init_std_scale", "> 0 and <= 100"),
        ({"measures": {"target_speed": 21}}, "measures.target_speed", "must be >= 0 and <= 20 m/s, got 21.0"),
        ({"measures": {"speed_tolerance": 6}}, "measures.speed_tolerance", ">= 0 and <= 5 m/s"),
        ({"measures": {"weights": {"gait": 2e6}}}, "measures.weights.gait", ">= 0 and <= 1e6"),
        ({"optimizer": {"population": 10001}}, "optimizer.population", ">= 2 and <= 10000, got 10001"),
        ({"optimizer": {"max_generations": 0}}, "optimizer.max_generations", ">= 1 and <= 1000000, got 0"),
        ({"optimizer": {"max_generations": 2_000_000}}, "optimizer.max_generations", "<= 1000000"),
        ({"optimizer": {"sigma0": 0}}, "optimizer.sigma0", "must be > 0 and <= 100, got 0.0"),
        ({"optimizer": {"sigma0": 101}}, "optimizer.sigma0", "<= 100"),
        ({"optimizer": {"robust_starts": 65}}, "optimizer.robust_starts", ">= 1 and <= 64, got 65"),
        ({"optimizer": {"seed": 2**32}}, "optimizer.seed", ">= 0 and <= 4294967295"),
        ({"optimizer": {"target_fitness": 1e300}}, "optimizer.target_fitness", "<= 1e9"),
        ({"workers": 2000}, "workers", "must be >= 1 and <= 1024, got 2000"),
        ({"seeds": [1, 2**32]}, "seeds[1]", "<= 4294967295"),
    ],
)
def test_numbers_out_of_their_range_name_the_range(data, key, text):
    errors = errors_of({"name": "x", **data}, joints=JOINTS)
    assert text in errors[key]


def test_range_bounds_are_inclusive_where_documented():
    c = campaign_from_dict({"name": "x", "simulation": {"duration": 3600, "dt": 0.01, "control_dt": 0.1},
                            "optimizer": {"population": 10000, "max_generations": 1_000_000, "sigma0": 100,
                                          "robust_starts": 64, "seed": 2**32 - 1},
                            "measures": {"target_speed": 20, "speed_tolerance": 5}, "workers": 1024})
    assert c.simulation.control_steps == 10 and c.optimizer.population_size(5) == 10000
    c = campaign_from_dict({"name": "x", "optimizer": {"population": 2, "max_generations": 1}, "workers": 1,
                            "measures": {"target_speed": 0, "speed_tolerance": 0}})
    assert c.optimizer.population == 2 and c.measures.speed_range == (0.0, 0.0)


def test_infinities_are_refused():
    errors = errors_of({"name": "x", "optimizer": {"target_fitness": math.inf}, "measures": {"weights": {"gait": -math.inf}}})
    assert "finite" in errors["optimizer.target_fitness"] and "finite" in errors["measures.weights.gait"]


# ------------------------------------------------------------------ all errors at once


def test_every_problem_of_a_file_is_reported_at_once(tmp_path):
    path = write(
        tmp_path,
        "name: my run\n"
        "model:\n  variant: 21D50M\n"
        "simulation:\n  duration: 4\n  dt: 0.001\n  control_dt: 0.0015\n  initial_state:\n    pitch: 2\n"
        "controller:\n  symmetric: yes please\n  free: '*'\n"
        "measures:\n  speed_start: 5\n  weights:\n    gait: -1\n    speedd: 1\n"
        "optimizer:\n  popsize: 8\n  robust_starts: 0\n  fade_to: 0.5\n"
        "workers: 0\nseeds: [1, 1]\nsweep:\n  field: measures.target_sped\n  values: [1]\n",
    )
    with pytest.raises(ConfigError) as info:
        load_campaign(path, joints=JOINTS)
    keys = [k for k, _ in info.value.errors]
    assert set(keys) == {
        "name", "model.variant", "simulation.control_dt", "simulation.initial_state.pitch",
        "controller.symmetric", "controller.free", "measures.weights.gait", "measures.weights.speedd",
        "optimizer.popsize", "optimizer.robust_starts", "optimizer.fade_below", "workers", "seeds[1]",
        "sweep.field",
    }
    assert len(keys) == len(set(keys))
    assert format_errors(info.value).splitlines()[0] == f"{path}: {len(keys)} problems:"


def test_cross_section_rules_are_reported_with_the_other_problems():
    """A rule relating two sound sections is checked even when another section has errors."""
    errors = errors_of({"name": "x", "simulation": {"duration": 4}, "measures": {"speed_start": 5},
                        "optimizer": {"population": 1, "fade_to": 0.0, "fade_below": 10}, "workers": 0})
    assert set(errors) == {"measures.speed_start", "optimizer.population", "workers"}
    # the optimizer section is wrong, so the rules that need it (fade_to) are not judged on it
    errors = errors_of({"name": "x", "optimizer": {"fade_to": 0.0, "fade_below": 10}, "workers": 0})
    assert set(errors) == {"optimizer.fade_to", "workers"}


@pytest.mark.parametrize(
    ("data", "key", "text"),
    [
        ({"optimizer": {"fade_to": 0.0, "fade_below": 30}}, "optimizer.fade_to", "feedforward_harmonics > 0"),
        ({"controller": {"feedforward_harmonics": 1, "feedforward_scale": 0.5}, "optimizer": {"fade_to": 0.6,
          "fade_below": 30}}, "optimizer.fade_to", "at most controller.feedforward_scale (0.5)"),
        ({"controller": {"feedforward_harmonics": 1}, "optimizer": {"fade_to": 0.0}}, "optimizer.fade_below",
         "needs a number"),
        ({"optimizer": {"robust_redraw": True}}, "optimizer.robust_redraw", "robust_starts >= 2"),
        ({"optimizer": {"robust_parameter_sd": 0.01}}, "optimizer.robust_parameter_sd", "robust_starts >= 2"),
        ({"controller": {"optimize_initial_state": False}, "optimizer": {"robust_starts": 2}},
         "optimizer.robust_starts", "optimize_initial_state"),
        ({"measures": {"weights": {"feedforward": 1.0}}}, "measures.weights.feedforward", "feedforward_harmonics"),
        ({"sweep": {"field": "measures.target_speed", "values": [1], "stop_unless_target": True}},
         "sweep.stop_unless_target", "needs optimizer.target_fitness"),
    ],
)
def test_rules_between_keys(data, key, text):
    errors = errors_of({"name": "x", **data})
    assert set(errors) == {key} and text in errors[key]


@pytest.mark.parametrize(
    "data",
    [
        {"simulation": {"assist": {"height_stiffness": 1.0}}},
        {"measures": {"weights": {"assist": 1.0}}},
        {"controller": {"feedforward_gain": True}},
        {"controller": {"feedforward_fore_scale": 0.5}},
        {"controller": {"feedforward_pll": 1.0}},
        {"measures": {"periodicity_start": 1.0}},
        {"measures": {"split_floor": 1e-6}},
        {"measures": {"weights": {"periodicity": 1.0}}},
        {"measures": {"weights": {"pitch": 1.0}}},
        {"optimizer": {"robust_grade_sd": 0.01}},
        {"optimizer": {"fade_margin": 0.01}},
        {"optimizer": {"fade_validate": 2}},
        {"optimizer": {"gain_search_steps": 3}},
    ],
)
def test_removed_keys_are_unknown(data):
    section, inner = next(iter(data.items()))
    key, value = next(iter(inner.items()))
    path = f"{section}.{key}"
    if key == "weights":  # a removed entry of a kept mapping
        path += "." + next(iter(value))
    errors = errors_of({"name": "x", **data})
    assert set(errors) == {path} and "unknown" in errors[path]


# ------------------------------------------------------------------ frozen, picklable, get


def test_campaign_is_frozen_and_pickles_with_its_context(tmp_path):
    c = campaign_from_dict({"name": "x", "seeds": [1, 2]}, base_dir=tmp_path, muscles=MUSCLES)
    with pytest.raises(Exception):
        c.optimizer.seed = 5
    with pytest.raises(Exception):
        c.name = "y"
    copy = pickle.loads(pickle.dumps(c))
    assert copy == c and copy.context == c.context and copy.context.muscles == tuple(MUSCLES)
    assert c.with_value("optimizer.seed", 5).context == c.context


def test_get_reads_dotted_paths():
    c = campaign_from_dict({"name": "x", "measures": {"weights": {"gait": 50}}})
    assert c.get("measures.weights.gait") == 50.0 and c.get("simulation.termination.max_pitch") == 0.7
    for bad in ("measures.weights.nope", "simulation.nope", "name.x"):
        with pytest.raises(KeyError):
            c.get(bad)
