#include "lastmile/tools/wave_forcing.hpp"

#include <cmath>

namespace lastmile::tools {

WaveForcing::WaveForcing(const sim::ShipParams& ship, const sim::WaveField& waves)
    : active_(waves.count > 0), params_(ship.seakeeping), waves_(waves) {}

void WaveForcing::prepare(sim::EnvSample& env, const sim::ShipState& state, double t_s) {
  env.time_s = t_s;
  if (!active_) {
    env.wave_excitation = nullptr;
    return;
  }
  const double speed_mps = std::sqrt(state.u_mps * state.u_mps + state.v_mps * state.v_mps);
  if (!built_ || !sim::seakeeping_excitation_is_current(excitation_, speed_mps, state.psi_rad)) {
    sim::build_seakeeping_excitation(excitation_, params_, waves_, speed_mps, state.psi_rad);
    built_ = true;
  }
  env.wave_excitation = &excitation_;
}

}  // namespace lastmile::tools
