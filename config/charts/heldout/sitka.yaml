# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -135.65/-135.2/56.95/57.2 --cell 250 -o sitka.yaml
image: sitka.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32608   # WGS 84 / UTM zone 8N
  x_min: 460250   # easting of the western edge, m
  y_min: 6311750   # northing of the southern edge, m
  width: 111
  height: 113
  west: -135.65    # the region asked for, degrees
  east: -135.2
  south: 56.95
  north: 57.2
