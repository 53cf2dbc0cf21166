# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 21.6/22.3/60.05/60.35 --cell 250 -o turku.yaml
image: turku.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32634   # WGS 84 / UTM zone 34N
  x_min: 533000   # easting of the western edge, m
  y_min: 6657000   # northing of the southern edge, m
  width: 158
  height: 137
  west: 21.6    # the region asked for, degrees
  east: 22.3
  south: 60.05
  north: 60.35
