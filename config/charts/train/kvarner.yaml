# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 14.3/14.9/44.6/45.0 --cell 250 -o kvarner.yaml
image: kvarner.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 444250   # easting of the western edge, m
  y_min: 4938500   # northing of the southern edge, m
  width: 192
  height: 179
  west: 14.3    # the region asked for, degrees
  east: 14.9
  south: 44.6
  north: 45
