# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh 15.55/15.95/43.6/43.85 250 sibenik DIR.
image: sibenik.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: 15.55
  east: 15.95
  south: 43.6
  north: 43.85
  width: 129
  height: 111
