# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 24.9/25.6/36.85/37.2 --cell 250 -o cyclades.yaml
image: cyclades.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32635   # WGS 84 / UTM zone 35N
  x_min: 312750   # easting of the western edge, m
  y_min: 4079000   # northing of the southern edge, m
  width: 253
  height: 161
  west: 24.9    # the region asked for, degrees
  east: 25.6
  south: 36.85
  north: 37.2
