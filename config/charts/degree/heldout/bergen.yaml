# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh 4.8/5.4/60.2/60.5 250 bergen DIR.
image: bergen.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: 4.8
  east: 5.4
  south: 60.2
  north: 60.5
  width: 132
  height: 133
