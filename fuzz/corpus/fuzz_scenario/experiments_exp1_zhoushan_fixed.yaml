# Experiment 1 scene (PAPER.md): one chart, one fixed start and goal, the paper's radar
# (153 m = 3x3 image at 102 m/cell) and reward. The paper's own cells ((1, 1) -> (40, 40))
# refer to a crop we do not have; on zhoushan they would be a straight line over open
# water. Instead the start (120, 61) lies west and the goal (162, 57) east of the large
# island at about x 141..156, y 54..69 (see config/charts/zhoushan.png, y from the south), so
# the straight line crosses land and the USV must go round the island's north or south
# end, accepting steps that do not bring it closer (r1 = -7). Both cells are water and
# connected (EpisodeSource checks this; A* length 4.96 km, 42 moves). They are the cells of
# 29.873494 N 122.232304 E and 29.870725 N 122.276774 E, the pair first chosen on the degree
# grid (config/charts/degree/zhoushan.yaml: (118, 60) -> (160, 57), 4.92 km, 42 moves).
# step_limit 100 (2.4x the optimal 42 moves): see common/rl/README.md, "The paper's reward
# on this grid", for why a long limit lets a learner profit from zigzags and loops.
# Used by config/train/{cnn_ppo,ppo}_zhoushan.yaml and for `usv eval` of the trained model.
chart: chart.yaml
episodes: 5
seed: 1
step_limit: 100
edge_policy: terminate
allow_corner_cutting: false
radar:
  range_m: 153
  off_chart_as_obstacle: true
reward:
  closer: 5
  not_closer: -7
  collision: -5
  idle: -0.002
  goal: 100
  terminal_penalty: -5
  goal_tolerance_cells: 0.1
start_goal:
  mode: fixed
  pairs:
    - {start: [120, 61], goal: [162, 57]}
