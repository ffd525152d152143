# `patrol synth` (issue 6, teaching mode).
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SynthCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/SynthCommand.h
)
