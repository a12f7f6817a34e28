#pragma once
/// \file session.hpp
/// A running session: the single writer of its SessionState (DESIGN.md "Threads", STYLE.md 7).
///
/// Each tick: drain the command queue, apply the commands (checked; refused ones change
/// nothing) stamped with the tick, advance the scenario's schedule (weather changes,
/// failures), step the world, score the events, send the events to the sink, publish an
/// immutable Snapshot. Two ways to run it:
///  - paced: start() runs the loop on its own thread at a fixed step (default 50 Hz) and a
///    time scale (0.5x .. 10x, or as fast as possible), with catch-up ticks within a budget,
///    then a resync that counts an overrun; pause/resume/stop through TimeOrders or stop();
///  - lockstep: run_ticks(n) steps on the caller's thread (tests, fast-time tools, HLA time
///    management). Pause does not hold lockstep ticks.
/// The same setup and the same command log give bit-identical states in both ways.
///
/// Threads: submit(), snapshot(), pop_event(), run_state() and overruns() may be called from
/// any thread at any time. Everything else belongs to the owner's thread; state(),
/// recording(), schedule() and run_ticks() only while the paced loop is not running.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "lastmile/core/shared_slot.hpp"
#include "lastmile/session/bounded_queue.hpp"
#include "lastmile/session/command.hpp"
#include "lastmile/session/command_check.hpp"
#include "lastmile/session/recording.hpp"
#include "lastmile/session/scenario.hpp"
#include "lastmile/session/session_event.hpp"
#include "lastmile/session/session_setup.hpp"
#include "lastmile/session/snapshot.hpp"
#include "lastmile/world/world.hpp"

namespace lastmile::session {

/// How a session runs.
struct SessionConfig {
  double dt_s = world::kDefaultTick_s;    ///< tick length [s] (50 Hz)
  double time_scale = 1.0;                ///< simulated s per wall s, 0.5 .. 10
  bool as_fast_as_possible = false;       ///< paced loop: no sleeping
  bool start_paused = false;              ///< paced loop: start paused
  std::size_t command_capacity = 1024;    ///< command queue cells (power of two)
  std::size_t event_capacity = 16384;     ///< event sink cells (power of two)
  double keyframe_interval_s = 10.0;      ///< simulated time between keyframes [s], > 0
  double catch_up_budget_s = 0.25;        ///< wall time the loop may lag before resyncing [s]
  /// Paced loop: stop (RunState::stopped) before stepping this tick; -1 = never.
  std::int64_t stop_at_tick = -1;
  /// End (RunState::finished) when every objective is met (the time limit always ends it).
  bool finish_on_objectives = true;
};

/// Receives the answer to each command, on the simulation thread: must not block.
using ResultCallback = std::function<void(const CommandResult&)>;

/// A session of one scenario.
class Session {
 public:
  /// Builds the session from a scenario (loads the port and ship files; throws ScenarioError,
  /// world::PortLoadError or shipfile::ShipFileError).
  Session(const Scenario& scenario, SessionConfig config = {});
  /// A session starting at tick 0 of an already built setup.
  Session(std::shared_ptr<const SessionSetup> setup, SessionConfig config = {});
  /// Stops and joins the loop thread if it runs.
  ~Session();

  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// A new session at tick `tick` of `recording`: the last keyframe at or before it plus the
  /// logged commands, stepped in lockstep up to `tick`. With keep_future_commands the
  /// commands logged after `tick` stay scheduled (a replay that runs on as recorded); without
  /// them it is a fork that goes on only with new commands. Its own recording holds the
  /// commands and keyframes up to `tick`. Precondition: 0 <= tick and a keyframe at tick 0.
  static std::unique_ptr<Session> replay(const Recording& recording, std::int64_t tick,
                                         bool keep_future_commands, SessionConfig config = {});

  /// Sets the result callback (before start()).
  void set_result_callback(ResultCallback callback) { on_result_ = std::move(callback); }

  /// Starts the paced loop on its own thread. Precondition: not running.
  void start();
  /// Asks the loop to stop and joins it. Any owner call; idempotent.
  void stop();
  /// Waits until the paced loop has ended (finished, stopped or stop_at_tick) or `timeout`
  /// passed; returns whether it ended.
  bool wait_until_over(std::chrono::milliseconds timeout);

