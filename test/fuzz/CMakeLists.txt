# libFuzzer targets. Built only with -DSCARA_PLANNER_FUZZ=ON and clang; run them with
# scripts/run_fuzz.sh. Both are instrumented with ASan + UBSan; the scenario reader's sources
# are compiled here (not taken from scara_planner_tools) so that they carry coverage too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SCARA_PLANNER_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++), "
                      "got ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(yaml-cpp REQUIRED)

set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

add_executable(fuzz_scenario_reader fuzz_scenario_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/scenario.cpp
  ${PROJECT_SOURCE_DIR}/src/scenario_runner.cpp)
target_include_directories(fuzz_scenario_reader PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_scenario_reader PRIVATE scara_planner::core yaml-cpp)

add_executable(fuzz_planner fuzz_planner.cpp)
target_include_directories(fuzz_planner PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(fuzz_planner PRIVATE scara_planner::core)
# fuzz_planner audits paths with the independent reference (test/reference/reference.hpp). If
# that header does not compile with this clang, fall back to the core's own certified checks
# and say so loudly (re-checked at every configure).
include(CheckCXXSourceCompiles)
unset(SCARA_FUZZ_REFERENCE_COMPILES CACHE)
set(CMAKE_REQUIRED_INCLUDES ${PROJECT_SOURCE_DIR}/test)
set(CMAKE_REQUIRED_FLAGS -std=c++17)
check_cxx_source_compiles("#include \"reference/reference.hpp\"\nint main() { return 0; }"
                          SCARA_FUZZ_REFERENCE_COMPILES)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_FLAGS)
if(SCARA_FUZZ_REFERENCE_COMPILES)
  target_compile_definitions(fuzz_planner PRIVATE SCARA_FUZZ_WITH_REFERENCE=1)
else()
  message(WARNING "test/reference/reference.hpp does not compile with ${CMAKE_CXX_COMPILER}: "
                  "fuzz_planner checks paths with the core's own motionFree only")
  target_compile_definitions(fuzz_planner PRIVATE SCARA_FUZZ_WITH_REFERENCE=0)
endif()

foreach(t fuzz_scenario_reader fuzz_planner)
  # -UNDEBUG: core asserts stay on; a violated precondition is a finding.
  target_compile_options(${t} PRIVATE ${_fuzz_flags} -UNDEBUG)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
