# The zero-shot model of config/train/cnn_ppo_three_charts.yaml (trained on hongkong,
# stockholm and sanjuan), after
#   usv train --config config/train/cnn_ppo_three_charts.yaml --out runs/cnn_ppo_three_charts
# run on the unseen Kornati chart:
#   usv eval --planner-config config/planners/cnn_ppo_three_charts.yaml \
#            --scenario config/scenarios/kornati_random.yaml --episodes 100 --json kornati.json
# Sampled, not argmax: on charts it has not seen, the argmax policy can repeat a pair of
# moves forever where a sample breaks the loop (compare with deterministic: true).
plugin: policy
model: ../../runs/cnn_ppo_three_charts/model.safetensors
deterministic: false
seed: 1
