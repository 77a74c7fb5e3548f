# The published pure-reflex walk, reproduced from the committed hybrid teacher
# (results/walk_stand20_cfade17_s042: reflexes plus a feedforward pattern at 0.42 of its size).
# Seven stages, each a campaign in gait_pipeline/, each starting from the previous stage's best:
# five tracking stages over growing windows (0.5, 1, 2, 4, 8 s) from 6 of the teacher's
# mid-walk states, then the usual 20 s walking objective from one start and from 4 perturbed
# starts. Every stage optimises the study's controller (constant gains, no pattern); the first
# starts from a clone of the teacher's reflexes (controller.clone_from). The first stage runs under
# three seeds and the one whose 30-generation trial of the 1 s stage scores best goes on (its
# 1 s stage then reaches 0.621, below the original chain's 0.640; seed 7901 alone gives 0.665).
# The generation budgets are those of the chain that found the published gait. Measured on 2 cores:
# stages 1-2 about 70 min, stages 3-6 about 2 h 10 min, ending in results/gait_pipeline_walk20 (a
# pace at 1.255 m/s that passes the published gait's replay test); stage 7 about 25 min more.
#   reflexctl optimize experiments/gait_pipeline.yaml      (rerun the same command to resume;
#   raise a stage's optimizer.max_generations in its file to let it go on)
name: gait_pipeline
stages:
  - campaign: gait_pipeline/track_w05.yaml   # three seeds; a 30-generation trial of the 1 s stage picks one
    seeds: [7901, 7902, 7903]
    trial: 30
  - campaign: gait_pipeline/track_w1.yaml
  - campaign: gait_pipeline/track_w2.yaml
  - campaign: gait_pipeline/track_w4.yaml
  - campaign: gait_pipeline/track_w8.yaml
  - campaign: gait_pipeline/walk20.yaml
  - campaign: gait_pipeline/walk20_robust.yaml
