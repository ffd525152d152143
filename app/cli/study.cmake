# `patrol study`: the patrol-count study.
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/StudyCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/StudyCommand.h
)
