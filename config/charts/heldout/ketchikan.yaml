# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -131.95/-131.45/55.2/55.5 --cell 250 -o ketchikan.yaml
image: ketchikan.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32609   # WGS 84 / UTM zone 9N
  x_min: 312250   # easting of the western edge, m
  y_min: 6119750   # northing of the southern edge, m
  width: 132
  height: 139
  west: -131.95    # the region asked for, degrees
  east: -131.45
  south: 55.2
  north: 55.5
