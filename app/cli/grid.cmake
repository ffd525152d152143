# `patrol grid` and `patrol bench grid`.
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/GridBench.cpp ${CMAKE_CURRENT_LIST_DIR}/GridBench.h
  ${CMAKE_CURRENT_LIST_DIR}/GridCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/GridCommand.h
)
# The benchmark writes its synthetic city with GDAL.
target_link_libraries(patrol_app PRIVATE GDAL::GDAL)
