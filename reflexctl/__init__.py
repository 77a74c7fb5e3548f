"""reflexctl: delayed spinal reflex controllers for a muscle-driven MuJoCo horse, tuned by CMA-ES.

The public API, by concept (each sub-package documents its own):

- ``reflexctl.config``: ``load_campaign``, ``campaign_from_dict``, ``Campaign``, ``ConfigError``;
- ``reflexctl.controllers``: ``ReflexLayout``, ``layout_from_campaign``, ``build_controller``,
  ``read_parameter_file``, ``read_state_file``;
- ``reflexctl.costs``: the cost-term registry ``TERMS``;
- ``reflexctl.engine``: ``BatchRollout``, ``LocalEvaluator``, ``make_evaluator``, ``RolloutSpec``;
- ``reflexctl.optimize``: ``Optimization``, ``run_campaign``, ``run_pipeline``, ``rollout_spec``;
- ``reflexctl.runfolder``: ``evaluate_file``, ``params_of`` (run folders and parameter files);
- ``reflexctl.gait``, ``reflexctl.replay``, ``reflexctl.report``, ``reflexctl.robustness``,
  ``reflexctl.states``: analysis, rerun replay, figures, robustness replays, state files.

``reflexctl.cli`` is the command line only; nothing else imports it.
"""

__version__ = "0.1.0"
