# Map renderer, viewport and view (widgets/): offscreen widget tests.
patrol_add_test(TestMapViewport LIBS patrol_widgets)
patrol_add_test(TestMapRenderer LIBS patrol_widgets Qt6::Svg)
patrol_add_test(TestMapView LIBS patrol_widgets)
patrol_add_test(TestMapZoneTools LIBS patrol_widgets)
