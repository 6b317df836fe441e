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
  # d from an episode limit (d = 4.0 at 1 000 steps): CVaR settles at d with kappa 1.4-2.1;
  # the per-step 0.01 froze the policy.
  episode_cost_limit: 40
  damp_scale: 10
  aux_cost: false
train:
  total_steps: 20000
log:
  method: WCSAC
