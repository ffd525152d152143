# Tests of the synthetic city generator (issue 6, teaching mode); they read the GeoPackage back with GDAL.
patrol_add_test(TestSyntheticCity LIBS patrol_core GDAL::GDAL)
add_dependencies(TestSyntheticCity patrol) # cli() runs `patrol synth`
