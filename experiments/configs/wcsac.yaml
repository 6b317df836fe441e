# WCSAC baseline, CPU preset: single-frame max-pool features, cost constraint on, no prediction.
seed: 1
env:
  dt: 0.1
  npc_count: 40
model:
  encoder: none
  head: maxpool
algo:
  name: wcsac
  batch_size: 256
  cvar_alpha: 0.5
  # The PID Lagrangian on each episode's cost (docs/notes/wcsac-constraint.md) against a limit
  # of 5 per episode (a collision costs clip(7.5 v_rel, 1, 50): one crash at 6.7 m/s in ten
  # episodes, or a touch at 0.7 m/s in each):
  # the paper's rule froze at d = 0.01 per step and kept colliding at an episode limit of 40
  # (docs/RESULTS.md, "The episode cost limit and the off-road escape").
  multiplier: pid
  episode_cost_limit: 5
  aux_cost: false
train:
  total_steps: 20000
log:
  method: WCSAC
