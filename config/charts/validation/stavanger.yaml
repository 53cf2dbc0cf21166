# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 5.5/6.1/58.95/59.25 --cell 250 -o stavanger.yaml
image: stavanger.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32631   # WGS 84 / UTM zone 31N
  x_min: 642500   # easting of the western edge, m
  y_min: 6537000   # northing of the southern edge, m
  width: 144
  height: 141
  west: 5.5    # the region asked for, degrees
  east: 6.1
  south: 58.95
  north: 59.25
