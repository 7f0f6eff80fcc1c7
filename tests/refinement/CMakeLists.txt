refinery_add_test(refiner_test SOURCES refiner_test.cpp)
