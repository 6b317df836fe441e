# WCSAC baseline, CPU preset: single-frame max-pool features, cost constraint on, no prediction.
seed: 1
env:
  dt: 0.1
  npc_count: 40
  # An episode that ends off the road costs as a hard collision; free, it was the constraint's
  # escape (docs/RESULTS.md, wave 2 session 4: 0.19 -> 0.39 success on 100 episodes).
  off_road_cost: 50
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
