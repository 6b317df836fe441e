# Table III encoder ablation HMM: a Gaussian HMM (model.hmm_states hidden states, the paper's 3)
# fitted by Baum-Welch on accident-free demonstration samples; the social context of a node is
# its filtered state posterior (algos/hmm.h), WCSAC with DAP on top (algos/hmm_agent.h).
#   gin collect experiments/configs/table2/collect.yaml --successes 200 --out runs/demos/train.bin
#   gin pretrain experiments/configs/table3/hmm.yaml      # -> runs/pretrain-HMM-hmm-seed1/checkpoints/hmm.txt
#   gin train experiments/configs/table3/hmm.yaml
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
  head: dap
  pretrained_encoder: runs/pretrain-HMM-hmm-seed1/checkpoints/hmm.txt
algo:
  name: gin
  prediction: false
  batch_size: 128
  cvar_alpha: 0.1
  cost_limit: 0.01
  damp_scale: 100
  aux_cost: false
train:
  total_steps: 20000
pretrain:
  train_data: runs/demos/train.bin
  successes_only: true
  hmm_iterations: 100
  hmm_tolerance: 0.0001
log:
  method: HMM
