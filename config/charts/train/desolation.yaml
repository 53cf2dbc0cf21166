# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -125.2/-124.6/49.9/50.3 --cell 250 -o desolation.yaml
image: desolation.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32610   # WGS 84 / UTM zone 10N
  x_min: 342000   # easting of the western edge, m
  y_min: 5528500   # northing of the southern edge, m
  width: 177
  height: 184
  west: -125.2    # the region asked for, degrees
  east: -124.6
  south: 49.9
  north: 50.3
