# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -74.2/-73.6/-45.0/-44.7 --cell 250 -o chonos.yaml
image: chonos.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32718   # WGS 84 / UTM zone 18S
  x_min: 563000   # easting of the western edge, m
  y_min: 5016000   # northing of the southern edge, m
  width: 192
  height: 137
  west: -74.2    # the region asked for, degrees
  east: -73.6
  south: -45
  north: -44.7
