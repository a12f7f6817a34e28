lastmile_add_library(lastmile_core
  SOURCES src/assert.cpp src/frames.cpp
  HEADERS include/lastmile/core/units.hpp include/lastmile/core/angles.hpp
          include/lastmile/core/assert.hpp include/lastmile/core/frames.hpp
          include/lastmile/core/json_pointer.hpp include/lastmile/core/host_port.hpp
          include/lastmile/core/shared_slot.hpp
  DEPS Eigen3::Eigen)
