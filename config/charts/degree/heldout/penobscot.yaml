# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh -69.1/-68.6/43.95/44.3 250 penobscot DIR.
image: penobscot.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: -69.1
  east: -68.6
  south: 43.95
  north: 44.3
  width: 160
  height: 156
