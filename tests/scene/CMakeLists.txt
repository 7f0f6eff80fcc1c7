refinery_add_test(scene_test SOURCES scene_test.cpp scene_errors_test.cpp scene_robot_test.cpp)
