#include <chrono>
#include <cmath>
#include <optional>

#include "lastmile/session/command_check.hpp"
#include "lastmile/session/command_json.hpp"
#include "lastmile/session/session.hpp"
#include "command_apply.hpp"
#include "snapshot_builder.hpp"

namespace lastmile::session {

namespace {

void set_failure(world::Failures& failures, FailureKind kind, bool active) {
  switch (kind) {
    case FailureKind::engine: failures.engine = active; break;
    case FailureKind::rudder: failures.rudder = active; break;
    case FailureKind::thruster:
      failures.bow_thruster = active;
      failures.stern_thruster = active;
      break;
    case FailureKind::blackout: failures.blackout = active; break;
  }
}

bool failure_triggered(const ScheduledFailure& failure, const world::Vessel& vessel, double time_s) {
  if (failure.at_s) return time_s >= *failure.at_s;
  if (!failure.area.empty()) return world::ring_contains(failure.area, {vessel.state.north_m, vessel.state.east_m});
  const double north_m = vessel.state.north_m - failure.place->north_m;
  const double east_m = vessel.state.east_m - failure.place->east_m;
  return std::hypot(north_m, east_m) <= failure.radius_m;
}

// the event a VHF message, horn or clearance request makes when applied (none for the others)
std::optional<SessionEvent> signal_event(const Command& command, std::int64_t tick) {
  nlohmann::json body{{"tick", tick}, {"from", command.sender.name}, {"role", to_string(command.sender.role)}};
  if (command.sender.vessel != world::kNoVessel) body["from_vessel"] = command.sender.vessel;
  SessionEvent event;
  event.tick = tick;
  if (const auto* vhf = std::get_if<VhfMessage>(&command.body)) {
    event.kind = SessionEventKind::vhf;
    body.update({{"channel", vhf->channel}, {"text", vhf->text}});
    if (!vhf->marker.empty()) body["marker"] = vhf->marker;
    if (vhf->to_vessel != world::kNoVessel) body["to_vessel"] = vhf->to_vessel;
  } else if (const auto* horn = std::get_if<HornSignal>(&command.body)) {
    event.kind = SessionEventKind::horn;
    body.update({{"vessel", horn->vessel}, {"on", horn->on}});
  } else if (const auto* request = std::get_if<ClearanceRequest>(&command.body)) {
    event.kind = SessionEventKind::clearance_request;
    body.update({{"vessel", request->vessel}, {"area", request->area}, {"text", request->text},
                 {"direction", request->direction == world::ChannelClearance::outbound ? "departure" : "entry"}});
  } else {
    return std::nullopt;
  }
  event.json = body.dump();
  return event;
}

}  // namespace

void Session::tick_once() {
  const std::int64_t tick = state_.world.tick;
  if (tick % keyframe_interval_ticks_ == 0 &&
      (recording_.keyframes.empty() || recording_.keyframes.back().tick < tick)) {
    recording_.keyframes.push_back({tick, state_});
    latest_keyframe_.store(std::make_shared<const Keyframe>(recording_.keyframes.back()));
  }
  while (!scheduled_.empty() && scheduled_.front().tick <= tick) {
    const Command command = std::move(scheduled_.front().command);
    scheduled_.pop_front();
    apply_one(command);
  }
  for (const Command& command : pending_) apply_one(command);
  pending_.clear();
  advance_schedule();
  tick_events_.clear();
  world_.step(state_.world, tick_events_);
  score_events(state_.world, tick_events_, state_.score);
  finish_tick();
}

void Session::apply_one(const Command& command) {
  if (std::holds_alternative<TimeOrder>(command.body)) {
    apply_time(command);
    return;
  }
  std::optional<Refusal> refusal = check_command(command, state_.world, setup_->ship_type_names);
  if (!refusal) {
    if (const auto* order = std::get_if<WeatherOrder>(&command.body)) {
      // check the merged weather as the world will see it
      SessionState trial;
      trial.world.weather = state_.world.weather;
      trial.world.weather.waves = {};
      WeatherOrder copy = *order;
      Command probe{command.sender, command.request_id, copy};
      detail::apply_command(probe, *setup_, trial);
      const std::string problem = world::weather_error(trial.world.weather);
      if (!problem.empty()) refusal = Refusal{RefusalReason::out_of_range, problem};
    }
  }
  if (refusal) {
    report(command, false, refusal, world::kNoVessel);
    return;
  }
  const world::VesselId added = detail::apply_command(command, *setup_, state_);
  if (added != world::kNoVessel) world_.reserve(state_.world.vessels.size());
  recording_.commands.push_back({state_.world.tick, command});
  report(command, true, std::nullopt, added);
}

void Session::apply_time(const Command& command) {
  if (auto refusal = check_command(command, state_.world, setup_->ship_type_names)) {
    report(command, false, refusal, world::kNoVessel);
    return;
  }
  const TimeOrder& order = std::get<TimeOrder>(command.body);
  switch (order.action) {
    case TimeOrder::Action::pause: paused_ = true; break;
    case TimeOrder::Action::resume: paused_ = false; break;
    case TimeOrder::Action::set_scale:
      time_scale_ = order.scale;
      as_fast_ = false;
      break;
    case TimeOrder::Action::as_fast_as_possible: as_fast_ = true; break;
    case TimeOrder::Action::stop: break;
  }
  recording_.commands.push_back({state_.world.tick, command});
  report(command, true, std::nullopt, world::kNoVessel);
  if (order.action == TimeOrder::Action::stop) {
    set_run_state(RunState::stopped);
  } else if (!over() && run_state() != RunState::ready) {
    set_run_state(paused_ ? RunState::paused : RunState::running);
  }
  publish();
}

void Session::advance_schedule() {
  world::WorldState& world = state_.world;
  const double time_s = world::sim_time_s(world);
  const auto& changes = setup_->scenario.weather_changes;
  while (state_.next_weather_change < changes.size() &&
         changes[state_.next_weather_change].at_s <= time_s) {
    world::Weather trial = world.weather;
    apply_weather_spec(changes[state_.next_weather_change].weather, setup_->scenario.seed, trial);
    if (world::weather_error(trial).empty()) world.weather = std::move(trial);
    ++state_.next_weather_change;
  }
  for (std::size_t i = 0; i < setup_->failures.size(); ++i) {
    const ScheduledFailure& failure = setup_->failures[i];
    FailureProgress& progress = state_.failures[i];
    world::Vessel* vessel = world::find_vessel(world, failure.vessel);
    if (vessel == nullptr || progress.ended) continue;
    if (!progress.started && failure_triggered(failure, *vessel, time_s)) {
      progress.started = true;
      set_failure(vessel->failures, failure.kind, true);
      if (failure.duration_s) progress.end_tick = world.tick + std::llround(*failure.duration_s / world.dt_s);
    } else if (progress.started && progress.end_tick >= 0 && world.tick >= progress.end_tick) {
      progress.ended = true;
      set_failure(vessel->failures, failure.kind, false);
    }
  }
}

void Session::finish_tick() {
  flush_overflow();
  for (const world::Event& event : tick_events_) {
    SessionEvent out;
    out.tick = event.tick;
    out.kind = SessionEventKind::world;
    out.world = event;
    emit(std::move(out));
  }
  const bool time_up = world::sim_time_s(state_.world) >= setup_->scenario.time_limit_s;
  const bool done = config_.finish_on_objectives && state_.score.mission_time_s.has_value();
  if (time_up || done) set_run_state(RunState::finished);
  publish();
}

void Session::publish() {
  auto snapshot = std::make_shared<Snapshot>();
  build_snapshot(state_, *snapshot);
  snapshot->run_state = run_state();
  snapshot->time_scale = as_fast_ ? 0.0 : time_scale_;
  snapshot->overruns = overruns();
  snapshot->published_unix_ms =
      std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
  snapshot_.store(std::move(snapshot));
  snapshot_published_.notify_all();  // without the mutex: the writer never waits on a consumer
}

void Session::wait_for_snapshot(std::int64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(snapshot_wait_mutex_);
  snapshot_published_.wait_for(lock, timeout, [&] { return snapshot()->tick != seen || over(); });
}

void Session::emit(SessionEvent event) {
  if (overflow_.empty() && events_.try_push(event)) return;
  overflow_.push_back(std::move(event));
}

void Session::flush_overflow() {
  while (!overflow_.empty() && events_.try_push(overflow_.front())) overflow_.pop_front();
}

void Session::report(const Command& command, bool accepted, const std::optional<Refusal>& refusal,
                     world::VesselId added) {
  CommandResult result;
  result.request_id = command.request_id;
  result.sender = command.sender;
  result.accepted = accepted;
  result.tick = state_.world.tick;
  result.added_vessel = added;
  nlohmann::json body = {{"tick", result.tick}, {"command", command_to_json(command)}};
  if (refusal) {
    result.reason = refusal->reason;
    result.message = refusal->message;
    body["reason"] = to_string(refusal->reason);
    body["message"] = refusal->message;
  }
  if (added != world::kNoVessel) body["added_vessel"] = added;
  SessionEvent event;
  event.tick = result.tick;
  event.kind = accepted ? SessionEventKind::command : SessionEventKind::refusal;
  event.json = body.dump();
  emit(std::move(event));
  if (accepted) {
    if (std::optional<SessionEvent> signal = signal_event(command, result.tick)) emit(std::move(*signal));
  }
  if (on_result_) on_result_(result);
}

void Session::set_run_state(RunState state) {
  if (run_state_.exchange(state, std::memory_order_acq_rel) == state) return;
  SessionEvent event;
  event.tick = state_.world.tick;
  event.kind = SessionEventKind::run_state;
  event.json = nlohmann::json{{"tick", event.tick}, {"run_state", to_string(state)}}.dump();
  emit(std::move(event));
}

}  // namespace lastmile::session
