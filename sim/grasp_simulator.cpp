#include "sim/grasp_simulator.hpp"

#include <chrono>

#include "sim/detail/grasp_outcome.hpp"
#include "sim/detail/grasp_system.hpp"
#include "sim/detail/simbody_convert.hpp"
#include "sim/detail/step_loop.hpp"

namespace glab {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::missed: return "missed";
    case Outcome::dropped: return "dropped";
    case Outcome::slipped: return "slipped";
    case Outcome::collision: return "collision";
    case Outcome::interference: return "interference";
    case Outcome::unstable: return "unstable";
  }
  return "?";
}

SimulationSettings::SimulationSettings() {
  finger_object.friction = 0.11;
  object_table.friction = 0.26;
  object_table.stiffness = 2e8;  // broad flat contacts: softer keeps the explicit step stable (K = k A)
  object_table.stiffening = 0.2e-3;
  object_table.bristle_stiffness = 5e7;
  object_table.bristle_damping = 5e4;
  object_object.friction = 0.4;
  object_object.stiffness = 2e8;
  object_object.stiffening = 0.2e-3;
  object_object.bristle_stiffness = 5e7;
  object_object.bristle_damping = 5e4;
}

GraspSimulator::~GraspSimulator() = default;

GraspSimulator::GraspSimulator(const Scene& scene, const Gripper& gripper, const SimulationSettings& settings,
                               double interference_limit) {
  validate(gripper);
  model_ = std::make_shared<const GraspModel>(scene, gripper, settings, interference_limit);
}

GraspRecord GraspSimulator::simulate(const Eigen::Isometry3d& X_WG, std::vector<Keyframe>* keyframes) const {
  // A run that Simbody rejects anywhere (a state gone wild) is an unstable run, recorded, never a crash.
  if (keyframes) keyframes->clear();
  try {
    return simulate_run(X_WG, keyframes);
  } catch (const std::exception& e) {
    GraspRecord r;
    r.outcome = Outcome::unstable;
    r.end_reason = "the simulation failed: " + one_line(e.what());
    return r;
  }
}

