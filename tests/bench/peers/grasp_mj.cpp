// The benchmark's MuJoCo peer: the reference side grasp (sim/reference_scene.hpp) as a MuJoCo 2.2 program, so that
// `gripperlab bench --mujoco` has a peer on a plain clone. Written from the scene's facts alone (docs/performance.md,
// "The peers"):
// - a cylinder r 0.02 m, h 0.06 m, 0.1 kg (48 sides, a mesh; obj=prim for MuJoCo's own cylinder) on a fixed table;
// - two box fingers, 0.10 m along the approach x, 0.02 m along the closing axis y, 0.025 m high, each on a slide of a
//   base that position servos drive in x, y and z (gravity compensated); 0.06 m open between the inner faces, closing
//   at 30 N each; finger-object friction 0.11, object-table 0.26;
// - the TCP on the cylinder's axis at mid-height, the tips 0.03 m past it; the base starting 0.08 m back;
// - the script: settle 0.05 s, approach 0.2 s, dwell 0.05 s, close 0.3 s, lift 0.1 m at 0.24 m/s, hold 0.5 s
//   (1,517 steps of 1 ms); grasp 0 nominal, the others offset by up to +-3 mm in x and y and +-5 mm in z;
// - success: lifted (centre above 0.03 + 0.8 x 0.1 m), between the inner faces, within the fingers' length and
//   height, touching both fingers.
// MuJoCo grasps at all only with soft, well-resolved contacts: solref time constant 0.004 s, solimp 0.95/0.99,
// multi-point convex collision, the elliptic cone and impratio 10 (stock settings drop every grasp).
//   usage: grasp_mj [N=100] [obj=mesh|prim] [dt=0.001] [mu=0.11]
// Prints "grasps=N success=K mean_ms_per_grasp=X steps_per_grasp=S" (the wall time of the N grasps, one thread, the
// model built once).
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

constexpr double kRadius = 0.02, kHeight = 0.06, kGap = 0.06, kFingerLength = 0.10, kFingerThickness = 0.02,
                 kFingerHeight = 0.025, kTipPastAxis = 0.03, kStandoff = 0.08, kForce = 30, kLift = 0.10,
                 kLiftSpeed = 0.24;
constexpr double kSettle = 0.05, kApproach = 0.2, kDwell = 0.05, kClose = 0.3, kHold = 0.5;

std::string scene_xml(bool mesh, double dt, double mu) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model='reference-grasp'>\n"
    << "  <option timestep='" << dt << "' gravity='0 0 -9.81' cone='elliptic' impratio='10'>\n"
    << "    <flag multiccd='enable'/>\n  </option>\n"
    << "  <default><geom solref='0.004 1' solimp='0.95 0.99 0.001' condim='3'/></default>\n";
  if (mesh) {
    x << "  <asset><mesh name='cylinder' vertex='";
    for (int k = 0; k < 48; ++k) {
      const double a = 2 * M_PI * k / 48;
      for (double z : {-kHeight / 2, kHeight / 2}) x << kRadius * std::cos(a) << ' ' << kRadius * std::sin(a) << ' ' << z << ' ';
    }
    x << "'/></asset>\n";
  }
  // Friction of a pair is MuJoCo's larger of the two geoms': object and fingers 0.11, the table 0.26.
  x << "  <worldbody>\n"
    << "    <geom name='table' type='box' pos='0 0 -0.01' size='0.25 0.25 0.01' friction='0.26 0.005 0.0001'/>\n"
    << "    <body name='object' pos='0 0 " << kHeight / 2 << "'>\n      <freejoint/>\n"
    << "      <geom name='object' " << (mesh ? "type='mesh' mesh='cylinder'" : "type='cylinder' size='0.02 0.03'")
    << " mass='0.1' friction='" << mu << " 0.005 0.0001'/>\n    </body>\n"
    // The base: its origin the TCP, its slides the servo axes; the fingers' boxes from the TCP 0.07 m back to the
    // tips 0.03 m ahead, their inner faces 0.03 m either side when open.
    << "    <body name='base' pos='0 0 " << kHeight / 2 << "'>\n"
    << "      <joint name='bx' type='slide' axis='1 0 0'/>\n      <joint name='by' type='slide' axis='0 1 0'/>\n"
    << "      <joint name='bz' type='slide' axis='0 0 1'/>\n"
    << "      <geom name='palm' type='box' pos='" << kTipPastAxis - kFingerLength - 0.01
    << " 0 0' size='0.01 0.06 0.0125' mass='0.5' contype='0' conaffinity='0'/>\n";
  for (int side : {1, -1}) {
    x << "      <body name='" << (side > 0 ? "left" : "right") << "' pos='" << kTipPastAxis - kFingerLength / 2 << ' '
      << side * (kGap + kFingerThickness) / 2 << " 0'>\n"
      << "        <joint name='" << (side > 0 ? "jl" : "jr") << "' type='slide' axis='0 " << -side
      << " 0' range='-0.001 0.03' limited='true'/>\n"
      << "        <geom name='" << (side > 0 ? "left" : "right") << "' type='box' size='" << kFingerLength / 2 << ' '
      << kFingerThickness / 2 << ' ' << kFingerHeight / 2 << "' mass='0.05' friction='" << mu
      << " 0.005 0.0001'/>\n      </body>\n";
  }
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const char* j : {"bx", "by", "bz", "jl", "jr"}) x << "    <motor joint='" << j << "' ctrllimited='false'/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

struct Ids {
  int object_body, object_geom, left_geom, right_geom, base_body;
  int qpos[5], dof[5];  // bx by bz jl jr
};

