# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -69.1/-68.6/43.95/44.3 --cell 250 -o penobscot.yaml
image: penobscot.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32619   # WGS 84 / UTM zone 19N
  x_min: 491750   # easting of the western edge, m
  y_min: 4866250   # northing of the southern edge, m
  width: 162
  height: 157
  west: -69.1    # the region asked for, degrees
  east: -68.6
  south: 43.95
  north: 44.3
