# core/synth: the synthetic city generator for classes (teaching mode).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SyntheticCity.cpp ${CMAKE_CURRENT_LIST_DIR}/SyntheticCity.h
  ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityConfig.cpp ${CMAKE_CURRENT_LIST_DIR}/SyntheticCityConfig.h
)
