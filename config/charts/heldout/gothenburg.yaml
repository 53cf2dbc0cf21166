# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 11.55/12.0/57.55/57.8 --cell 250 -o gothenburg.yaml
image: gothenburg.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32632   # WGS 84 / UTM zone 32N
  x_min: 651500   # easting of the western edge, m
  y_min: 6381250   # northing of the southern edge, m
  width: 113
  height: 117
  west: 11.55    # the region asked for, degrees
  east: 12
  south: 57.55
  north: 57.8
