# Map renderer, viewport and view (widgets/): offscreen widget tests.
patrol_add_test(TestMapViewport LIBS patrol_widgets)
patrol_add_test(TestMapRenderer LIBS patrol_widgets Qt6::Svg)
patrol_add_test(TestMapView LIBS patrol_widgets)
patrol_add_test(TestMapZoneTools LIBS patrol_widgets)
patrol_add_test(TestMapZoneSelect LIBS patrol_widgets)
# The same view tests on a 2x (HiDPI) screen.
add_test(NAME TestMapViewHiDpi COMMAND TestMapView)
set_tests_properties(TestMapViewHiDpi PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2")
# The route replay overlay, on a plain image and an SVG generator.
patrol_add_test(TestReplayOverlay LIBS patrol_widgets Qt6::Svg)
# The flow layout of the docks' rows of buttons.
patrol_add_test(TestFlowLayout LIBS patrol_widgets)
