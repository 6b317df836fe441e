# SAC baseline, CPU preset: single-frame max-pool features, no cost constraint.
seed: 1
env:
  dt: 0.1
  npc_count: 40
model:
  encoder: none
  head: maxpool
algo:
  name: sac
  batch_size: 256
  cost_constraint: false
  aux_cost: false
train:
  total_steps: 20000
log:
  method: SAC