namespace {

// The base's path: from `standoff` back along the approach (G's z) to the grasp pose, up to `approach_gap` before
// the first contact of the open gripper with anything when the approach is kinematic; then the lift.
BasePath plan_path(const GraspModel& m, const Eigen::Isometry3d& X_WG, bool& blocked) {
  const SimulationSettings& set = m.settings;
  BasePath path;
  path.R_GW = X_WG.linear().transpose();
  path.grasp_W = X_WG.translation();
  double start_back = set.standoff;
  blocked = false;
  if (set.kinematic_approach) {
    const ApproachStart start = approach_start(m.open_gripper(), X_WG, m.world_shapes, set.standoff, set.approach_gap);
    start_back = start.back;
    blocked = start.blocked;
  }
  path.start_W = path.grasp_W - start_back * X_WG.linear().col(2);
  path.t_move = set.settle_time;
  path.move_time = start_back / set.approach_speed;
  path.lift_height = set.lift_height;
  path.lift_speed = set.lift_speed;
  return path;
}

// The close through free space: the fingers start, moving at the ramp's speed, `approach_gap` before the first
// contact of either with anything in front of them (kinematic_moves.hpp), the bodies where they are now.
void skip_free_close(GraspSystem& sys, StepLoop& loop, ServoCommand& cmd, const Eigen::Isometry3d& X_WG) {
  const SimulationSettings& set = sys.model.settings;
  const SimTK::State& s0 = loop.now();
  PlacedShapes others = sys.model.world_shapes;
  others[0].second = sys.X_WO(s0);
  for (std::size_t i = 0; i < sys.neighbours.size(); ++i) others[2 + i].second = sys.X_WN(s0, i);
  const double qr = sys.finger_q(s0, 0), ql = sys.finger_q(s0, 1);
  double travel = std::max(0.0, std::min(qr, ql) - sys.s_min);
  const Eigen::Vector3d x_G = X_WG.linear().col(0);  // the right finger closes along -x of G, the left along +x
  travel = free_close_travel(*sys.model.right_shape, to_eigen(sys.right.getBodyTransform(s0)), -x_G, others, travel,
                             set.approach_gap);
  travel = free_close_travel(*sys.model.left_shape, to_eigen(sys.left.getBodyTransform(s0)), x_G, others, travel,
                             set.approach_gap);
  if (travel <= 0) return;
  SimTK::State s = s0;
  sys.right.setOneQ(s, SimTK::MobilizerQIndex(0), qr - travel);
  sys.left.setOneQ(s, SimTK::MobilizerQIndex(0), ql - travel);
  sys.right.setOneU(s, SimTK::MobilizerUIndex(0), -set.close_speed);
  sys.left.setOneU(s, SimTK::MobilizerUIndex(0), -set.close_speed);
  cmd.open = std::max(qr, ql) - travel;
  loop.restart(s);
  sys.contact->commit(loop.now());
}

// Closes until the fingers have stopped (both under 1 mm/s for 5 ms, from 20 ms into the close) or close_time
// runs out; false when a guard ended the run.
bool close_fingers(GraspSystem& sys, StepLoop& loop, const ServoCommand& cmd) {
  const SimulationSettings& set = sys.model.settings;
  // Stopped: both fingers slower than 1 mm/s for at least 5 ms (counted in steps, so that no rounding of times
  // decides it).
  const int still_steps = StepLoop::steps_spanning(5e-3, set.step);
  int still = 0;
  return loop.run_until(cmd.close_start + set.close_time, [&] {
    const SimTK::State& s = loop.now();
    const bool stopped = std::abs(sys.finger_u(s, 0)) < 1e-3 && std::abs(sys.finger_u(s, 1)) < 1e-3 &&
                         s.getTime() > cmd.close_start + 0.02;
    still = stopped ? still + 1 : 0;
    return set.early_stop && still >= still_steps;
  });
}

// Holds after the lift until the object rests in the hand: it moved less than 10 um over the last 10 ms (1 mm/s),
// at least 50 ms into the hold. Creep is drift, not the bristles' elastic settling when the lift stops: it is
// measured from 50 ms into the hold. False when a guard ended the run.
struct Hold {
  bool rested = false, settled = false;
  Eigen::Isometry3d X_GO_settled = Eigen::Isometry3d::Identity();
};
bool hold(GraspSystem& sys, StepLoop& loop, double lift_end, Hold& h) {
  const SimulationSettings& set = sys.model.settings;
  h.X_GO_settled = sys.X_GO(loop.now());
  std::vector<Eigen::Vector3d> window;
  const std::size_t window_steps = static_cast<std::size_t>(StepLoop::steps_spanning(0.01, set.step));
  return loop.run_until(lift_end + set.hold_time, [&] {
    const Eigen::Isometry3d cur = sys.X_GO(loop.now());
    if (!h.settled && loop.now().getTime() >= lift_end + 0.05) {
      h.X_GO_settled = cur;
      h.settled = true;
    }
    window.push_back(cur.translation());
    if (window.size() > window_steps + 1) window.erase(window.begin());
    h.rested = set.early_stop && h.settled && window.size() > window_steps &&
               (window.back() - window.front()).norm() < 1e-5;
    return h.rested;
  });
}

// The contacts on the target at the end, each as a force on it, and which finger (if any) it is from.
void record_contacts(GraspRecord& rec, GraspSystem& sys, const SimTK::State& s) {
  sys.system.realize(s, SimTK::Stage::Position);
  for (const ContactSample& c : sys.contact->contacts(s)) {
    if (c.body != sys.b_target && c.other != sys.b_target) continue;
    ContactSample on_object = c;
    if (c.other == sys.b_target) {  // the force acts on the other body: flip it onto the object
      on_object.force_W = -c.force_W;
      on_object.normal_W = -c.normal_W;
      std::swap(on_object.body, on_object.other);
    }
    rec.object_contacts.push_back(on_object);
    rec.contact_finger.push_back(on_object.other == sys.b_right ? 0 : on_object.other == sys.b_left ? 1 : -1);
  }
}

// The wrench space of the final finger contacts, at most 3 spread points per finger.
void record_wrench(GraspRecord& rec, const GraspSystem& sys, const SimTK::State& s) {
  std::vector<Eigen::Vector3d> points, normals;
  for (int finger = 0; finger < 2; ++finger) {
    std::vector<std::size_t> mine;
    std::vector<Eigen::Vector3d> at;
    for (std::size_t i = 0; i < rec.object_contacts.size(); ++i)
      if (rec.contact_finger[i] == finger) {
        mine.push_back(i);
        at.push_back(rec.object_contacts[i].point_W);
      }
    for (std::size_t k : farthest_point_sample(at, 3)) {
      rec.wrench_contacts.push_back(mine[k]);
      points.push_back(rec.object_contacts[mine[k]].point_W);
      normals.push_back(rec.object_contacts[mine[k]].normal_W);
    }
  }
  const GraspModel& m = sys.model;
  const Eigen::Vector3d com_W = sys.X_WO(s) * m.target_com;
  const auto hull_start = std::chrono::steady_clock::now();
  rec.wrench = grasp_wrench_quality(points, normals, com_W, m.scene.friction.finger_object, m.target_radius);
  rec.wrench_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - hull_start).count();
}

}  // namespace

