# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region -70.3/-69.8/43.55/43.85 --cell 250 -o casco_bay.yaml
image: casco_bay.png
resolution: 250        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32619   # WGS 84 / UTM zone 19N
  x_min: 394750   # easting of the western edge, m
  y_min: 4822000   # northing of the southern edge, m
  width: 164
  height: 137
  west: -70.3    # the region asked for, degrees
  east: -69.8
  south: 43.55
  north: 43.85
