# One Qt Test class per file; each is its own executable registered with CTest.
# Test data: PATROL_TEST_DATA (committed fixtures) and PATROL_SAMPLE_DATA (fetched by scripts/setup.sh).
# The tests' own code is light (the work happens in the -O3 libraries): -O1 compiles it faster.
set(PATROL_TEST_OPTIONS -O1)
set(PATROL_TEST_DEFINITIONS
  PATROL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PATROL_SAMPLE_DATA="${PROJECT_SOURCE_DIR}/data/samples"
  PATROL_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  PATROL_BINARY_DIR="${CMAKE_BINARY_DIR}/bin"
  PATROL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PATROL_BUILD_DIR="${CMAKE_BINARY_DIR}")

# The studio's tests all parse Qt Test and Qt Widgets: one precompiled header, built once with the
# same definitions and libraries as those tests and reused by each of them.
add_library(patrol_test_pch OBJECT PrecompiledHeader.cpp)
target_link_libraries(patrol_test_pch PRIVATE patrol_options Qt6::Test patrol_app)
target_compile_definitions(patrol_test_pch PRIVATE ${PATROL_TEST_DEFINITIONS})
target_compile_options(patrol_test_pch PRIVATE ${PATROL_TEST_OPTIONS})
target_precompile_headers(patrol_test_pch PRIVATE <QtTest/QtTest> <QtWidgets/QtWidgets>)
patrol_ccache_pch(patrol_test_pch)

function(patrol_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE patrol_options Qt6::Test ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${PATROL_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${PATROL_TEST_OPTIONS})
  if("patrol_app" IN_LIST ARG_LIBS)
    target_precompile_headers(${name} REUSE_FROM patrol_test_pch)
    patrol_ccache_pch(${name})
    # The moc unit of a test is all but empty: loading the header would be its whole cost.
    set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
                                TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

patrol_add_test(TestCellTable LIBS patrol_core)
patrol_add_test(TestFullDiskCli LIBS patrol_core)

# Each area registers its own tests.
include(grid.cmake OPTIONAL)
include(env.cmake OPTIONAL)
include(learn.cmake OPTIONAL)
include(synth.cmake OPTIONAL)
include(eval.cmake OPTIONAL)
include(widgets.cmake OPTIONAL)
include(app.cmake OPTIONAL)
