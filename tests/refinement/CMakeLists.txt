refinery_add_test(refiner_test LABELS sanitize SOURCES refiner_test.cpp)
