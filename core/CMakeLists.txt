# patrol_core: GDAL, Torch, Eigen and Qt Core only; never Gui or Widgets.
add_library(patrol_core SHARED
  CellTable.cpp CellTable.h
  Feedback.cpp Feedback.h
  GridCell.h
  PatrolError.h
)
target_include_directories(patrol_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(patrol_core
  PUBLIC patrol_options Qt6::Core Eigen3::Eigen
  PRIVATE GDAL::GDAL
  PUBLIC ${TORCH_LIBRARIES})
