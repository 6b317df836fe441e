# GIN with the values of the authors' code: 20 Hz, H 24, T_f 24, batch 500, replay 50 000,
# 500 000 env steps, 5 000 random steps, hazard cost from step 10 000, alpha 0.1, damp 100.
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
  history: 24
  horizon: 24
  d_close: 15
  hops: 2
  wedge: true
  edge_tau: 5
  normalization: column
model:
  encoder: social
  head: dap
  channels: 64
  blocks: 3
  temporal_kernel: 5
  gru_layers: 2
  gru_hidden: 64
  decoder_dropout: 0.5
  fusion_dim: 256
  dap_tau: 5
  actor_hidden: 256
  critic_hidden: 256
algo:
  name: gin
  gamma: 0.99
  polyak_tau: 0.005
  batch_size: 500
  lr: 3.0e-4
  lr_final: 1.0e-4
  lr_decay_steps: 500000
  grad_clip: 1.0
  cost_constraint: true
  cost_limit: 0.01
  cvar_alpha: 0.1
  damp_scale: 100
  aux_cost: true
  aux_cost_start: 10000
  teacher_forcing: 0.5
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
  method: GIN
