// The benchmark's ODE peer: the reference side grasp (sim/reference_scene.hpp) as an ODE 0.16 program, so that
// `gripperlab bench --ode` has a peer on a plain clone. Written from the scene's facts alone, as grasp_mj.cpp is
// (docs/performance.md, "The peers"): the 48-sided cylinder (a triangle mesh: ODE keeps it as it is), 0.1 kg on a
// fixed table; two box fingers 0.10 x 0.02 x 0.025 m on slides of a base that follows the script exactly (a
// kinematic body: ideal position servos, needing no gravity compensation); 0.06 m open, closing at 30 N each;
// friction 0.11 finger-object, 0.26 object-table; the 1.517 s script at 1 ms; the same offsets and success rule.
//   usage: grasp_ode [N=100] [dt=0.001] [mu=0.11] [iters=30]
// Prints "grasps=N success=K mean_ms_per_grasp=X steps_per_grasp=S" (the wall time of the N grasps, one thread).
#include <ode/ode.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double kRadius = 0.02, kHeight = 0.06, kGap = 0.06, kFingerLength = 0.10, kFingerThickness = 0.02,
                 kFingerHeight = 0.025, kTipPastAxis = 0.03, kStandoff = 0.08, kForce = 30, kLift = 0.10,
                 kLiftSpeed = 0.24;
constexpr double kSettle = 0.05, kApproach = 0.2, kDwell = 0.05, kClose = 0.3, kHold = 0.5;
constexpr int kMaxContacts = 16;

struct Scene {
  dWorldID world;
  dSpaceID space;
  dJointGroupID contacts;
  dGeomID table, object, finger[2];
  dBodyID object_body, base, finger_body[2];
  dJointID slide[2];
  double mu = 0.11;
  bool touches[2] = {false, false};
};

void near(void* data, dGeomID a, dGeomID b) {
  Scene& s = *static_cast<Scene*>(data);
  const bool object = a == s.object || b == s.object;
  if (!object) return;  // the fingers meet only the object
  const dGeomID other = a == s.object ? b : a;
  dContactGeom g[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, g, sizeof(dContactGeom));
  for (int f = 0; f < 2; ++f)
    if (other == s.finger[f] && n > 0) s.touches[f] = true;
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.geom = g[i];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = other == s.table ? 0.26 : s.mu;
    c.surface.soft_erp = 0.2;
    c.surface.soft_cfm = 1e-6;
    dJointAttach(dJointCreateContact(s.world, s.contacts, &c), dGeomGetBody(g[i].g1), dGeomGetBody(g[i].g2));
  }
}

// The fingers' rest, relative to the base (the TCP): boxes from the TCP 0.07 m back to the tips 0.03 m ahead, inner
// faces 0.03 m either side.
void place(Scene& s, double x, double y, double z) {
  dBodySetPosition(s.base, x, y, z);
  for (int f = 0; f < 2; ++f) {
    const double side = f == 0 ? 1 : -1;
    dBodySetPosition(s.finger_body[f], x + kTipPastAxis - kFingerLength / 2, y + side * (kGap + kFingerThickness) / 2, z);
    dBodySetLinearVel(s.finger_body[f], 0, 0, 0);
    dBodySetAngularVel(s.finger_body[f], 0, 0, 0);
    dMatrix3 R;
    dRSetIdentity(R);
    dBodySetRotation(s.finger_body[f], R);
  }
}

