# Tests of the synthetic city generator (teaching mode); they read the GeoPackage back with GDAL.
patrol_add_test(TestSyntheticCity LIBS patrol_core GDAL::GDAL)
add_dependencies(TestSyntheticCity patrol) # cli() runs `patrol synth`
