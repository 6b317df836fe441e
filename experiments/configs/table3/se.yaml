# Table III encoder ablation SE: GIN's social encoder (SE), as in Table I; WCSAC with DAP on top.
#   gin train experiments/configs/table3/se.yaml
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
model:
  encoder: social
  head: dap
algo:
  name: gin
  prediction: true
  batch_size: 128
  cvar_alpha: 0.1
  cost_limit: 0.01
  damp_scale: 100
  aux_cost: true
  aux_cost_start: 10000
train:
  total_steps: 20000
log:
  method: SE
