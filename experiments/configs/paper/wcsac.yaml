# WCSAC baseline with the reference's values: single-frame max-pool features (9 per vehicle),
# WCSAC's own risk level 0.5, 20 Hz, batch 500, 500 000 env steps.
seed: 1
env:
  dt: 0.05
  npc_count: 40
  max_episode_seconds: 50
  # The paper's scene: its traffic, a reward without a charge for costs, free off-road ends.
  traffic: paper
  off_road_cost: 0
  reward:
    cost: 0
features:
  leader: false
  nodes: 10
  history: 1
  horizon: 1
model:
  encoder: none
  head: maxpool
  fusion_dim: 256
  actor_hidden: 256
  critic_hidden: 256
algo:
  name: wcsac
  batch_size: 500
  lr: 3.0e-4
  lr_final: 1.0e-4
  lr_decay_steps: 500000
  cost_constraint: true
  cost_limit: 0.01
  cvar_alpha: 0.5
  damp_scale: 10
  aux_cost: false
train:
  total_steps: 500000
  random_steps: 5000
  update_after: 5000
  replay_size: 50000
  checkpoint_every: 10000
  threads: 2
eval:
  every_steps: 10000
  episodes: 20
log:
  method: WCSAC
