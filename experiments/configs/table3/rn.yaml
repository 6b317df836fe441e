# Table III encoder ablation RN: random-noise social context (no prediction, so no hazard cost); WCSAC with DAP on top.
#   gin train experiments/configs/table3/rn.yaml
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
model:
  encoder: random_noise
  head: dap
algo:
  name: gin
  prediction: false
  batch_size: 128
  cvar_alpha: 0.1
  cost_limit: 0.01
  damp_scale: 100
  aux_cost: false
  aux_cost_start: 10000
train:
  total_steps: 20000
log:
  method: RN
