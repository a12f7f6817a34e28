# lastmile_trials: manoeuvre analysis, IMO criteria, outputs, the command line and the
# fast-time trial driver on the ship model; executables lastmile-trials and lastmile-bench-sim.
lastmile_add_library(lastmile_trials
  SOURCES
    src/series_math.cpp src/turning_analysis.cpp src/zigzag_analysis.cpp
    src/stopping_analysis.cpp src/pull_out_analysis.cpp src/imo_criteria.cpp
    src/imo_report.cpp src/trial_output.cpp src/svg_document.cpp src/trial_plots.cpp
    src/trial_options.cpp src/trial_conditions.cpp src/wave_forcing.cpp src/trial_runner.cpp
    src/imo_suite.cpp
    src/trials_command.cpp
  HEADERS
    include/lastmile/tools/trial_sample.hpp include/lastmile/tools/turning_analysis.hpp
    include/lastmile/tools/zigzag_analysis.hpp include/lastmile/tools/stopping_analysis.hpp
    include/lastmile/tools/pull_out_analysis.hpp include/lastmile/tools/imo_criteria.hpp
    include/lastmile/tools/imo_report.hpp include/lastmile/tools/trial_output.hpp
    include/lastmile/tools/svg_document.hpp include/lastmile/tools/trial_plots.hpp
    include/lastmile/tools/trial_options.hpp include/lastmile/tools/trial_conditions.hpp
    include/lastmile/tools/wave_forcing.hpp include/lastmile/tools/trial_runner.hpp
    include/lastmile/tools/imo_suite.hpp
    include/lastmile/tools/trials_command.hpp
  DEPS lastmile_core lastmile_sim nlohmann_json::nlohmann_json
  PRIVATE_DEPS lastmile_shipfile Eigen3::Eigen)

lastmile_add_executable(lastmile-trials SOURCES src/trials_main.cpp DEPS lastmile_trials)
lastmile_add_executable(lastmile-bench-sim SOURCES src/bench_sim_main.cpp
  DEPS lastmile_trials lastmile_sim lastmile_shipfile)
target_compile_definitions(lastmile-bench-sim PRIVATE LASTMILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the trial's floor times the model's force kernels themselves, which are internal to lastmile_sim,
# compiled as lastmile_sim compiles them (its x86-64 baseline code)
target_include_directories(lastmile-bench-sim PRIVATE ${PROJECT_SOURCE_DIR}/server/sim/src)
target_compile_options(lastmile-bench-sim PRIVATE -fno-math-errno -ffp-contract=off)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario/CMakeLists.txt)
  add_subdirectory(run_scenario)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/load/CMakeLists.txt)
  add_subdirectory(load)
endif()
