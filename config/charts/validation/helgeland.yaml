# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 12.2/12.8/65.9/66.2 --cell 250 -o helgeland.yaml
image: helgeland.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 372250   # easting of the western edge, m
  y_min: 7310500   # northing of the southern edge, m
  width: 115
  height: 139
  west: 12.2    # the region asked for, degrees
  east: 12.8
  south: 65.9
  north: 66.2
