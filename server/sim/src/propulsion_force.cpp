#include "model_detail.hpp"
#include "lastmile/sim/ship_model.hpp"

namespace lastmile::sim {

double propeller_thrust(const ShipParams& params, double u_mps, double v_mps, double r_radps,
                        double n_rps, double pitch_ratio, double rho_kgpm3) {
  const detail::PropellerInflow in = detail::propeller_inflow(params, u_mps, v_mps, r_radps);
  const detail::ForceConstants c =
      detail::force_constants(params, ShallowWaterFactors{}, rho_kgpm3);
  const detail::ThrustPolynomial shaft =
      detail::thrust_polynomial(params.propeller, n_rps, pitch_ratio);
  return detail::thrust_from_inflow(params, c, in.u_P_mps, shaft);
}

Wrench propeller_force(const ShipParams& params, double thrust_N) {
  return detail::propeller_wrench(params, thrust_N);
}

Wrench rudder_force(const ShipParams& params, double u_mps, double v_mps, double r_radps,
                    double delta_rad, double thrust_N, double rho_kgpm3) {
  const detail::PropellerInflow in = detail::propeller_inflow(params, u_mps, v_mps, r_radps);
  const detail::ForceConstants c =
      detail::force_constants(params, ShallowWaterFactors{}, rho_kgpm3);
  return detail::rudder_from_inflow(params, c, in, detail::sin_cos_rudder(delta_rad), thrust_N,
                                    in.u_P_mps * in.u_P_mps + c.wash_per_N_m2ps2 * thrust_N);
}

}  // namespace lastmile::sim
