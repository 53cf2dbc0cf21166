# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 17.65/18.15/42.6/42.85 --cell 250 -o elaphiti.yaml
image: elaphiti.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32633   # WGS 84 / UTM zone 33N
  x_min: 716500   # easting of the western edge, m
  y_min: 4719750   # northing of the southern edge, m
  width: 168
  height: 117
  west: 17.65    # the region asked for, degrees
  east: 18.15
  south: 42.6
  north: 42.85
