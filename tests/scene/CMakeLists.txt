refinery_add_test(scene_test LABELS sanitize SOURCES scene_test.cpp scene_errors_test.cpp scene_robot_test.cpp)
