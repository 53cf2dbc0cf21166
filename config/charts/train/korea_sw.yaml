# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 126.0/126.5/34.4/34.8 --cell 250 -o korea_sw.yaml
image: korea_sw.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32652   # WGS 84 / UTM zone 52N
  x_min: 224000   # easting of the western edge, m
  y_min: 3809250   # northing of the southern edge, m
  width: 190
  height: 183
  west: 126    # the region asked for, degrees
  east: 126.5
  south: 34.4
  north: 34.8
