# GSHHG 2.3.7 full-resolution shoreline (gmt grdlandmask) on a UTM grid, made by
#   usv chart make --region 122.106833/122.286833/29.817667/29.893333 --cell 102 -o zhoushan.yaml
image: zhoushan.png
resolution: 102        # metres per cell, square on the UTM grid
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
geo:
  crs: EPSG:32651   # WGS 84 / UTM zone 51N
  x_min: 413610   # easting of the western edge, m
  y_min: 3298782   # northing of the southern edge, m
  width: 172
  height: 84
  west: 122.106833    # the region asked for, degrees
  east: 122.286833
  south: 29.817667
  north: 29.893333
