# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 14.35/14.95/68.1/68.35 --cell 250 -o lofoten.yaml
image: lofoten.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 472750   # easting of the western edge, m
  y_min: 7554000   # northing of the southern edge, m
  width: 101
  height: 113
  west: 14.35    # the region asked for, degrees
  east: 14.95
  south: 68.1
  north: 68.35
