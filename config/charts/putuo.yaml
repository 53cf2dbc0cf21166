# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 122.28/122.46/29.93/30.01 --cell 102 -o putuo.yaml
image: putuo.png
resolution: 102        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32651   # WGS 84 / UTM zone 51N
  x_min: 430440   # easting of the western edge, m
  y_min: 3311124   # northing of the southern edge, m
  width: 172
  height: 89
  west: 122.28    # the region asked for, degrees
  east: 122.46
  south: 29.93
  north: 30.01
