# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 114.05/114.35/22.18/22.38 --cell 250 -o hongkong.yaml
image: hongkong.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32650   # WGS 84 / UTM zone 50N
  x_min: 195750   # easting of the western edge, m
  y_min: 2455000   # northing of the southern edge, m
  width: 126
  height: 92
  west: 114.05    # the region asked for, degrees
  east: 114.35
  south: 22.18
  north: 22.38
