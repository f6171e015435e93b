# Test suites. Each subdirectory owns one tier; see doc/testing.md.
find_package(GTest REQUIRED)
include(GoogleTest)

# scara_add_gtest(<name> SOURCES ... [LIBS ...]): one gtest executable, its cases registered
# with ctest individually.
function(scara_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE scara_planner::core GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_options(${name} PRIVATE ${SCARA_PLANNER_WARNINGS})
  target_compile_definitions(${name} PRIVATE SCARA_PLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SCARA_PLANNER_SCENARIO_DIR="${SCARA_PLANNER_SCENARIO_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

# Public scenarios live beside the repository (../shared/scenarios) on development machines;
# a copy under test/scenarios keeps the tests self-contained.
set(SCARA_PLANNER_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/test/scenarios CACHE PATH "Scenario files used by tests")

foreach(dir reference core firmware cmake_import cli property viz docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
