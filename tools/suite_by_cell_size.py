#!/usr/bin/env python3
"""Success and mean path / optimum per cell size, from the runs/*.json of a usv suite whose
charts are named NAME_125m, NAME (250 m) and NAME_500m, as config/suites/zero_shot_cell_sizes.yaml:

    tools/suite_by_cell_size.py runs/zero_shot_cell_sizes

The path ratio is the mean over the episodes that reached the goal, as usv suite computes it."""
import collections
import glob
import json
import sys

if len(sys.argv) != 2 or not glob.glob(sys.argv[1] + '/runs/*.json'):
    sys.exit('usage: tools/suite_by_cell_size.py SUITE_OUT_DIR (with runs/*.json from usv suite --out)')
agg=collections.defaultdict(lambda:[0,0,[]])
for f in glob.glob(sys.argv[1]+'/runs/*.json'):
    name=f.split('/')[-1][:-5]
    d=json.load(open(f))
    for mode in ('known','partial','unknown'):
        if '_'+mode+'_' in name:
            chart,planner=name.split('_'+mode+'_'); break
    size='125 m' if chart.endswith('125m') else '500 m' if chart.endswith('500m') else '250 m'
    a=agg[(planner,mode,size)]
    for e in d['episodes']:
        a[1]+=1
        if e['outcome']=='goal':
            a[0]+=1; a[2].append(e['path_length_m']/e['optimal_length_m'])
print('| planner | mode | 125 m cells | 250 m cells | 500 m cells |\n|---|---|---|---|---|')
for mode in ('known','partial','unknown'):
  for planner in ['dstar_lite','dstar_lite_soft_chart','dstar_lite_learned_chart','greedy','generalist','generalist_guided',
                  'generalist_guided_trust_chart','generalist_guided_fixed_price']:
    cells=[]
    for size in ('125 m','250 m','500 m'):
        s,n,r=agg[(planner,mode,size)]
        cells.append(f"{100*s/n:.1f} % / {sum(r)/len(r):.3f}")
    print(f"| {planner} | {mode} | "+' | '.join(cells)+' |')
