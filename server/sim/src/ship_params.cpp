#include "lastmile/sim/ship_params.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "lastmile/core/assert.hpp"

namespace lastmile::sim {

void finalise_ship_params(ShipParams& params) {
  LASTMILE_DEMAND(params.length_pp_m > 0.0 && params.draft_m > 0.0 && params.beam_m > 0.0,
                  "ship dimensions must be positive");
  LASTMILE_DEMAND(params.displacement_m3 > 0.0 && params.design_water_density_kgpm3 > 0.0,
                  "displacement and density must be positive");
  LASTMILE_DEMAND(params.propeller.diameter_m > 0.0, "propeller diameter must be positive");
  LASTMILE_DEMAND(params.propeller.shaft_time_constant_s > 0.0,
                  "shaft time constant must be positive");
  const double L = params.length_pp_m;
  const double d = params.draft_m;
  const double rho = params.design_water_density_kgpm3;
  DerivedShipConstants& c = params.derived;
  // masses, non-dimensional by 0.5 rho L^2 d and 0.5 rho L^4 d (MMG standard)
  const double mass_scale = 0.5 * rho * L * L * d;
  c.mass_kg = rho * params.displacement_m3;
  c.m_plus_m_x_kg = c.mass_kg + params.m_x_dash * mass_scale;
  c.m_plus_m_y_kg = c.mass_kg + params.m_y_dash * mass_scale;
  c.inv_m_plus_m_x_kg = 1.0 / c.m_plus_m_x_kg;
  const double k_zz = params.yaw_radius_of_gyration_m;
  c.izz_total_kgm2 = c.mass_kg * (k_zz * k_zz + params.x_G_m * params.x_G_m) +
                     params.J_z_dash * mass_scale * L * L;
  c.m_x_G_kgm = c.mass_kg * params.x_G_m;
  const double det = c.m_plus_m_y_kg * c.izz_total_kgm2 - c.m_x_G_kgm * c.m_x_G_kgm;
  LASTMILE_DEMAND(det > 0.0, "sway-yaw mass matrix must be positive definite");
  c.inv_sway_yaw_det = 1.0 / det;
  c.half_L_d_m2 = 0.5 * L * d;
  const double D = params.propeller.diameter_m;
  c.propeller_D2_m2 = D * D;
  c.wash_factor_m2 = 8.0 / (std::numbers::pi * D * D);
  c.x_P_m = params.propeller.x_P_dash * L;
  c.rudder_half_area_f_alpha_m2 = 0.5 * params.rudder.area_m2 * params.rudder.f_alpha;
  c.x_R_plus_a_H_x_H_m = (params.rudder.x_R_dash + params.rudder.a_H * params.rudder.x_H_dash) * L;
  c.shallow_k = 2.0 * d / L;
  c.shallow_cbb_over_l = params.block_coefficient * params.beam_m / L;
  LASTMILE_DEMAND(seakeeping_params_error(params.seakeeping).empty(),
                  "seakeeping parameters must be valid");
  c.calm_excitation = SeakeepingExcitation{};
  c.calm_excitation.heave = heave_oscillator(params.seakeeping);
  c.calm_excitation.pitch = pitch_oscillator(params.seakeeping);
  c.calm_excitation.roll = roll_oscillator(params.seakeeping);
  static std::atomic<std::uint64_t> next_revision{1};
  c.revision = next_revision.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace lastmile::sim
