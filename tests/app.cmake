# The studio (app/studio): project files and the main window, offscreen.
patrol_add_test(TestStudioProject LIBS patrol_app)
patrol_add_test(TestStudioWindow LIBS patrol_app)
patrol_add_test(TestStudioZones LIBS patrol_app)
patrol_add_test(TestStudioRecovery LIBS patrol_app)
add_dependencies(TestStudioRecovery patrol-studio) # screenshotModeNeverAsks runs it
patrol_add_test(TestStudioLatency LIBS patrol_app)
# It measures the GUI thread's response times: nothing else may load the machine meanwhile.
set_tests_properties(TestStudioLatency PROPERTIES RUN_SERIAL TRUE)
patrol_add_test(TestStudioLanguage LIBS patrol_app)
patrol_add_test(TestStudioImport LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioImportCsv LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioCrimeFilter LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioZoneImport LIBS patrol_app)
patrol_add_test(TestStudioWalkthrough LIBS patrol_app)
patrol_add_test(TestStudioPreferences LIBS patrol_app)
patrol_add_test(TestStudioTraining LIBS patrol_app)
patrol_add_test(TestStudioStudy LIBS patrol_app)
patrol_add_test(TestStudioEvaluation LIBS patrol_app)
add_dependencies(TestStudioEvaluation patrol) # the table equals `patrol evaluate --json`
patrol_add_test(TestStudioTeaching LIBS patrol_app)
patrol_add_test(TestStudioRuns LIBS patrol_app)
set_tests_properties(TestStudioRuns PROPERTIES TIMEOUT 300)
patrol_add_test(TestStudioPlanner LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioReport LIBS patrol_app GDAL::GDAL)
add_dependencies(TestStudioReport patrol) # cliReportMatchesStudio runs `patrol report`
patrol_add_test(TestStudioStudyRuns LIBS patrol_app)
patrol_add_test(TestStudioReplay LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioReplayTrained LIBS patrol_app)
patrol_add_test(TestStudioSyntheticCity LIBS patrol_app GDAL::GDAL)
patrol_add_test(TestStudioSession LIBS patrol_app)
patrol_add_test(TestStudioRefusedSource LIBS patrol_app)
patrol_add_test(TestStudioWording LIBS patrol_app)
patrol_add_test(TestStudioHelp LIBS patrol_app)
add_dependencies(TestStudioHelp patrol_stage_guide) # reads the README staged in share/patrolstudio
# The install: a temporary prefix, moved, then the installed programs run from there.
patrol_add_test(TestInstall LIBS Qt6::Gui)
target_compile_definitions(TestInstall PRIVATE PATROL_CMAKE_COMMAND="${CMAKE_COMMAND}" PATROL_CPACK_COMMAND="${CMAKE_CPACK_COMMAND}")
add_dependencies(TestInstall patrol patrol-studio patrol_stage_sample patrol_stage_guide)
set_tests_properties(TestInstall PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# One policy choice, the same episodes in the CLI, in process and in every dock.
patrol_add_test(TestPolicyChoice LIBS patrol_app GDAL::GDAL)
add_dependencies(TestPolicyChoice patrol)
patrol_add_test(TestStudioTask LIBS patrol_app)
patrol_add_test(TestReportChart LIBS patrol_report)
# The first start on a 1366 x 768 laptop screen, and again on a 1920 x 1080 one.
patrol_add_test(TestStudioFirstStart LIBS patrol_app)
add_test(NAME TestStudioFirstStart1080 COMMAND TestStudioFirstStart)
set_tests_properties(TestStudioFirstStart1080 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;PATROL_TEST_SCREEN=1920x1080")
