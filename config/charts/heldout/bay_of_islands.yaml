# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 174.0/174.35/-35.3/-35.1 --cell 250 -o bay_of_islands.yaml
image: bay_of_islands.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32760   # WGS 84 / UTM zone 60S
  x_min: 226500   # easting of the western edge, m
  y_min: 6089500   # northing of the southern edge, m
  width: 131
  height: 93
  west: 174    # the region asked for, degrees
  east: 174.35
  south: -35.3
  north: -35.1
