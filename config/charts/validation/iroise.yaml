# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -5.15/-4.55/48.25/48.55 --cell 250 -o iroise.yaml
image: iroise.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32630   # WGS 84 / UTM zone 30N
  x_min: 340250   # easting of the western edge, m
  y_min: 5345000   # northing of the southern edge, m
  width: 182
  height: 139
  west: -5.15    # the region asked for, degrees
  east: -4.55
  south: 48.25
  north: 48.55
