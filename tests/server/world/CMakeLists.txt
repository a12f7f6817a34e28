lastmile_add_test(lastmile_world_tests
  SOURCES geometry_properties_test.cpp geometry_index_test.cpp port_salerno_test.cpp
          port_query_speed_test.cpp port_loader_test.cpp
          traffic_controller_test.cpp tug_test.cpp contact_test.cpp rules_test.cpp
          objective_test.cpp weather_test.cpp world_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/allocation_count.cpp
  DEPS lastmile_world lastmile_shipfile nlohmann_json::nlohmann_json
  LABELS world)
