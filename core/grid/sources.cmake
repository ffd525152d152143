# core/grid: city -> cell graph (grid-rules.md).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/BackgroundLayer.cpp ${CMAKE_CURRENT_LIST_DIR}/BackgroundLayer.h
  ${CMAKE_CURRENT_LIST_DIR}/BackgroundSource.cpp ${CMAKE_CURRENT_LIST_DIR}/BackgroundSource.h
  ${CMAKE_CURRENT_LIST_DIR}/ExactGeometry.cpp ${CMAKE_CURRENT_LIST_DIR}/ExactGeometry.h
  ${CMAKE_CURRENT_LIST_DIR}/GdalSupport.cpp ${CMAKE_CURRENT_LIST_DIR}/GdalSupport.h
  ${CMAKE_CURRENT_LIST_DIR}/GeoData.h
  ${CMAKE_CURRENT_LIST_DIR}/GridExport.cpp ${CMAKE_CURRENT_LIST_DIR}/GridExport.h
  ${CMAKE_CURRENT_LIST_DIR}/GridBuilder.cpp ${CMAKE_CURRENT_LIST_DIR}/GridBuilder.h
  ${CMAKE_CURRENT_LIST_DIR}/GridBuildResult.h
  ${CMAKE_CURRENT_LIST_DIR}/GridRequest.cpp ${CMAKE_CURRENT_LIST_DIR}/GridRequest.h
  ${CMAKE_CURRENT_LIST_DIR}/RoadTypes.cpp ${CMAKE_CURRENT_LIST_DIR}/RoadTypes.h
  ${CMAKE_CURRENT_LIST_DIR}/PointTransformer.cpp ${CMAKE_CURRENT_LIST_DIR}/PointTransformer.h
  ${CMAKE_CURRENT_LIST_DIR}/ReferenceCellImport.cpp ${CMAKE_CURRENT_LIST_DIR}/ReferenceCellImport.h
  ${CMAKE_CURRENT_LIST_DIR}/GridStatistics.cpp ${CMAKE_CURRENT_LIST_DIR}/GridStatistics.h
  ${CMAKE_CURRENT_LIST_DIR}/ZoneCatalog.cpp ${CMAKE_CURRENT_LIST_DIR}/ZoneCatalog.h
  ${CMAKE_CURRENT_LIST_DIR}/UnreadableFileError.h
  ${CMAKE_CURRENT_LIST_DIR}/VectorLayerInfo.cpp ${CMAKE_CURRENT_LIST_DIR}/VectorLayerInfo.h
  ${CMAKE_CURRENT_LIST_DIR}/CrimeFilter.cpp ${CMAKE_CURRENT_LIST_DIR}/CrimeFilter.h
  ${CMAKE_CURRENT_LIST_DIR}/CrsCatalog.cpp ${CMAKE_CURRENT_LIST_DIR}/CrsCatalog.h
)
target_include_directories(patrol_core PUBLIC ${CMAKE_CURRENT_LIST_DIR})
