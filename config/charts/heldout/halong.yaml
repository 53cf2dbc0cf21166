# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 107.0/107.35/20.75/20.95 --cell 250 -o halong.yaml
image: halong.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32648   # WGS 84 / UTM zone 48N
  x_min: 707750   # easting of the western edge, m
  y_min: 2295750   # northing of the southern edge, m
  width: 148
  height: 91
  west: 107    # the region asked for, degrees
  east: 107.35
  south: 20.75
  north: 20.95
