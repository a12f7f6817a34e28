#include "lastmile/sim/ship_model.hpp"

#include <cmath>

#include "model_detail.hpp"

namespace lastmile::sim {

StateDot derivatives(const ShipParams& params, const ShipState& state,
                     const ShipControls& controls, const EnvSample& env) {
  const detail::StepEnvironment& step_env = detail::step_environment(params, env);
  return detail::derivatives_with_heading(
      params, state, controls, env, step_env, true, nullptr, std::cos(state.psi_rad),
      std::sin(state.psi_rad), detail::rudder_angle(params, step_env.forces, state.delta_rad));
}

}  // namespace lastmile::sim
