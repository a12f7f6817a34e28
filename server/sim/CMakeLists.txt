# lastmile_sim: pure ship dynamics (MMG manoeuvring model, integrators; heave, pitch and roll
# and wave spectra from the seakeeping files once they exist). Depends on lastmile_core only.
set(_sim_sources src/ship_params.cpp src/hull_force.cpp src/propulsion_force.cpp
    src/external_force.cpp src/ship_model.cpp src/integrators.cpp src/propulsion.cpp)
set(_sim_headers include/lastmile/sim/ship_params.hpp include/lastmile/sim/ship_state.hpp
    include/lastmile/sim/ship_model.hpp include/lastmile/sim/integrators.hpp
    include/lastmile/sim/propulsion.hpp)
# files of the seakeeping work, listed only when present
foreach(_file IN ITEMS src/seakeeping.cpp src/waves.cpp)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_file}")
    list(APPEND _sim_sources ${_file})
  endif()
endforeach()
foreach(_file IN ITEMS include/lastmile/sim/seakeeping.hpp include/lastmile/sim/waves.hpp)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_file}")
    list(APPEND _sim_headers ${_file})
  endif()
endforeach()
lastmile_add_library(lastmile_sim
  SOURCES ${_sim_sources}
  HEADERS ${_sim_headers}
  DEPS lastmile_core Eigen3::Eigen)
# sqrt, exp and asin need not set errno in the model (it is never read): sqrt becomes one
# instruction. Values are unchanged and the code stays portable. No multiply-add is ever fused
# (GCC fuses them in C++ wherever the target has FMA): step()'s AVX2 clone and the baseline then
# do the same roundings, and give the same bits (integrators.cpp).
target_compile_options(lastmile_sim PRIVATE -fno-math-errno -ffp-contract=off)
# step_four()'s four lanes (lanes.hpp) pass by value between kernels that are all inlined into
# one function; GCC's note that passing 32-byte vectors changed ABI in GCC 4.6 concerns calls
# between separately compiled code, which these never are (and GCC, not the pragma, decides it).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(lastmile_sim PRIVATE -Wno-psabi)
endif()
