refinery_add_test(base_test LABELS sanitize SOURCES rng_test.cpp deadline_test.cpp config_reader_test.cpp
  run_config_test.cpp)
