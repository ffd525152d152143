add_library(patrol_widgets SHARED
  ColorRamp.cpp ColorRamp.h
  MapRenderer.cpp MapRenderer.h
  MapStyle.cpp MapStyle.h
  MapTool.cpp MapTool.h
  MapView.cpp MapView.h
  MapViewport.cpp MapViewport.h
  PanZoomTool.cpp PanZoomTool.h
  PolygonCheck.cpp PolygonCheck.h
  ReplayOverlay.cpp ReplayOverlay.h
  ReplayTool.cpp ReplayTool.h
  VertexEditTool.cpp VertexEditTool.h
  ZoneDrawTool.cpp ZoneDrawTool.h
  ZoneSelectTool.cpp ZoneSelectTool.h
)
target_include_directories(patrol_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(patrol_widgets PUBLIC patrol_options patrol_core Qt6::Gui Qt6::Widgets Qt6::Concurrent Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
