# Table II, GIN: the predictor trained online with the policy (gin train), then evaluated on
# the same test file as the offline baselines:
#   gin train experiments/configs/table2/gin.yaml
#   gin predict-eval runs/GIN-gin-seed1 --data runs/demos/test.bin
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
  batch_size: 128
  cvar_alpha: 0.1
  cost_limit: 0.01
  damp_scale: 100
  aux_cost: true
  aux_cost_start: 10000
train:
  total_steps: 20000
log:
  method: GIN
