# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -6.0/-5.4/56.15/56.45 --cell 250 -o firth_of_lorn.yaml
image: firth_of_lorn.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32630   # WGS 84 / UTM zone 30N
  x_min: 313500   # easting of the western edge, m
  y_min: 6225250   # northing of the southern edge, m
  width: 155
  height: 140
  west: -6    # the region asked for, degrees
  east: -5.4
  south: 56.15
  north: 56.45
