# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 174.75/175.2/-36.95/-36.65 --cell 250 -o hauraki.yaml
image: hauraki.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32760   # WGS 84 / UTM zone 60S
  x_min: 298750   # easting of the western edge, m
  y_min: 5908250   # northing of the southern edge, m
  width: 164
  height: 137
  west: 174.75    # the region asked for, degrees
  east: 175.2
  south: -36.95
  north: -36.65
