# patrol_core: GDAL, Torch, Eigen and Qt Core only; never Gui or Widgets.
add_library(patrol_core SHARED
  CellTable.cpp CellTable.h
  DataPaths.cpp DataPaths.h
  Feedback.cpp Feedback.h
  OutputSet.cpp OutputSet.h
  PartialFile.cpp PartialFile.h
  PartialFolder.cpp PartialFolder.h
  SafeWrite.cpp SafeWrite.h
  JsonFields.cpp JsonFields.h
  FlagValues.cpp FlagValues.h
  MachineLimits.cpp MachineLimits.h
  GridCell.h
  PatrolError.h
)
# Each area lists its own sources, so parallel work does not edit one list.
include(grid/sources.cmake OPTIONAL)
include(env/sources.cmake OPTIONAL)
include(learn/sources.cmake OPTIONAL)
include(synth/sources.cmake OPTIONAL)
include(eval/sources.cmake OPTIONAL)
include(report/sources.cmake OPTIONAL)
include(audit/sources.cmake OPTIONAL)
include(plan/sources.cmake OPTIONAL)
include(sweep/sources.cmake OPTIONAL)
patrol_unity_build(patrol_core BATCH_SIZE 8)

target_include_directories(patrol_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(patrol_core
  PUBLIC patrol_options Qt6::Core Eigen3::Eigen
  PRIVATE GDAL::GDAL ${TORCH_LIBRARIES})
# libtorch is private: no public header includes it (core/learn keeps it inside), so the CLI, the
# studio and their tests compile without its headers. Tests of the learning internals link it.
