# The benchmark: this planner against Boost.Graph astar_search, OMPL (RRTConnect, RRT*) and a
# flood-fill lower bound, on the same problems, in one program. See bench/README.md.
find_package(Boost 1.74 REQUIRED)          # Boost.Graph's astar_search is header-only
find_package(ompl REQUIRED)
if(NOT TARGET scara_planner_tools)
  message(FATAL_ERROR "the benchmark reads scenario files: configure with SCARA_PLANNER_BUILD_TOOLS=ON")
endif()

add_executable(scara_bench
  bench_main.cpp
  bench_problems.cpp
  bench_grid_peers.cpp
  bench_ompl.cpp)
target_include_directories(scara_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OMPL_INCLUDE_DIRS})
target_link_libraries(scara_bench PRIVATE scara_planner_tools Boost::boost ${OMPL_LIBRARIES})
target_compile_options(scara_bench PRIVATE -Wall -Wextra)
target_compile_definitions(scara_bench PRIVATE
  SCARA_BENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/test/scenarios"
  SCARA_BENCH_EXTRA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

# The searches alone at every step (no Boost or OMPL needed): bench/README.md.
add_executable(search_steps search_steps.cpp)
target_link_libraries(search_steps PRIVATE scara_planner_tools)
target_compile_options(search_steps PRIVATE -Wall -Wextra)

# configure / setObstacles / plan of one problem, timed separately (bench/README.md).
add_executable(plan_phases plan_phases.cpp)
target_link_libraries(plan_phases PRIVATE scara_planner_tools)
target_compile_options(plan_phases PRIVATE -Wall -Wextra)

# One hash of the C-spaces of many seeded random maps, to compare two builds (bench/README.md).
add_executable(cspace_hash cspace_hash.cpp)
target_link_libraries(cspace_hash PRIVATE scara_planner_tools)
target_compile_options(cspace_hash PRIVATE -Wall -Wextra)

# Hashes of the trajectory layer's results and of motionFree's answers, to compare two builds
# bit for bit (bench/README.md).
add_executable(trajectory_hash trajectory_hash.cpp)
target_link_libraries(trajectory_hash PRIVATE scara_planner_tools)
target_compile_options(trajectory_hash PRIVATE -Wall -Wextra)

# The workcell benchmark: boxes and a fence, exact polygon C-space against the per-cell test,
# a circle cover and OMPL RRTConnect (bench/README.md).
add_executable(bench_workcell bench_workcell.cpp)
target_include_directories(bench_workcell PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bench_workcell PRIVATE scara_planner::core ${OMPL_LIBRARIES})
target_compile_options(bench_workcell PRIVATE -Wall -Wextra)
# The node's whole plan with 10 000 small circles, phase by phase (bench/README.md).
add_executable(many_obstacles many_obstacles.cpp)
target_link_libraries(many_obstacles PRIVATE scara_planner_tools)
target_compile_options(many_obstacles PRIVATE -Wall -Wextra)

# The third axis against Jump (core only).
add_executable(bench_third_axis bench_third_axis.cpp)
target_link_libraries(bench_third_axis PRIVATE scara_planner::core)
target_compile_options(bench_third_axis PRIVATE -Wall -Wextra)
