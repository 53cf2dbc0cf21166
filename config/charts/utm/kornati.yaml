# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 15.1/15.5/43.7/43.95 --cell 200 -o kornati.yaml
image: kornati.png
resolution: 200        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 508000   # easting of the western edge, m
  y_min: 4838400   # northing of the southern edge, m
  width: 162
  height: 141
  west: 15.1    # the region asked for, degrees
  east: 15.5
  south: 43.7
  north: 43.95
