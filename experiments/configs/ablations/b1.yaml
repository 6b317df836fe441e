# Table IV ablation B1 on the CPU preset: cost N, Wedge N, DAP N, auxiliary cost N.
# GIN's social encoder and prediction loss in every variant; N for DAP means max pooling of Z.
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
  wedge: false
model:
  encoder: social
  head: maxpool
algo:
  name: gin
  batch_size: 128
  cost_constraint: false
  cvar_alpha: 0.1
  cost_limit: 0.01
  damp_scale: 100
  aux_cost: false
  aux_cost_start: 10000
train:
  total_steps: 20000
log:
  method: B1
