# Experiment 3 (PAPER.md): generalisation to a new chart, new obstacles and a new goal. putuo
# is the Zhoushan coast north-east of the Experiment 1 chart, made at the same 102 m cells
# (usv chart make, UTM 51N) so the Experiment 1 model's radar image fits. The pair lies
# either side of an island: A* 8.24 km, 70 moves, against 7.14 km in a straight line.
#   tools/paper_experiments.sh 3
chart: ../charts/putuo.yaml
episodes: 5
seed: 1
step_limit: 100
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 153
  off_chart_as_obstacle: true
reward:
  closer: 1
  not_closer: -1.5
  collision: -5
  idle: -0.002
  goal: 100
  terminal_penalty: -5
  goal_tolerance_cells: 0.1
start_goal:
  mode: fixed
  pairs:
    - {start: [75, 60], goal: [145, 60]}
