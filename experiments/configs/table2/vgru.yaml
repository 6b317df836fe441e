# Table II, V-GRU: a GRU encoder-decoder per node, no graph, trained offline (no RL):
#   gin pretrain experiments/configs/table2/vgru.yaml
#   gin predict-eval runs/pretrain-V-GRU-vgru-seed1 --data runs/demos/test.bin
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
model:
  own_motion: true   # each vehicle's own motion beside the relative channels (docs/RESULTS.md, Table II)
  encoder: vgru
algo:
  teacher_forcing: 0.5
pretrain:
  train_data: runs/demos/train.bin   # gin collect experiments/configs/table2/collect.yaml --successes 200 --out runs/demos/train.bin
  test_data: runs/demos/test.bin     # gin collect experiments/configs/table2/collect.yaml --episodes 20 --seed 1001 --out runs/demos/test.bin
  successes_only: true
  validation_fraction: 0.1
  epochs: 30
  patience: 5
  batch_size: 64
  lr: 0.001
  stride: 1
log:
  method: V-GRU
