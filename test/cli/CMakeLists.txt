# The scara_plan program as a user runs it: exit codes, JSON fields, and error messages that name
# the key and the line.
scara_add_gtest(cli_test SOURCES cli_test.cpp LIBS scara_planner_tools)
target_compile_definitions(cli_test PRIVATE SCARA_PLAN_EXE="$<TARGET_FILE:scara_plan>")
add_dependencies(cli_test scara_plan)

# The third axis through the CLI: Z fields, the tool-height rule, finite-difference limit checks,
# the side view and bad third-axis keys (needs only yaml-cpp and the program, not the tools library).
scara_add_gtest(third_axis_cli_test SOURCES third_axis_cli_test.cpp LIBS yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(third_axis_cli_test PRIVATE SCARA_PLAN_EXE="$<TARGET_FILE:scara_plan>")
add_dependencies(third_axis_cli_test scara_plan)
