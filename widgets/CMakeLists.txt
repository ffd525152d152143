# patrol_render: painting on any paint device (the map, the replay overlay, the patrols' colours);
# Qt Gui only, so the report and the CLI use it without widgets.
add_library(patrol_render SHARED
  ColorRamp.cpp ColorRamp.h
  MapBackground.cpp MapBackground.h
  MapRenderer.cpp MapRenderer.h
  MapStyle.cpp MapStyle.h
  MapViewport.cpp MapViewport.h
  PatrolPalette.cpp PatrolPalette.h
  ReplayOverlay.cpp ReplayOverlay.h
)
target_include_directories(patrol_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
patrol_unity_build(patrol_render)
target_link_libraries(patrol_render PUBLIC patrol_options patrol_core Qt6::Gui)

# patrol_widgets: the map view and its tools.
add_library(patrol_widgets SHARED
  FlowLayout.cpp FlowLayout.h
  MapTool.cpp MapTool.h
  MapView.cpp MapView.h
  PanZoomTool.cpp PanZoomTool.h
  PolygonCheck.cpp PolygonCheck.h
  ReplayTool.cpp ReplayTool.h
  VertexEditTool.cpp VertexEditTool.h
  ZoneDrawTool.cpp ZoneDrawTool.h
  ZoneSelectTool.cpp ZoneSelectTool.h
)
target_include_directories(patrol_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
patrol_unity_build(patrol_widgets)
target_link_libraries(patrol_widgets PUBLIC patrol_options patrol_core patrol_render Qt6::Gui Qt6::Widgets Qt6::Concurrent Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
