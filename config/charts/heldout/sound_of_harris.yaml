# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -7.3/-6.8/57.6/57.9 --cell 250 -o sound_of_harris.yaml
image: sound_of_harris.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32629   # WGS 84 / UTM zone 29N
  x_min: 600750   # easting of the western edge, m
  y_min: 6385250   # northing of the southern edge, m
  width: 123
  height: 138
  west: -7.3    # the region asked for, degrees
  east: -6.8
  south: 57.6
  north: 57.9
