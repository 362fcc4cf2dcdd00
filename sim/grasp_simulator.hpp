// Dynamic simulation of one grasp on Simbody (paper Section 3.2): approach, close, lift, hold; then the outcome.
//
// Bodies: the target and the movable neighbours (free bodies, inertia from their meshes), fixed obstacles, the
// gripper base moved by a prescribed motion along the planned path, and two fingers on sliders with joint stops at
// [jawdist/2, jawdist/2 + stroke/2]. Each finger is driven by a position servo that follows a closing ramp and
// saturates at the design's force, like an off-the-shelf electric gripper; a damper couples the two fingers' sideways
// mode. The pieces, in sim/detail/: the system (grasp_system), the gripper's force elements (gripper_forces), the
// moves through free space (kinematic_moves), the step loop and its guards (step_loop), the outcome rules
// (grasp_outcome), and the contact (contact_forces, the per-point law in contact_law; the model: docs/physics.md).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "geometry/scene.hpp"
#include "sim/contact_types.hpp"
#include "sim/grasp_quality.hpp"

namespace glab {

enum class Outcome { success, missed, dropped, slipped, collision, interference, unstable };
const char* outcome_name(Outcome o);

// How a step is taken. Both are Simbody's semi-explicit Euler and give the same states to the bit; `direct` does
// the step's arithmetic through Simbody's public calls without the integrator's bookkeeping (the default;
// sim/detail/semi_explicit_euler.hpp), `simbody_integrator` calls SemiExplicitEulerIntegrator::stepTo.
enum class Stepper { direct, simbody_integrator };

struct SimulationSettings {
  double step = 1.5e-3;           // s; with `implicit` the physics tests hold from 0.5 to 2 ms
  Stepper stepper = Stepper::direct;
  // On (the default): from the close on, the contact's and the fingers' stiffness and damping taken linearly
  // implicitly (sim/detail/implicit_forces.hpp), a step without sub-steps; impacts and every step before the close
  // are explicit, in pieces of explicit_step. Needs the direct stepper. Off: Simbody's semi-explicit Euler
  // throughout, split into sub-steps where the contact is too stiff for the step (the step before
  // gripperlab-sim-22 was 0.5 ms). docs/physics.md gives the stability argument and how the two steps compare.
  bool implicit = true;
  double impact_speed = 0.02;     // m/s: with `implicit`, a step that starts with a touching point approaching faster
                                  // (or one about to touch) is an impact, taken explicitly so that the contact law,
                                  // resolved in sub-steps, sets its restitution
  double explicit_step = 0.5e-3;  // s: the longest explicit piece of a step; the servo gains are set for it
  double settle_time = 0.0;       // s at rest before the approach (the reference script: 0.05)
  double standoff = 0.3;          // m back along the approach where the path starts
  double approach_speed = 0.24;   // m/s, the robot's
  bool kinematic_approach = true; // jump along the path to `approach_gap` before the first contact
  double approach_gap = 3e-3;     // m
  double dwell_time = 0.0;        // s between the approach and the close
  double close_speed = 0.1;       // m/s of each finger's servo ramp
  bool kinematic_close = true;    // start the fingers' ramp at `approach_gap` before their first contact
  double close_time = 0.3;        // s at most; the close ends earlier once the fingers have stopped
  double lift_height = 0.1;       // m, straight up in the world
  double lift_speed = 0.24;       // m/s
  double hold_time = 0.5;         // s at most; ends earlier once the object rests in the hand
  bool early_stop = true;         // end closes and holds once decided
  double slip_limit = 0.01;       // m of object motion in the hand during lift and hold
  double unstable_penetration = 5e-3;  // m: deeper means the run is unstable
  double press_limit = 1e-3;      // m: an object this deep in the table or an obstacle before the close is a collision
                                  // (about 100 N on a square centimetre: an arm's protective stop)
  double jam_limit = 2.5e-3;      // m: the gripper this deep in a movable object before the close is a collision (it
                                  // could not give way); a lone sample point striking at 0.24 m/s reaches ~1 mm
  double finger_mass = 0.05;      // kg each
  double sample_spacing = 2.5e-3; // m between contact sample points
  double field_cell = 0.5e-3;     // m, signed distance field spacing
  double contact_skin = 3e-3;     // m: how near contact a sample point is listed for the force evaluations; a cost
                                  // trade-off only, the records do not depend on it (a test checks)
  ContactMaterial finger_object, object_table, object_object;  // friction set from the scene
  SimulationSettings();
};

struct GraspRecord {
  Outcome outcome = Outcome::unstable;
  std::string end_reason;
  Eigen::Isometry3d X_GO_before = Eigen::Isometry3d::Identity();  // object in the gripper frame, before the close
  Eigen::Isometry3d X_GO_after = Eigen::Isometry3d::Identity();   // at the end
  double interference = 0;    // eq. 4: sum over neighbours of position change (m) + rotation (rad)
  double slip = 0;            // m, object motion in the hand from the end of the close to the end
  double hold_creep = 0;      // m, object drift in the hand during the hold, from 50 ms after the lift stopped
  double lift_gain = 0;       // m, object height gained
  double object_displacement = 0;  // m, the target's travel in the world from the start to the end of the run
  std::vector<ContactSample> object_contacts;  // at the end, forces on the object
  std::vector<int> contact_finger;             // per contact: 0 right, 1 left, -1 other (table, base, ...)
  double close_start = 0, lift_start = 0, hold_start = 0;  // s, when each phase began
  double sim_time = 0;
  std::size_t steps = 0;
  // Of `steps`, those of each phase: settle, approach and dwell; close; lift; hold (sub-steps included). They sum to
  // `steps`; a run that ended early has none in the phases it did not reach.
  std::array<std::size_t, 4> phase_steps{};
  double wall_ms = 0;
  double wrench_ms = 0;  // of wall_ms, the wrench-space hull
  double max_penetration = 0;
  bool touching_right = false, touching_left = false;
  WrenchQuality wrench;  // of the final finger contacts, for successes (at most 3 spread points per finger); epsilon only
  std::vector<std::size_t> wrench_contacts;  // those points: indices into object_contacts, right finger's first
};

// The record's fields as they leave the simulator, each written down once, here: its key in the record's JSON (the
// CLI's --out and --json, the results digest), its column in the results database (null: not stored there) and whether
// a reader may find it absent (records written before it existed). for_each_record_field calls `visit(field, member)`
// for each in the database's column order; the JSON conversions (runner) and the database codec (results) are both
// this walk. The outcome (the database row's own column) and the contact lists are not in it: their form differs
// between the two (docs/results-format.md).
struct RecordField {
  const char* key;
  const char* column;
  bool optional = false;
};
inline constexpr const char* kPhaseNames[4] = {"approach", "close", "lift", "hold"};  // phase_steps' keys, in order

template <class Record, class Visit>  // Record: GraspRecord or const GraspRecord
void for_each_record_field(Record& r, Visit&& visit) {
  visit(RecordField{"end_reason", "end_reason", true}, r.end_reason);
  visit(RecordField{"X_GO_before", "before"}, r.X_GO_before);
  visit(RecordField{"X_GO_after", "after"}, r.X_GO_after);
  visit(RecordField{"interference", "interference"}, r.interference);
  visit(RecordField{"slip_m", "slip_m"}, r.slip);
  visit(RecordField{"hold_creep_m", "hold_creep_m"}, r.hold_creep);
  visit(RecordField{"lift_gain_m", "lift_gain_m"}, r.lift_gain);
  visit(RecordField{"wrench_epsilon", "wrench_epsilon"}, r.wrench.epsilon);
  visit(RecordField{"wrench_volume", "wrench_volume", true}, r.wrench.volume);  // sim <= 20 records only
  visit(RecordField{"sim_time_s", "sim_time_s"}, r.sim_time);
  visit(RecordField{"max_penetration_m", "max_penetration_m"}, r.max_penetration);
  visit(RecordField{"steps", "steps"}, r.steps);
  visit(RecordField{"phase_steps", "phase", true}, r.phase_steps);  // a diagnostic: absent reads as zero steps
  visit(RecordField{"wall_ms", nullptr, true}, r.wall_ms);  // a timing: the database keeps it beside the results
}

// A snapshot of every moving body during a run, for pictures and animation; the simulation never reads it back, so
// a run is bit-identical with keyframes taken or not. Taken at the protocol's phase boundaries (`event`) and every
// `kKeyframeInterval` in between, at most `kMaxKeyframes` per run (the interval doubles when a run would exceed it).
enum class KeyframeEvent { tick, start, close, contact, stopped, lifted, end };
const char* keyframe_event_name(KeyframeEvent e);  // "", "start", "close", "first contact", ...
inline constexpr double kKeyframeInterval = 0.02;  // s
inline constexpr std::size_t kMaxKeyframes = 100;

struct Keyframe {
  double t = 0;  // s
  KeyframeEvent event = KeyframeEvent::tick;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  // the gripper base (frame G)
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // the target
  std::vector<Eigen::Isometry3d> X_WN;                      // the movable neighbours, in the scene's order
  double q_right = 0, q_left = 0;  // m: each finger's slider, its distance from G's z axis (half the opening)
};

struct GraspModel;

// Built once per scene and gripper (signed distance fields and sample points), then used for many grasps.
// simulate() builds its own Simbody system each call and only reads the shared data, so one instance serves many
// threads at once.
class GraspSimulator {
 public:
  GraspSimulator(const Scene& scene, const Gripper& gripper, const SimulationSettings& settings,
                 double interference_limit);
  ~GraspSimulator();
  // `X_WG` is the grasp's TCP pose in the world. With `keyframes`, the run's keyframes are written there (none when
  // the approach is blocked before anything moves).
  GraspRecord simulate(const Eigen::Isometry3d& X_WG, std::vector<Keyframe>* keyframes = nullptr) const;

 private:
  GraspRecord simulate_run(const Eigen::Isometry3d& X_WG, std::vector<Keyframe>* keyframes) const;
  std::shared_ptr<const GraspModel> model_;  // sim/detail/grasp_system.hpp
};

}  // namespace glab
