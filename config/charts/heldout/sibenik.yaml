# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 15.55/15.95/43.6/43.85 --cell 250 -o sibenik.yaml
image: sibenik.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 544000   # easting of the western edge, m
  y_min: 4827500   # northing of the southern edge, m
  width: 131
  height: 113
  west: 15.55    # the region asked for, degrees
  east: 15.95
  south: 43.6
  north: 43.85
