# Figures: renders cspace/workspace/motion SVGs and index.html for several scenarios
# and checks them with an XML parser of its own.
scara_add_gtest(viz_plot_test SOURCES plot_test.cpp xml_check.cpp LIBS scara_planner_tools)
