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
  cost_limit: 0.01
  damp_scale: 10
  aux_cost: false
train:
  total_steps: 20000
log:
  method: WCSAC
