# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 10.2/10.9/54.8/55.15 --cell 250 -o funen.yaml
image: funen.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32632   # WGS 84 / UTM zone 32N
  x_min: 576250   # easting of the western edge, m
  y_min: 6073000   # northing of the southern edge, m
  width: 184
  height: 161
  west: 10.2    # the region asked for, degrees
  east: 10.9
  south: 54.8
  north: 55.15
