# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 129.5/129.85/33.05/33.3 --cell 250 -o kujukushima.yaml
image: kujukushima.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32652   # WGS 84 / UTM zone 52N
  x_min: 546500   # easting of the western edge, m
  y_min: 3656750   # northing of the southern edge, m
  width: 132
  height: 113
  west: 129.5    # the region asked for, degrees
  east: 129.85
  south: 33.05
  north: 33.3
