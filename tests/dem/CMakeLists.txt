# DEM engine tests (issue: DEM engine)
