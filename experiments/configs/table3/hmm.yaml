# Table III encoder ablation HMM: a Gaussian HMM (model.hmm_states hidden states, the paper's 3)
# fitted by Baum-Welch on accident-free demonstration samples; the social context of a node is
# its filtered state posterior (algos/hmm.h). Fit:
#   gin pretrain experiments/configs/table3/hmm.yaml
# (needs runs/demos/train.bin, see experiments/configs/table2/collect.yaml). Training a policy on
# the HMM context (gin train with model.encoder hmm) is not wired into the GIN agent yet.
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
model:
  encoder: hmm
  hmm_states: 3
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
  method: HMM
