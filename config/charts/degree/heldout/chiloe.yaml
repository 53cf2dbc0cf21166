# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh -73.7/-73.2/-42.6/-42.3 250 chiloe DIR.
image: chiloe.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: -73.7
  east: -73.2
  south: -42.6
  north: -42.3
  width: 164
  height: 133
