# `patrol synth`: the synthetic city generator, for teaching mode.
target_sources(patrol_app PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SynthCommand.cpp ${CMAKE_CURRENT_LIST_DIR}/SynthCommand.h
)
