# Experiment 1 scene (PAPER.md): one chart, one fixed start and goal, the paper's radar
# (153 m = 3x3 image at 102 m/cell) and reward. The paper's own cells ((1, 1) -> (40, 40))
# refer to a crop we do not have; on zhoushan they would be a straight line over open
# water. Instead the start (118, 60) lies west and the goal (160, 57) east of the large
# island at x 139..154, y 53..68 (see config/charts/zhoushan.png, y from the south), so
# the straight line crosses land and the USV must go round the island's north or south
# end, accepting steps that do not bring it closer (r1 = -7). Both cells are water and
# connected (EpisodeSource checks this; A* length 4.92 km, 42 moves; the greedy planner needs 83).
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
    - {start: [118, 60], goal: [160, 57]}
