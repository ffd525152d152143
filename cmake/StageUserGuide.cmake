# Stages the user guide under DEST (build/<preset>/share/patrolstudio), as it is installed: the
# README and the images it shows (docs/*.png named in it), so Help › User Guide works offline.
# Usage: cmake -DSOURCE_DIR=... -DDEST=... -P StageUserGuide.cmake
file(MAKE_DIRECTORY "${DEST}/docs")
file(COPY_FILE "${SOURCE_DIR}/README.md" "${DEST}/README.md" ONLY_IF_DIFFERENT)
file(READ "${SOURCE_DIR}/README.md" readme)
string(REGEX MATCHALL "docs/[A-Za-z0-9_.-]+\\.png" images "${readme}")
list(REMOVE_DUPLICATES images)
foreach(image ${images})
  if(EXISTS "${SOURCE_DIR}/${image}")
    file(COPY_FILE "${SOURCE_DIR}/${image}" "${DEST}/${image}" ONLY_IF_DIFFERENT)
  endif()
endforeach()
