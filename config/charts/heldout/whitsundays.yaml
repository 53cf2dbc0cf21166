# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 148.75/149.1/-20.35/-20.1 --cell 250 -o whitsundays.yaml
image: whitsundays.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32755   # WGS 84 / UTM zone 55S
  x_min: 682500   # easting of the western edge, m
  y_min: 7748250   # northing of the southern edge, m
  width: 149
  height: 113
  west: 148.75    # the region asked for, degrees
  east: 149.1
  south: -20.35
  north: -20.1
