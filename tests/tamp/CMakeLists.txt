# The TAMP problems of examples/tamp/ through `refinery run`: many objects with the robot
# driving, a swap through a stash, the Sussman anomaly with names as written, and the
# explanation of a goal no plan can reach, a tower on a block that stands in no region. Each solved run is re-validated in FCL.
refinery_add_test(tamp_cli_test SOURCES cli_tamp_test.cpp)
