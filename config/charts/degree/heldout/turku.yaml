# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh 21.6/22.3/60.05/60.35 250 turku DIR.
image: turku.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: 21.6
  east: 22.3
  south: 60.05
  north: 60.35
  width: 155
  height: 133
