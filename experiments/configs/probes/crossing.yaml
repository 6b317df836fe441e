# Probe "crossing" (envs/probes.h): SAC on a staged scene that isolates one skill, on the probe map.
seed: 1
env:
  dt: 0.1
  probe: crossing
  # SUMO's own drivers: they do not brake for an ego in the junction (paper traffic would, and
  # full throttle would then get through).
  traffic: yielding
  max_episode_seconds: 60
model:
  encoder: none
  head: maxpool
algo:
  name: sac
  batch_size: 256
  cost_constraint: false
  aux_cost: false
train:
  total_steps: 10000
  random_steps: 1000
eval:
  every_steps: 2000
  episodes: 20
log:
  method: SAC