// One grasp from the model's initial state, the grasp pose offset by (dx, dy, dz). True when it succeeds.
bool grasp(const mjModel* m, mjData* d, const Ids& id, double dx, double dy, double dz) {
  mj_resetData(m, d);
  const double dt = m->opt.timestep, x0 = dx - kStandoff;
  const int steps = static_cast<int>(std::lround((kSettle + kApproach + kDwell + kClose + kLift / kLiftSpeed + kHold) / dt));
  d->qpos[id.qpos[0]] = x0;
  d->qpos[id.qpos[1]] = dy;
  d->qpos[id.qpos[2]] = dz;
  mj_forward(m, d);
  const double base_mass = m->body_subtreemass[id.base_body];
  // The servos: stiff PD on each base axis, critically damped for the base's mass; the fingers held open until the
  // close, then pushed at 30 N.
  const double kp = 2e4, kd = 2 * std::sqrt(kp * base_mass);
  const double t_close = kSettle + kApproach + kDwell, t_lift = t_close + kClose;
  for (int s = 0; s < steps; ++s) {
    const double t = d->time;
    double x = x0, z = dz;
    if (t >= kSettle) x = x0 + kStandoff * std::min(1.0, (t - kSettle) / kApproach);
    if (t >= t_lift) z = dz + std::min(kLift, kLiftSpeed * (t - t_lift));
    const double target[3] = {x, dy, z};
    for (int a = 0; a < 3; ++a)
      d->ctrl[a] = kp * (target[a] - d->qpos[id.qpos[a]]) - kd * d->qvel[id.dof[a]];
    d->qfrc_applied[id.dof[2]] = base_mass * 9.81;  // gravity compensation of the base and fingers
    for (int f = 3; f < 5; ++f)
      d->ctrl[f] = t >= t_close ? kForce : -200 * d->qpos[id.qpos[f]] - 10 * d->qvel[id.dof[f]];
    mj_step(m, d);
  }
  const mjtNum* p = d->xpos + 3 * id.object_body;  // world; the base's TCP at (bx, by, 0.03 + bz)
  const double bx = d->qpos[id.qpos[0]], by = d->qpos[id.qpos[1]], bz = kHeight / 2 + d->qpos[id.qpos[2]];
  const double inner_left = by + kGap / 2 - d->qpos[id.qpos[3]], inner_right = by - kGap / 2 + d->qpos[id.qpos[4]];
  bool left = false, right = false;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& k = d->contact[c];
    const bool obj = k.geom1 == id.object_geom || k.geom2 == id.object_geom;
    left = left || (obj && (k.geom1 == id.left_geom || k.geom2 == id.left_geom));
    right = right || (obj && (k.geom1 == id.right_geom || k.geom2 == id.right_geom));
  }
  return p[2] > kHeight / 2 + 0.8 * kLift && p[1] < inner_left && p[1] > inner_right &&
         p[0] < bx + kTipPastAxis && p[0] > bx + kTipPastAxis - kFingerLength && std::abs(p[2] - bz) < kFingerHeight / 2 &&
         left && right;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> o = {{"N", "100"}, {"obj", "mesh"}, {"dt", "0.001"}, {"mu", "0.11"}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos || !o.count(a.substr(0, eq))) {
      std::fprintf(stderr, "grasp_mj: unknown argument '%s'; usage: grasp_mj [N=100] [obj=mesh|prim] [dt=0.001] [mu=0.11]\n", argv[i]);
      return 1;
    }
    o[a.substr(0, eq)] = a.substr(eq + 1);
  }
  const int n = std::atoi(o["N"].c_str());
  const std::string xml = scene_xml(o["obj"] != "prim", std::atof(o["dt"].c_str()), std::atof(o["mu"].c_str()));
  const std::string path = "/tmp/gripperlab_grasp_mj_" + std::to_string(getpid()) + ".xml";
  if (FILE* f = std::fopen(path.c_str(), "w")) {
    std::fputs(xml.c_str(), f);
    std::fclose(f);
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  std::remove(path.c_str());
  if (!m) {
    std::fprintf(stderr, "grasp_mj: the model does not load: %s\n", error);
    return 1;
  }
  mjData* d = mj_makeData(m);
  Ids id{};
  id.object_body = mj_name2id(m, mjOBJ_BODY, "object");
  id.base_body = mj_name2id(m, mjOBJ_BODY, "base");
  id.object_geom = mj_name2id(m, mjOBJ_GEOM, "object");
  id.left_geom = mj_name2id(m, mjOBJ_GEOM, "left");
  id.right_geom = mj_name2id(m, mjOBJ_GEOM, "right");
  const char* joints[5] = {"bx", "by", "bz", "jl", "jr"};
  for (int j = 0; j < 5; ++j) {
    const int k = mj_name2id(m, mjOBJ_JOINT, joints[j]);
    id.qpos[j] = m->jnt_qposadr[k];
    id.dof[j] = m->jnt_dofadr[k];
  }
  // The offsets, as gripperlab bench draws them: grasp 0 nominal, then (dx, dy, dz) per grasp from one generator.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  int success = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const double dx = k ? 0.003 * u(rng) : 0, dy = k ? 0.003 * u(rng) : 0, dz = k ? 0.005 * u(rng) : 0;
    success += grasp(m, d, id, dx, dy, dz) ? 1 : 0;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("grasps=%d success=%d mean_ms_per_grasp=%.3f steps_per_grasp=%ld\n", n, success, n ? ms / n : 0.0,
              std::lround(1.51667 / m->opt.timestep));
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
