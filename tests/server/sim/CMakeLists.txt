# sim tests; the seakeeping files of the same library are listed only when present
set(_sim_test_sources manoeuvres.cpp ship_model_test.cpp integrators_test.cpp
    external_forces_test.cpp propulsion_test.cpp validation_test.cpp
    seakeeping_link_test.cpp fast_math_test.cpp step_pair_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/allocation_count.cpp)
foreach(_file IN ITEMS seakeeping_test.cpp waves_test.cpp)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_file}")
    list(APPEND _sim_test_sources ${_file})
  endif()
endforeach()
lastmile_add_test(lastmile_sim_tests
  SOURCES ${_sim_test_sources}
  DEPS lastmile_sim lastmile_shipfile
  LABELS sim)
# fast_math_test.cpp checks the model's internal approximations (server/sim/src)
target_include_directories(lastmile_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/server/sim/src)
