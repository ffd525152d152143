# Stages the bundled Mesa sample under DEST (build/<preset>/share/patrolstudio/samples/mesa), the
# layout an installed studio has: the project with its zone, the streets, crimes and schools fetched by
# scripts/setup.sh, and the reference cells the benchmarks run on. The project's data paths, which
# point from resources/ into data/samples/ in the source tree, become paths beside it.
# Usage: cmake -DSOURCE_DIR=... -DDEST=... -P StageSample.cmake
file(MAKE_DIRECTORY "${DEST}")
file(READ "${SOURCE_DIR}/resources/samples/mesa/mesa.patrolproj" project)
string(REPLACE "../../../data/samples/mesa/" "" project "${project}")
set(target "${DEST}/mesa.patrolproj")
set(old "")
if(EXISTS "${target}")
  file(READ "${target}" old)
endif()
if(NOT old STREQUAL project)
  file(WRITE "${target}" "${project}")
endif()
file(COPY_FILE "${SOURCE_DIR}/resources/samples/mesa/zone.geojson" "${DEST}/zone.geojson" ONLY_IF_DIFFERENT)
file(COPY_FILE "${SOURCE_DIR}/tests/data/mesa-reference/cells.jsonl" "${DEST}/mesa-cells.jsonl" ONLY_IF_DIFFERENT)
foreach(name streets.shp streets.shx streets.dbf streets.prj crimes.shp crimes.shx crimes.dbf crimes.prj
             schools.shp schools.shx schools.dbf schools.prj copyright)
  if(EXISTS "${SOURCE_DIR}/data/samples/mesa/${name}")
    file(COPY_FILE "${SOURCE_DIR}/data/samples/mesa/${name}" "${DEST}/${name}" ONLY_IF_DIFFERENT)
  endif()
endforeach()
