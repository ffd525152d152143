# The studio (app/studio): project files and the main window, offscreen.
patrol_add_test(TestStudioProject LIBS patrol_app)
patrol_add_test(TestStudioWindow LIBS patrol_app)
patrol_add_test(TestStudioZones LIBS patrol_app)
patrol_add_test(TestStudioRecovery LIBS patrol_app)
patrol_add_test(TestStudioLatency LIBS patrol_app)
patrol_add_test(TestStudioLanguage LIBS patrol_app)
patrol_add_test(TestStudioImport LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioImportCsv LIBS patrol_app GDAL::GDAL)
