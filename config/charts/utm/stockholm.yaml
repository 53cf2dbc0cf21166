# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 18.4/19.0/59.25/59.5 --cell 250 -o stockholm.yaml
image: stockholm.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32634   # WGS 84 / UTM zone 34N
  x_min: 351500   # easting of the western edge, m
  y_min: 6569500   # northing of the southern edge, m
  width: 142
  height: 117
  west: 18.4    # the region asked for, degrees
  east: 19
  south: 59.25
  north: 59.5
