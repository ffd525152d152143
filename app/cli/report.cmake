# `patrol report`: the studio's report from a project file.
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ReportCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/ReportCommand.h
)
