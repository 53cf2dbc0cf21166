# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 4.8/5.4/60.2/60.5 --cell 250 -o bergen.yaml
image: bergen.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32631   # WGS 84 / UTM zone 31N
  x_min: 598750   # easting of the western edge, m
  y_min: 6675000   # northing of the southern edge, m
  width: 138
  height: 139
  west: 4.8    # the region asked for, degrees
  east: 5.4
  south: 60.2
  north: 60.5
