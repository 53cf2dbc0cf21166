# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -6.1/-5.5/57.0/57.35 --cell 250 -o skye.yaml
image: skye.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32630   # WGS 84 / UTM zone 30N
  x_min: 311500   # easting of the western edge, m
  y_min: 6320000   # northing of the southern edge, m
  width: 153
  height: 163
  west: -6.1    # the region asked for, degrees
  east: -5.5
  south: 57
  north: 57.35
