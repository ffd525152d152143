# core/eval: comparison tables and the patrol-count study (issue 6, evaluation and comparison).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.cpp ${CMAKE_CURRENT_LIST_DIR}/ComparisonTable.h
  ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.cpp ${CMAKE_CURRENT_LIST_DIR}/PatrolCountStudy.h
)
# core/eval: the route replay and its GIS export (issue 6, route replay).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/EpisodeReplay.cpp ${CMAKE_CURRENT_LIST_DIR}/EpisodeReplay.h
  ${CMAKE_CURRENT_LIST_DIR}/RouteExport.cpp ${CMAKE_CURRENT_LIST_DIR}/RouteExport.h
)
