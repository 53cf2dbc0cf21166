# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 27.2/27.7/36.9/37.2 --cell 250 -o bodrum.yaml
image: bodrum.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32635   # WGS 84 / UTM zone 35N
  x_min: 517500   # easting of the western edge, m
  y_min: 4083750   # northing of the southern edge, m
  width: 180
  height: 135
  west: 27.2    # the region asked for, degrees
  east: 27.7
  south: 36.9
  north: 37.2
