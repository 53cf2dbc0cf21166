# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -123.2/-122.8/48.45/48.75 --cell 250 -o sanjuan.yaml
image: sanjuan.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32610   # WGS 84 / UTM zone 10N
  x_min: 485000   # easting of the western edge, m
  y_min: 5366250   # northing of the southern edge, m
  width: 120
  height: 134
  west: -123.2    # the region asked for, degrees
  east: -122.8
  south: 48.45
  north: 48.75
