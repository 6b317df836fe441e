# A tiny GIN configuration for end-to-end tests: small networks, short episodes, few steps.
seed: 3
env:
  dt: 0.1
  npc_count: 8
  max_episode_seconds: 8
features:
  nodes: 4
  history: 3
  horizon: 3
model:
  channels: 8
  blocks: 1
  temporal_kernel: 3
  gru_layers: 1
  gru_hidden: 8
  fusion_dim: 16
  actor_hidden: 16
  critic_hidden: 16
algo:
  name: gin
  batch_size: 8
  aux_cost_start: 100
train:
  total_steps: 240
  random_steps: 60
  update_after: 40
  checkpoint_every: 80
  replay_size: 2000
  threads: 1
eval:
  every_steps: 120
  episodes: 2
log:
  method: GIN-tiny
  progress_seconds: 1
