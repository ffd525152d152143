# One Qt Test class per file; each is its own executable registered with CTest.
# Test data: TestPaths.h (committed fixtures in tests/data, the sample fetched by scripts/setup.sh).
# The tests' own code is light (the work happens in the -O3 libraries): -O1 compiles it faster.
set(PATROL_TEST_OPTIONS -O1)
# Where the tests find their data, read at run time (TestPaths.h): compiled-in paths would differ
# from clone to clone and defeat the compiler cache.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/bin/test-paths.txt CONTENT
"test_data=${CMAKE_CURRENT_SOURCE_DIR}/data
sample_data=${PROJECT_SOURCE_DIR}/data/samples
resources=${PROJECT_SOURCE_DIR}/resources
source_dir=${PROJECT_SOURCE_DIR}
binary_dir=${CMAKE_BINARY_DIR}/bin
build_dir=${CMAKE_BINARY_DIR}
")

# The studio's tests all parse Qt Test and Qt Widgets: one precompiled header, built once with the
# same definitions and libraries as those tests and reused by each of them.
add_library(patrol_test_pch OBJECT PrecompiledHeader.cpp)
target_link_libraries(patrol_test_pch PRIVATE patrol_options Qt6::Test patrol_app)
target_compile_options(patrol_test_pch PRIVATE ${PATROL_TEST_OPTIONS})
target_precompile_headers(patrol_test_pch PRIVATE <QtTest/QtTest> <QtWidgets/QtWidgets>)
patrol_ccache_pch(patrol_test_pch)

# The tests of the core library alone parse Qt Test and Qt Core: a header of their own (a header
# is only valid for units with the same definitions, so the studio's cannot serve them).
add_library(patrol_test_core_pch OBJECT PrecompiledHeader.cpp)
target_link_libraries(patrol_test_core_pch PRIVATE patrol_options Qt6::Test patrol_core)
target_compile_options(patrol_test_core_pch PRIVATE ${PATROL_TEST_OPTIONS})
target_precompile_headers(patrol_test_core_pch PRIVATE <QtTest/QtTest>)
patrol_ccache_pch(patrol_test_core_pch)

# A sanitiser build runs the suite several times slower: the tests' own time limits scale with it.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(PATROL_TEST_TIMEOUT_SCALE 4)
else()
  set(PATROL_TEST_TIMEOUT_SCALE 1)
endif()
# patrol_test_timeout(SECONDS TEST...): the time limit of a release build, scaled as above.
function(patrol_test_timeout seconds)
  math(EXPR scaled "${seconds} * ${PATROL_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${ARGN} PROPERTIES TIMEOUT ${scaled})
endfunction()

function(patrol_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE patrol_options Qt6::Test ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${PATROL_TEST_OPTIONS})
  # The tests of the networks see libtorch's definitions: neither header is valid for them.
  set(pch "")
  if("patrol_app" IN_LIST ARG_LIBS)
    set(pch patrol_test_pch)
  elseif("patrol_core" IN_LIST ARG_LIBS AND NOT "${ARG_LIBS}" MATCHES "torch")
    set(pch patrol_test_core_pch)
  endif()
  if(pch)
    target_precompile_headers(${name} REUSE_FROM ${pch})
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
patrol_add_test(TestOutputSet LIBS patrol_core)
patrol_add_test(TestPartialFolder LIBS patrol_core)

# Each area registers its own tests.
include(grid.cmake OPTIONAL)
include(env.cmake OPTIONAL)
include(learn.cmake OPTIONAL)
include(synth.cmake OPTIONAL)
include(eval.cmake OPTIONAL)
include(audit.cmake OPTIONAL)
include(widgets.cmake OPTIONAL)
include(app.cmake OPTIONAL)
include(plan.cmake OPTIONAL)
include(sweep.cmake OPTIONAL)
