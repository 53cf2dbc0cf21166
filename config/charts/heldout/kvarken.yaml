# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 21.0/21.6/63.1/63.4 --cell 250 -o kvarken.yaml
image: kvarken.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32634   # WGS 84 / UTM zone 34N
  x_min: 500000   # easting of the western edge, m
  y_min: 6996500   # northing of the southern edge, m
  width: 122
  height: 136
  west: 21    # the region asked for, degrees
  east: 21.6
  south: 63.1
  north: 63.4
