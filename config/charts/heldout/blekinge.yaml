# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 15.3/15.9/56.0/56.25 --cell 250 -o blekinge.yaml
image: blekinge.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 518500   # easting of the western edge, m
  y_min: 6206000   # northing of the southern edge, m
  width: 151
  height: 114
  west: 15.3    # the region asked for, degrees
  east: 15.9
  south: 56
  north: 56.25