// The protocol (docs/physics.md, "Protocol"): settle and approach, close, lift, hold; then measure and classify.
GraspRecord GraspSimulator::simulate_run(const Eigen::Isometry3d& X_WG, std::vector<Keyframe>* keyframes) const {
  const auto wall_start = std::chrono::steady_clock::now();
  const GraspModel& m = *model_;
  const SimulationSettings& set = m.settings;
  GraspRecord rec;
  auto wall_ms = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
  };
  bool blocked = false;
  BasePath path = plan_path(m, X_WG, blocked);
  if (blocked) {
    rec.outcome = Outcome::collision;
    rec.end_reason = "the approach path starts inside an obstacle or object";
    rec.wall_ms = wall_ms();
    return rec;
  }
  ServoCommand cmd;
  GraspSystem sys(m, X_WG, &path, &cmd);
  cmd.open = sys.s_max;
  cmd.target_min = sys.s_min - 0.02;
  cmd.speed = set.close_speed;
  StepLoop loop(sys, cmd, sys.initial_state());
  KeyframeRecorder frames(sys, keyframes);
  loop.set_recorder(&frames);
  frames.mark(loop.now(), KeyframeEvent::start);
  std::vector<Eigen::Isometry3d> neighbours_before;
  for (std::size_t i = 0; i < sys.neighbours.size(); ++i) neighbours_before.push_back(sys.X_WN(loop.now(), i));
  const Eigen::Vector3d p_target0 = sys.X_WO(loop.now()).translation();
  auto finish = [&](const StepStop& why) {
    rec.outcome = why.outcome;
    rec.end_reason = why.reason;
    rec.sim_time = loop.time();
    rec.steps = loop.steps();
    rec.phase_steps = loop.phase_steps();
    rec.max_penetration = sys.contact->max_penetration();
    rec.wall_ms = wall_ms();
    if (!loop.failed()) {
      rec.object_displacement = (sys.X_WO(loop.now()).translation() - p_target0).norm();
      frames.mark(loop.now(), KeyframeEvent::end);
    }
    return rec;
  };

  if (!loop.run_until(path.t_move + path.move_time + set.dwell_time)) return finish(loop.stop());
  rec.X_GO_before = sys.X_GO(loop.now());
  cmd.close_start = rec.close_start = loop.now().getTime();
  loop.begin_phase(1);
  if (set.kinematic_close) skip_free_close(sys, loop, cmd, X_WG);
  frames.mark(loop.now(), KeyframeEvent::close);
  if (!close_fingers(sys, loop, cmd)) return finish(loop.stop());
  frames.mark(loop.now(), KeyframeEvent::stopped);
  rec.touching_right = sys.contact->pair_touching(sys.pairs.right_object);
  rec.touching_left = sys.contact->pair_touching(sys.pairs.left_object);
  if (!rec.touching_right || !rec.touching_left) {
    rec.X_GO_after = sys.X_GO(loop.now());
    return finish({Outcome::missed, "the closed fingers do not both touch the object"});
  }
  const Eigen::Isometry3d X_GO_closed = sys.X_GO(loop.now());

  path.lift_start = rec.lift_start = loop.now().getTime();
  loop.begin_phase(2);
  const double lift_end = rec.hold_start = path.lift_start + set.lift_height / set.lift_speed;
  if (!loop.run_until(lift_end)) return finish(loop.stop());
  frames.mark(loop.now(), KeyframeEvent::lifted);
  // Interference (eq. 4) is taken when the lift ends, where the original implementation ends its experiment
  // (docs/physics.md, "Protocol"): how far the approach, close and lift moved the neighbours. Taken when the hold
  // ends, it would depend on how soon the object comes to rest, while pushed neighbours roll on.
  for (std::size_t i = 0; i < sys.neighbours.size(); ++i) {
    const Eigen::Isometry3d lifted = sys.X_WN(loop.now(), i);
    rec.interference += (lifted.translation() - neighbours_before[i].translation()).norm() +
                        Eigen::AngleAxisd(lifted.linear() * neighbours_before[i].linear().transpose()).angle();
  }
  loop.begin_phase(3);
  Hold h;
  if (!hold(sys, loop, lift_end, h)) return finish(loop.stop());

  const SimTK::State& end = loop.now();
  rec.X_GO_after = sys.X_GO(end);
  rec.slip = (rec.X_GO_after.translation() - X_GO_closed.translation()).norm();
  rec.hold_creep = h.settled ? (rec.X_GO_after.translation() - h.X_GO_settled.translation()).norm() : 0.0;
  rec.lift_gain = sys.X_WO(end).translation().z() - p_target0.z();
  record_contacts(rec, sys, end);
  rec.touching_right = sys.contact->pair_touching(sys.pairs.right_object);
  rec.touching_left = sys.contact->pair_touching(sys.pairs.left_object);
  record_wrench(rec, sys, end);
  return finish(classify_hold(rec, set, m.interference_limit, h.rested));
}

}  // namespace glab
