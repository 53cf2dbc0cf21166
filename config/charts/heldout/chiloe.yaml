# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -73.7/-73.2/-42.6/-42.3 --cell 250 -o chiloe.yaml
image: chiloe.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32718   # WGS 84 / UTM zone 18S
  x_min: 606500   # easting of the western edge, m
  y_min: 5282000   # northing of the southern edge, m
  width: 168
  height: 137
  west: -73.7    # the region asked for, degrees
  east: -73.2
  south: -42.6
  north: -42.3
