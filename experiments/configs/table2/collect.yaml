# Table II data: rule-driver demonstrations on the CPU preset's scene (dt 0.1 s, 40 NPCs).
#   gin collect experiments/configs/table2/collect.yaml --successes 200 --out runs/demos/train.bin
#   gin collect experiments/configs/table2/collect.yaml --episodes 20 --seed 1001 --out runs/demos/test.bin
# (the paper: 200 successful episodes to train on, 20 with successes and failures to test on)
seed: 1
env:
  dt: 0.1
  npc_count: 40
features:
  nodes: 10
  history: 12
  horizon: 12
log:
  method: rule
