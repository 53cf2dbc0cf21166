# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 121.95/122.45/29.85/30.15 --cell 300 -o zhoushan_archipelago.yaml
image: zhoushan_archipelago.png
resolution: 300        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32651   # WGS 84 / UTM zone 51N
  x_min: 398400   # easting of the western edge, m
  y_min: 3302100   # northing of the southern edge, m
  width: 163
  height: 113
  west: 121.95    # the region asked for, degrees
  east: 122.45
  south: 29.85
  north: 30.15
