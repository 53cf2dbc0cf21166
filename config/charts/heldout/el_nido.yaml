# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 119.2/119.6/11.0/11.35 --cell 250 -o el_nido.yaml
image: el_nido.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32650   # WGS 84 / UTM zone 50N
  x_min: 740000   # easting of the western edge, m
  y_min: 1216750   # northing of the southern edge, m
  width: 177
  height: 157
  west: 119.2    # the region asked for, degrees
  east: 119.6
  south: 11
  north: 11.35
