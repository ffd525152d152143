# core/sweep: multi-run experiments (spec, manifest, run folders, merge, Slurm scripts).
target_sources(patrol_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SweepEntry.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepEntry.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepSpec.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepSpec.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepRunStatus.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepFolder.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepFolder.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepRunner.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepRunner.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepMerge.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepMerge.h
  ${CMAKE_CURRENT_LIST_DIR}/SweepCurves.cpp ${CMAKE_CURRENT_LIST_DIR}/SweepCurves.h
  ${CMAKE_CURRENT_LIST_DIR}/SlurmScripts.cpp ${CMAKE_CURRENT_LIST_DIR}/SlurmScripts.h
)
