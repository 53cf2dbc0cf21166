# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 22.9/23.5/58.5/58.8 --cell 250 -o vainameri.yaml
image: vainameri.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32634   # WGS 84 / UTM zone 34N
  x_min: 609750   # easting of the western edge, m
  y_min: 6485750   # northing of the southern edge, m
  width: 144
  height: 139
  west: 22.9    # the region asked for, degrees
  east: 23.5
  south: 58.5
  north: 58.8
