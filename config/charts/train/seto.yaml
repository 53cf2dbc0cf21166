# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 133.0/133.6/34.2/34.5 --cell 250 -o seto.yaml
image: seto.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32653   # WGS 84 / UTM zone 53N
  x_min: 315500   # easting of the western edge, m
  y_min: 3785000   # northing of the southern edge, m
  width: 224
  height: 138
  west: 133    # the region asked for, degrees
  east: 133.6
  south: 34.2
  north: 34.5
