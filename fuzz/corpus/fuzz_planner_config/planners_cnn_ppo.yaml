# The shipped CNN-PPO model (Experiment 1 start/goal, egocentric observation; training
# config and summary: models/cnn_ppo_zhoushan.{yaml,summary.json}) as a planner.
#   usv eval --planner-config config/planners/cnn_ppo.yaml \
#            --scenario config/experiments/exp1_zhoushan_fixed.yaml --episodes 1
# The model needs a 3x3 radar image: radar range / resolution in [1, 2) cells (153 m at
# 102 m/cell); another range is refused with an error. Being egocentric, it runs on any
# chart, but it was trained on one start/goal only.
plugin: policy
model: ../../models/cnn_ppo_zhoushan.safetensors
deterministic: true
seed: 1
