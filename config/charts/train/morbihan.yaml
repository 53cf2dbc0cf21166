# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -3.2/-2.6/47.45/47.75 --cell 200 -o morbihan.yaml
image: morbihan.png
resolution: 200        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32630   # WGS 84 / UTM zone 30N
  x_min: 484800   # easting of the western edge, m
  y_min: 5255000   # northing of the southern edge, m
  width: 227
  height: 168
  west: -3.2    # the region asked for, degrees
  east: -2.6
  south: 47.45
  north: 47.75
