# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -126.8/-126.2/50.6/50.9 --cell 250 -o broughton.yaml
image: broughton.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32609   # WGS 84 / UTM zone 9N
  x_min: 654500   # easting of the western edge, m
  y_min: 5607500   # northing of the southern edge, m
  width: 175
  height: 140
  west: -126.8    # the region asked for, degrees
  east: -126.2
  south: 50.6
  north: 50.9
