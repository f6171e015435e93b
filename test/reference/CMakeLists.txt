# Self-tests of the independent reference (test oracle) used by the core and property tests.
scara_add_gtest(reference_test SOURCES reference_test.cpp)
scara_add_gtest(reference_polygon_test SOURCES reference_polygon_test.cpp)
