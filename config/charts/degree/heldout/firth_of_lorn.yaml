# GSHHG 2.3.7 full-resolution shoreline rasterized with gmt grdlandmask (pixel registration),
# made by tools/make_gshhg_chart.sh -6.0/-5.4/56.15/56.45 250 firth_of_lorn DIR.
image: firth_of_lorn.png
resolution: 250        # metres per cell (approximate, at the chart's centre latitude)
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:4326
  west: -6.0
  east: -5.4
  south: 56.15
  north: 56.45
  width: 148
  height: 133
