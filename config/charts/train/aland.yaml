# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 19.6/20.5/59.95/60.35 --cell 250 -o aland.yaml
image: aland.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32634   # WGS 84 / UTM zone 34N
  x_min: 421750   # easting of the western edge, m
  y_min: 6645750   # northing of the southern edge, m
  width: 203
  height: 182
  west: 19.6    # the region asked for, degrees
  east: 20.5
  south: 59.95
  north: 60.35
