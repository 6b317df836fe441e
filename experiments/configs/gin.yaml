# GIN, CPU preset: sized for a 2-core machine (README default). The paper's values are in paper/.
# Beside the paper's training it starts from demonstrations and uses WCSAC's multiplier
# (docs/RESULTS.md, "GIN runs"): the first 5 000 steps are the rule driver's (noise 0.1), kept
# in a demonstration store that gives a quarter of every batch; the actor is cloned from them
# while the predictor learns on them; the critics then learn alone for 1 000 updates.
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
  cvar_alpha: 0.5
  # The PID Lagrangian on each episode's cost against a limit of 5, as wcsac.yaml: the paper's
  # rule (d 0.01 per step, damp 100) froze GIN ("The episode cost limit and the off-road escape").
  multiplier: pid
  episode_cost_limit: 5
  aux_cost: true
  aux_cost_start: 10000
  aux_cost_value: 0.25     # a hazard step costs a quarter of the lightest touch
  prediction_every: 4      # the prediction step on every 4th update ("Training throughput")
train:
  total_steps: 20000
  updates_per_step: 0.5
  warmup_policy: rule
  random_steps: 5000
  warmup_noise: 0.1
  update_after: 5000
  clone_updates: 5000
  critic_warmup: 1000
  demo_share: 0.25
log:
  method: GIN