bool grasp(Scene& s, double dt, double dx, double dy, double dz) {
  dMatrix3 R;
  dRSetIdentity(R);
  dBodySetPosition(s.object_body, 0, 0, kHeight / 2);
  dBodySetRotation(s.object_body, R);
  dBodySetLinearVel(s.object_body, 0, 0, 0);
  dBodySetAngularVel(s.object_body, 0, 0, 0);
  const double x0 = dx - kStandoff, y = dy, z0 = kHeight / 2 + dz;
  place(s, x0, y, z0);
  for (int f = 0; f < 2; ++f) {
    dJointAttach(s.slide[f], s.base, s.finger_body[f]);  // re-anchored at the rest, open
    const double side = f == 0 ? 1 : -1;
    dJointSetSliderAxis(s.slide[f], 0, side, 0);  // ODE measures the slide as body 1 (the base) from body 2
    dJointSetSliderParam(s.slide[f], dParamLoStop, -0.001);
    dJointSetSliderParam(s.slide[f], dParamHiStop, 0.03);
  }
  const int steps = static_cast<int>(std::lround((kSettle + kApproach + kDwell + kClose + kLift / kLiftSpeed + kHold) / dt));
  const double t_close = kSettle + kApproach + kDwell, t_lift = t_close + kClose;
  double t = 0;
  for (int k = 0; k < steps; ++k, t += dt) {
    // The base's velocity takes it to the script's next position in one step.
    auto at = [&](double time) {
      double x = x0, z = z0;
      if (time >= kSettle) x = x0 + kStandoff * std::min(1.0, (time - kSettle) / kApproach);
      if (time >= t_lift) z = z0 + std::min(kLift, kLiftSpeed * (time - t_lift));
      return std::pair<double, double>(x, z);
    };
    const dReal* p = dBodyGetPosition(s.base);
    const auto [x, z] = at(t + dt);
    dBodySetLinearVel(s.base, (x - p[0]) / dt, (y - p[1]) / dt, (z - p[2]) / dt);
    for (int f = 0; f < 2; ++f) {
      const bool closing = t >= t_close;
      dJointSetSliderParam(s.slide[f], dParamVel, closing ? 0.2 : -0.2);  // closing: at most 30 N; before: held open
      dJointSetSliderParam(s.slide[f], dParamFMax, closing ? kForce : 100);
    }
    s.touches[0] = s.touches[1] = false;
    dSpaceCollide(s.space, &s, &near);
    dWorldQuickStep(s.world, dt);
    dJointGroupEmpty(s.contacts);
  }
  const dReal* o = dBodyGetPosition(s.object_body);
  const dReal* b = dBodyGetPosition(s.base);
  const double inner_left = dBodyGetPosition(s.finger_body[0])[1] - kFingerThickness / 2,
               inner_right = dBodyGetPosition(s.finger_body[1])[1] + kFingerThickness / 2;
  return o[2] > kHeight / 2 + 0.8 * kLift && o[1] < inner_left && o[1] > inner_right && o[0] < b[0] + kTipPastAxis &&
         o[0] > b[0] + kTipPastAxis - kFingerLength && std::abs(o[2] - b[2]) < kFingerHeight / 2 && s.touches[0] &&
         s.touches[1];
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> o = {{"N", "100"}, {"dt", "0.001"}, {"mu", "0.11"}, {"iters", "30"}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos || !o.count(a.substr(0, eq))) {
      std::fprintf(stderr, "grasp_ode: unknown argument '%s'; usage: grasp_ode [N=100] [dt=0.001] [mu=0.11] [iters=30]\n", argv[i]);
      return 1;
    }
    o[a.substr(0, eq)] = a.substr(eq + 1);
  }
  const int n = std::atoi(o["N"].c_str());
  const double dt = std::atof(o["dt"].c_str());
  dInitODE2(0);
  Scene s;
  s.mu = std::atof(o["mu"].c_str());
  s.world = dWorldCreate();
  dWorldSetGravity(s.world, 0, 0, -9.81);
  dWorldSetQuickStepNumIterations(s.world, std::atoi(o["iters"].c_str()));
  dWorldSetERP(s.world, 0.2);
  dWorldSetCFM(s.world, 1e-6);
  s.space = dHashSpaceCreate(nullptr);
  s.contacts = dJointGroupCreate(0);
  s.table = dCreateBox(s.space, 0.5, 0.5, 0.02);
  dGeomSetPosition(s.table, 0, 0, -0.01);
  // The cylinder: 48 sides, the caps fanned from their centres, in its body's frame (centre at mid-height).
  std::vector<double> v;
  std::vector<dTriIndex> tri;
  v.insert(v.end(), {0, 0, -kHeight / 2, 0, 0, kHeight / 2});
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * M_PI * k / 48;
    v.insert(v.end(), {kRadius * std::cos(a), kRadius * std::sin(a), -kHeight / 2, kRadius * std::cos(a),
                       kRadius * std::sin(a), kHeight / 2});
  }
  for (int k = 0; k < 48; ++k) {
    const dTriIndex b0 = static_cast<dTriIndex>(2 + 2 * k), t0 = b0 + 1,
                    b1 = static_cast<dTriIndex>(2 + 2 * ((k + 1) % 48)), t1 = b1 + 1;
    tri.insert(tri.end(), {0, b1, b0, 1, t0, t1, b0, b1, t1, b0, t1, t0});
  }
  dTriMeshDataID mesh = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(mesh, v.data(), 3 * sizeof(double), static_cast<int>(v.size() / 3), tri.data(),
                              static_cast<int>(tri.size()), 3 * sizeof(dTriIndex));
  s.object = dCreateTriMesh(s.space, mesh, nullptr, nullptr, nullptr);
  s.object_body = dBodyCreate(s.world);
  dMass m;
  dMassSetCylinderTotal(&m, 0.1, 3, kRadius, kHeight);
  dBodySetMass(s.object_body, &m);
  dGeomSetBody(s.object, s.object_body);
  s.base = dBodyCreate(s.world);
  dBodySetKinematic(s.base);
  for (int f = 0; f < 2; ++f) {
    s.finger_body[f] = dBodyCreate(s.world);
    dMassSetBoxTotal(&m, 0.05, kFingerLength, kFingerThickness, kFingerHeight);
    dBodySetMass(s.finger_body[f], &m);
    s.finger[f] = dCreateBox(s.space, kFingerLength, kFingerThickness, kFingerHeight);
    dGeomSetBody(s.finger[f], s.finger_body[f]);
    s.slide[f] = dJointCreateSlider(s.world, nullptr);
  }
  std::mt19937 rng(1);  // the offsets as gripperlab bench draws them
  std::uniform_real_distribution<double> u(-1, 1);
  int success = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const double dx = k ? 0.003 * u(rng) : 0, dy = k ? 0.003 * u(rng) : 0, dz = k ? 0.005 * u(rng) : 0;
    success += grasp(s, dt, dx, dy, dz) ? 1 : 0;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("grasps=%d success=%d mean_ms_per_grasp=%.3f steps_per_grasp=%ld\n", n, success, n ? ms / n : 0.0,
              std::lround(1.51667 / dt));
  dJointGroupDestroy(s.contacts);
  dGeomTriMeshDataDestroy(mesh);
  dSpaceDestroy(s.space);
  dWorldDestroy(s.world);
  dCloseODE();
  return 0;
}
