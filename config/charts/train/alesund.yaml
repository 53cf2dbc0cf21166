# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 5.9/6.7/62.3/62.65 --cell 250 -o alesund.yaml
image: alesund.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32632   # WGS 84 / UTM zone 32N
  x_min: 339250   # easting of the western edge, m
  y_min: 6909500   # northing of the southern edge, m
  width: 172
  height: 164
  west: 5.9    # the region asked for, degrees
  east: 6.7
  south: 62.3
  north: 62.65
