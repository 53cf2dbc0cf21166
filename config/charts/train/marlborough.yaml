# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 173.7/174.3/-41.35/-41.0 --cell 250 -o marlborough.yaml
image: marlborough.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32760   # WGS 84 / UTM zone 60S
  x_min: 222250   # easting of the western edge, m
  y_min: 5417000   # northing of the southern edge, m
  width: 208
  height: 163
  west: 173.7    # the region asked for, degrees
  east: 174.3
  south: -41.35
  north: -41
