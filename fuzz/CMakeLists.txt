# fuzz targets: see issue 5
