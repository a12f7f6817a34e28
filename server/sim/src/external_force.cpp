#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "lastmile/sim/ship_model.hpp"
#include "model_detail.hpp"

namespace lastmile::sim {

namespace {
// centre of effort of the wind moves by this fraction of L_oa from head to stern wind
constexpr double kWindLeverShift = 0.09;

bool has_wind_areas(const WindParams& w) {
  return w.lateral_area_m2 > 0.0 || w.frontal_area_m2 > 0.0;
}

}  // namespace

Wrench wind_force(const ShipParams& params, const EnvSample& env, double psi_rad,
                  double u_ground_mps, double v_ground_mps) {
  if (!has_wind_areas(params.wind)) return {};
  // true wind velocity (towards) in the body frame, minus the ship's motion over ground
  double air_x = -u_ground_mps;
  double air_y = -v_ground_mps;
  if (env.wind_speed_mps != 0.0) {
    const double rel_from = env.wind_from_rad - psi_rad;
    air_x -= env.wind_speed_mps * std::cos(rel_from);
    air_y -= env.wind_speed_mps * std::sin(rel_from);
  }
  return detail::wind_from_air(detail::wind_constants(params.wind, env.air_density_kgpm3), air_x,
                               air_y);
}

namespace detail {

WindConstants wind_constants(const WindParams& wind, double air_density_kgpm3) {
  WindConstants c;
  c.X_kgpm = 0.5 * air_density_kgpm3 * wind.cd_longitudinal * wind.frontal_area_m2;
  c.Y_kgpm = 0.5 * air_density_kgpm3 * wind.cd_transverse * wind.lateral_area_m2;
  // Blendermann (1994): D = 1 - (delta / 2) (1 - CD_l / CD_t) sin^2(2 gamma), and
  // sin^2(2 gamma) = 4 air_x^2 air_y^2 / V^4
  const double ratio = wind.cd_transverse > 0.0 ? 1.0 - wind.cd_longitudinal / wind.cd_transverse
                                                : 0.0;
  c.cross = 2.0 * wind.cross_force_factor * ratio;
  c.centroid_m = wind.lateral_centroid_m;
  c.lever_shift_m = kWindLeverShift * wind.length_overall_m;
  return c;
}

namespace {

// cosine and sine of the last angle seen on this thread for one use (exact inputs, so a hit
// returns the very same values; the current and wind directions seldom change between steps)
struct TrigMemo {
  double angle_rad = 0.0;
  double cos = 1.0;
  double sin = 0.0;
  const TrigMemo& at(double angle) {
    if (angle_rad != angle) *this = {angle, std::cos(angle), std::sin(angle)};
    return *this;
  }
};

// What a step environment keeps from its sample: the ship's parameters (object and revision),
// the depth, the densities, the wind's direction and whether it blows. The wind's speed enters
// at each stage, so gusts do not change it; the current is set on every call (set_current()).
struct StepEnvironmentKey {
  const ShipParams* params = nullptr;
  std::uint64_t revision = 0;
  bool wind_blows = false;
  double wind_from_rad = 0.0;
  double depth_m = 0.0;
  double water_density_kgpm3 = 0.0;
  double air_density_kgpm3 = 0.0;
  bool operator==(const StepEnvironmentKey&) const = default;
};

StepEnvironmentKey step_environment_key(const ShipParams& params, const EnvSample& env) {
  return {&params,       params.derived.revision,   env.wind_speed_mps != 0.0,
          env.wind_from_rad, env.depth_m,          env.water_density_kgpm3,
          env.air_density_kgpm3};
}

// the part of a step environment that its key determines
StepEnvironment compute_step_environment(const ShipParams& params, const EnvSample& env,
                                         const StepEnvironmentKey& key) {
  thread_local TrigMemo wind_memo;
  StepEnvironment e;
  e.forces = force_constants(params, shallow_water_factors(params, env.depth_m),
                             env.water_density_kgpm3);
  e.wind = has_wind_areas(params.wind);
  if (e.wind) e.wind_constants = wind_constants(params.wind, env.air_density_kgpm3);
  if (e.wind && key.wind_blows) {
    const TrigMemo& from = wind_memo.at(env.wind_from_rad);
    e.wind_cos_from = from.cos;
    e.wind_sin_from = from.sin;
  }
  e.thrusters = params.bow_thruster.present || params.stern_thruster.present;
  return e;
}

// the current over ground of `env` into `e`
void set_current(StepEnvironment& e, const EnvSample& env) {
  thread_local TrigMemo current_memo;
  e.current_north_mps = 0.0;
  e.current_east_mps = 0.0;
  if (env.current_speed_mps != 0.0) {
    const TrigMemo& set = current_memo.at(env.current_set_rad);
    e.current_north_mps = env.current_speed_mps * set.cos;
    e.current_east_mps = env.current_speed_mps * set.sin;
  }
}

// A step environment computed on this thread, with the inputs it came from.
struct StepEnvironmentMemo {
  StepEnvironmentKey key;
  StepEnvironment env;
};

// memo slots per thread, chosen by the parameters' revision and the depth: the vessels of one
// ship model in different depths (a port's traffic) keep their own slots
constexpr std::size_t kStepEnvironmentMemoBits = 6;

std::size_t memo_slot(const StepEnvironmentKey& key) {
  std::uint64_t depth_bits = 0;
  static_assert(sizeof depth_bits == sizeof key.depth_m);
  std::memcpy(&depth_bits, &key.depth_m, sizeof depth_bits);
  const std::uint64_t mixed =
      (key.revision * 0x9E3779B97F4A7C15ULL) ^ (depth_bits * 0xC2B2AE3D27D4EB4FULL);
  return static_cast<std::size_t>(mixed >> (64 - kStepEnvironmentMemoBits));
}

// `m` computed afresh for `key` (out of line: the hit path then saves no registers)
[[gnu::noinline, gnu::cold]] void refill(StepEnvironmentMemo& m, const ShipParams& params,
                                         const EnvSample& env, const StepEnvironmentKey& key) {
  m.key = key;
  // parameters never finalised (revision 0) are never found again
  if (key.revision == 0) m.key.params = nullptr;
  m.env = compute_step_environment(params, env, key);
}

}  // namespace

const StepEnvironment& step_environment(const ShipParams& params, const EnvSample& env) {
  // a ship's depth, densities and wind direction seldom change between steps: a hit returns
  // the very same values
  thread_local std::array<StepEnvironmentMemo, std::size_t{1} << kStepEnvironmentMemoBits> memos;
  const StepEnvironmentKey key = step_environment_key(params, env);
  StepEnvironmentMemo& m = memos[memo_slot(key)];
  if (!(m.key == key)) [[unlikely]] refill(m, params, env, key);
  set_current(m.env, env);
  return m.env;
}

}  // namespace detail

Wrench thruster_force(const ShipParams& params, double u_mps, double bow_thrust_ratio,
                      double stern_thrust_ratio) {
  Wrench total;
  const auto add = [&](const TunnelThrusterParams& t, double ratio) {
    if (!t.present || ratio == 0.0) return;
    // effect lost with forward speed: half at half_effect_speed
    const double s = u_mps / t.half_effect_speed_mps;
    const double thrust = ratio * t.max_thrust_N / (1.0 + s * s);
    total.Y_N += thrust;
    total.N_Nm += thrust * t.x_m;
  };
  add(params.bow_thruster, bow_thrust_ratio);
  add(params.stern_thruster, stern_thrust_ratio);
  return total;
}

Wrench point_forces_wrench(const ShipControls& controls) {
  Wrench total;
  const std::size_t count =
      controls.point_force_count < kMaxPointForces ? controls.point_force_count : kMaxPointForces;
  for (std::size_t i = 0; i < count; ++i) {
    const PointForce& f = controls.point_forces[i];
    total.X_N += f.fx_N;
    total.Y_N += f.fy_N;
    total.N_Nm += f.x_m * f.fy_N - f.y_m * f.fx_N;
  }
  return total;
}

namespace detail {

AnchorPull anchor_pull(const ShipParams& params, const ShipState& state, double depth_m,
                       double cos_psi, double sin_psi) {
  const AnchorParams& a = params.anchor;
  if (!a.present || !state.anchor_deployed || !std::isfinite(depth_m)) return {};
  const double c = cos_psi;
  const double s = sin_psi;
  // hawse position in N, and the horizontal vector from it to the anchor
  const double hawse_n = state.north_m + c * a.x_m - s * a.y_m;
  const double hawse_e = state.east_m + s * a.x_m + c * a.y_m;
  const double dn = state.anchor_north_m - hawse_n;
  const double de = state.anchor_east_m - hawse_e;
  const double distance = std::sqrt(dn * dn + de * de);
  const double reach2 = a.chain_scope_m * a.chain_scope_m - depth_m * depth_m;
  const double slack_reach = reach2 > 0.0 ? std::sqrt(reach2) : 0.0;
  if (distance <= slack_reach || distance <= 0.0) return {};
  const double tension = a.chain_stiffness_Npm * (distance - slack_reach);
  const double fn = tension * dn / distance;
  const double fe = tension * de / distance;
  AnchorPull pull;
  // into the body frame
  const double fx = c * fn + s * fe;
  const double fy = -s * fn + c * fe;
  pull.wrench = {fx, fy, a.x_m * fy - a.y_m * fx};
  // beyond the holding force the anchor drags towards the hawse and relaxes the excess
  if (tension > a.holding_force_N) {
    const double speed =
        (tension - a.holding_force_N) / (a.chain_stiffness_Npm * a.drag_relaxation_s);
    pull.drag_north_mps = -speed * dn / distance;
    pull.drag_east_mps = -speed * de / distance;
  }
  return pull;
}

}  // namespace detail

Wrench anchor_force(const ShipParams& params, const ShipState& state, double depth_m) {
  return detail::anchor_pull(params, state, depth_m, std::cos(state.psi_rad),
                             std::sin(state.psi_rad))
      .wrench;
}

}  // namespace lastmile::sim
