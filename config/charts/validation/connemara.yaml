# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -10.1/-9.5/53.2/53.45 --cell 250 -o connemara.yaml
image: connemara.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32629   # WGS 84 / UTM zone 29N
  x_min: 426500   # easting of the western edge, m
  y_min: 5894500   # northing of the southern edge, m
  width: 162
  height: 114
  west: -10.1    # the region asked for, degrees
  east: -9.5
  south: 53.2
  north: 53.45