  /// Steps up to `ticks` ticks on the caller's thread; returns how many it stepped (fewer
  /// when the session finished or was stopped). Precondition: the paced loop is not running.
  std::int64_t run_ticks(std::int64_t ticks);

  /// Queues a command for the start of the next tick. Returns false, and sends a queue_full
  /// refusal to the result callback, when the queue is full. Any thread; never blocks.
  bool submit(Command command);
  /// Schedules a command for the start of tick `logged.tick` (a command log being replayed;
  /// a tick already past applies at the next tick). Not while the paced loop runs.
  void schedule(LoggedCommand logged);

  /// The latest snapshot (never null). Any thread; holds the writer up at most for the copy of
  /// a pointer (core::SharedSlot).
  std::shared_ptr<const Snapshot> snapshot() const { return snapshot_.load(); }
  /// Waits until a snapshot newer than tick `seen` is published, the loop is over, or `timeout`
  /// passes (a wake-up may rarely be missed: then the timeout bounds the wait). For a consumer
  /// thread; the writer only notifies, it never waits on this.
  void wait_for_snapshot(std::int64_t seen, std::chrono::milliseconds timeout) const;
  /// Takes the oldest event from the sink; false when none. Any thread (one consumer).
  bool pop_event(SessionEvent& out) { return events_.try_pop(out); }
  /// The loop's state. Any thread.
  RunState run_state() const { return run_state_.load(std::memory_order_acquire); }
  /// How often the paced loop fell behind beyond its budget and resynced. Any thread.
  std::uint64_t overruns() const { return overruns_.load(std::memory_order_relaxed); }

  /// The live state (not while the paced loop runs).
  const SessionState& state() const { return state_; }
  /// The recording so far (not while the paced loop runs).
  const Recording& recording() const { return recording_; }
  /// The newest keyframe the loop took (every keyframe_interval_s), or nullptr before the
  /// first: a copy for storing while the loop runs. Any thread; holds the writer up at most for
  /// the copy of a pointer.
  std::shared_ptr<const Keyframe> latest_keyframe() const { return latest_keyframe_.load(); }
  /// The setup (scenario, port, ship types); immutable.
  const SessionSetup& setup() const { return *setup_; }
  /// The port.
  const world::Port& port() const { return *setup_->port; }
  /// The vessel id of the scenario ship `ship_id`, if any.
  std::optional<world::VesselId> vessel_id(const std::string& ship_id) const;

 private:
  void loop();
  void drain_commands();
  void tick_once();
  void apply_one(const Command& command);
  void apply_time(const Command& command);
  void advance_schedule();
  void finish_tick();
  void publish();
  void emit(SessionEvent event);
  void flush_overflow();
  void report(const Command& command, bool accepted, const std::optional<Refusal>& refusal,
              world::VesselId added);
  void set_run_state(RunState state);
  bool over() const;

  std::shared_ptr<const SessionSetup> setup_;
  SessionConfig config_;
  world::World world_;
  SessionState state_;
  Recording recording_;
  std::int64_t keyframe_interval_ticks_ = 500;

  BoundedQueue<Command> commands_;
  BoundedQueue<SessionEvent> events_;
  std::deque<SessionEvent> overflow_;      // events the full sink did not take yet
  std::vector<Command> pending_;           // drained, for the next tick
  std::deque<LoggedCommand> scheduled_;    // by tick
  std::vector<world::Event> tick_events_;  // scratch for one step
  ResultCallback on_result_;

  core::SharedSlot<const Snapshot> snapshot_;
  core::SharedSlot<const Keyframe> latest_keyframe_;  // the newest of recording_
  mutable std::mutex snapshot_wait_mutex_;               // consumers only
  mutable std::condition_variable snapshot_published_;  // notified by the writer
  std::atomic<RunState> run_state_{RunState::ready};
  std::atomic<std::uint64_t> overruns_{0};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> loop_over_{false};
  bool paused_ = false;
  bool as_fast_ = false;
  double time_scale_ = 1.0;
  std::thread thread_;
};

}  // namespace lastmile::session
