#include "runner/detail/cell_runner.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "geometry/errors.hpp"
#include "geometry/finger_mount.hpp"
#include "runner/context.hpp"
#include "runner/design_io.hpp"
#include "runner/detail/cell_keys.hpp"
#include "runner/detail/record_json.hpp"
#include "runner/detail/sweep.hpp"
#include "runner/optimizer.hpp"
#include "sim/parallel.hpp"

namespace glab {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The first floor of `member` its indices break, as "S 0.62 < 0.7 (floor on rotorcap/side)", or "".
std::string floor_broken(const StudyDef& st, const std::string& member, const Indices& x) {
  for (const StudyDef::Floor& f : st.floors) {
    if (f.member != member) continue;
    const double v = f.index == "S" ? x.S.value : f.index == "R" ? x.R.value : f.index == "C" ? x.C.value
                   : f.index == "W" ? x.W.value : f.index == "A" ? x.A.value : f.index == "V" ? x.V
                   : f.index == "zeta" ? x.zeta : x.Q;
    if (v < f.value) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %.4g < %.4g (floor on %s)", f.index.c_str(), v, f.value, member.c_str());
      return buf;
    }
  }
  return "";
}

struct Evaluated {
  std::string key;
  Indices indices;
  bool valid = true;
  std::string invalid_reason;  // the rule an invalid design breaks
};

// One cell's run: its context, its evaluation settings, and the cache.
class CellRunner {
 public:
  // One member of the cell (for a family, each member has a runner of its own) and that member's context key.
  CellRunner(const Experiment& e, const Cell& cell, const Cell::Member& member, const json& context, int threads,
             ResultsDb& db, BatchSummary& summary, BatchProgress& progress, std::size_t& planned_done)
      : cell_(cell), member_(member), context_(context), db_(db), summary_(summary), progress_(progress),
        planned_done_(planned_done) {
    ContextSpec a;
    a.object = member.object->object;
    a.unit = member.object->unit;
    a.task = member.task->task;
    a.scene = member.task->scene;
    a.design.file = cell.design->file;
    a.design.overrides = cell.design->overrides;
    a.grasp = member.task->grasp;
    a.molded = cell.design->molded;
    a.mould_opening = cell.design->mould_opening;
    ctx_ = load_context(a);
    if (!cell.design->molded) ctx_.gripper.design.name = cell.design->name;
    const StudyDef& s = *cell.study;
    es_.grasps = s.grasps;
    es_.seed = s.seed;
    es_.threads = resolve_threads(threads);
    es_.weights = parse_weights(s.weights, Weights{0, 0, 0, 0, 0, 0, 0});
    es_.limits.stress_limit = e.stress_limit;
    es_.limits.max_volume = e.volume_limit_cm3 * 1e-6;
    es_.robustness = s.kind != StudyKind::optimize || es_.weights.R > 0;  // optimising without R skips a quarter of the cost
    es_.keyframes = true;  // the report's filmstrips (results are the same without)
  }

  const LoadedContext& context() const { return ctx_; }
  const EvaluationSettings& settings() const { return es_; }
  std::string member_name() const { return member_.name(); }
  // Counts grasps an evaluation planned but did not simulate (a repeat, an invalid design) as done.
  void skip(std::size_t grasps) { advance(grasps); }

  // What the report draws: the scene's boxes and meshes (stored in the database's meshes table) and the gripper.
  json scene_geometry() {
    const Scene& sc = ctx_.scene;
    auto box = [](const FixedBox& b) { return json{{"size", {b.size.x(), b.size.y(), b.size.z()}}, {"X_WB", pose_to_json(b.X_WB)}}; };
    json j = {{"name", sc.name}, {"table", box(sc.table)}};
    j["target"] = {{"name", sc.target.name}, {"mesh", db_.put_mesh(*sc.target.mesh)}, {"X_WO", pose_to_json(sc.target.X_WO)}};
    j["neighbours"] = json::array();
    for (const SceneObject& n : sc.neighbours)
      j["neighbours"].push_back({{"name", n.name}, {"mesh", db_.put_mesh(*n.mesh)}, {"X_WO", pose_to_json(n.X_WO)}});
    j["obstacles"] = json::array();
    for (const FixedBox& o : sc.obstacles) j["obstacles"].push_back(box(o));
    j["nominal_X_OG"] = pose_to_json(ctx_.nominal_X_OG);
    return j;
  }
  // The design's finger pair, fully open, in the gripper frame, with the gripper body: for pictures of the design;
  // and the mount the fingers are bolted on with, for the design's sheet.
  json fingers(const FingerDesign& d) {
    try {
      Gripper g = ctx_.gripper;
      if (!cell_.design->molded) g.design = d;
      const double opening = g.design.max_opening();
      const FingerPair pair = g.custom_fingers ? g.finger_pair(opening) : make_mounted_pair(g.design, g.body.mount, opening);
      json j = {{"opening", opening}, {"right_G", db_.put_mesh(pair.right_G())}, {"left_G", db_.put_mesh(pair.left_G())},
                {"body_G", db_.put_mesh(g.body_G())}};
      if (!g.custom_fingers && g.body.mount.present()) j["mount"] = mount_to_json(g.body.mount);  // for its sheet
      return j;
    } catch (const InputError&) {
      return json();  // an invalid design has no geometry to draw
    }
  }

  std::string evaluation_key(const FingerDesign& d, const char* kind, std::size_t grasps = 0) const {
    const json j = {{"kind", kind},
                    {"context", context_},
                    {"design", design_key(d)},
                    {"grasps", grasps > 0 ? grasps : es_.grasps},
                    {"seed", es_.seed},
                    {"weights", cell_.study->weights},
                    {"robustness", es_.robustness}};
    return content_hash(j.dump());
  }

  std::string store_invalid(const FingerDesign& d, const std::string& reason) {
    StoredEvaluation s;
    s.key = evaluation_key(d, "invalid");
    if (db_.evaluation(s.key)) return s.key;
    s.design_key = design_key(d);
    s.design = design_parameters(d);
    s.indices = indices_to_json(Indices{});
    s.summary = {{"valid", false}, {"reason", reason}};
    db_.put_evaluation(s, {});
    return s.key;
  }

  // Whether the cell's gripper can carry the design (its stroke, its mount); InputError naming the rule otherwise.
  void check(const FingerDesign& d) const {
    Gripper g = ctx_.gripper;
    g.design = d;
    validate(g);
  }

  // The design's evaluation with `grasps` grasps (0: the study's count), from the database when it holds it.
  Evaluated evaluate(const FingerDesign& d, std::size_t grasp_count = 0) {
    const std::size_t n = grasp_count > 0 ? grasp_count : es_.grasps;
    Evaluated out;
    try {
      check(d);
    } catch (const InputError& err) {
      out.key = store_invalid(d, err.what());
      out.valid = false;
      out.invalid_reason = err.what();
      advance(n);
      return out;
    }
    out.key = evaluation_key(d, "evaluation", n);
    if (const auto stored = db_.evaluation(out.key)) {
      ++summary_.evaluations_cached;
      out.indices = indices_from_json(stored->indices);
      advance(n);
      return out;
    }
    Gripper g = ctx_.gripper;
    g.design = d;
    EvaluationSettings es = es_;
    es.grasps = n;
    const std::size_t base = planned_done_;
    es.progress = [&](std::size_t done, std::size_t) {
      progress_.grasps_done(base + std::min(done, n), summary_.grasps_simulated + done);
    };
    const Evaluation e = evaluate_design(ctx_.scene, g, ctx_.task, es);
    StoredEvaluation s;
    s.key = out.key;
    s.design_key = design_key(d);
    s.design = design_parameters(d);
    s.indices = indices_to_json(e.indices);
    json full = evaluation_to_json(e, false);
    s.summary = {{"valid", true},
                 {"sets", full["sets"]},
                 {"feasibility", full["feasibility"]},
                 {"friction", ctx_.scene.friction.finger_object},
                 {"seed", es_.seed},
                 {"weights", cell_.study->weights}};
    s.seconds = e.wall_s;
    std::vector<StoredGrasp> grasps;
    for (std::size_t i = 0; i < e.records.size(); ++i)
      grasps.push_back(stored_grasp(0, static_cast<int>(i), e.records[i],
                                    {.index = e.targets[i].index, .X_OG = e.targets[i].X_OG}));
    for (std::size_t i = 0; i < e.perturbed.size(); ++i)
      grasps.push_back(stored_grasp(1, static_cast<int>(i), e.perturbed[i],
                                    {.perturbs = e.targets[e.perturbed_of[i]].index, .X_WG = e.perturbed_X_WG[i]}));
    db_.put_evaluation(s, grasps, stored_keyframes(0, e.representatives));
    ++summary_.evaluations_simulated;
    summary_.grasps_simulated += e.records.size() + e.perturbed.size();
    out.indices = indices_from_json(s.indices);  // the stored numbers, so a later cache hit gives the same
    advance(n);
    return out;
  }

  json sweep(std::vector<CellEvaluation>& evaluations) {
    json offsets = study_json(*cell_.study)["offsets"];
    const std::string key = content_hash(json{{"sweep", evaluation_key(ctx_.gripper.design, "sweep")},
                                              {"offsets", offsets}}.dump());
    evaluations.push_back({key, json::object()});
    if (const auto stored = db_.evaluation(key)) {
      ++summary_.evaluations_cached;
      advance(cell_.planned_grasps());
      return stored->indices;
    }
    const auto start = Clock::now();
    const std::size_t base = planned_done_;
    const SweepResult r = run_sweep(ctx_, cell_.study->offsets, es_.threads, [&](std::size_t done, std::size_t) {
      progress_.grasps_done(base + done, summary_.grasps_simulated + done);
    });
    StoredEvaluation s;
    s.key = key;
    s.kind = "sweep";
    s.design_key = design_key(ctx_.gripper.design);
    s.design = design_parameters(ctx_.gripper.design);
    const double n = static_cast<double>(r.offsets.size());
    json classes = json::object();
    for (const auto& [k, v] : r.counts) classes[k] = {{"count", v}, {"share", static_cast<double>(v) / n}};
    s.indices = {{"nominal", {{"outcome", outcome_name(r.records[0].outcome)}, {"class", r.classes[0]}}},
                 {"grasps", r.offsets.size()},
                 {"classes", classes}};
    if (const auto t = first_not_aligned(r))
      s.indices["transition"] = {{"offset", t->offset}, {"class", t->cls}, {"outcome", t->outcome},
                                 {"end_reason", t->end_reason}};
    s.summary = {{"valid", true}, {"offsets", offsets}, {"nominal_X_OG", pose_to_json(ctx_.nominal_X_OG)}};
    s.seconds = since(start);
    std::vector<StoredGrasp> grasps;
    for (std::size_t i = 0; i < r.records.size(); ++i)
      grasps.push_back(stored_grasp(2, static_cast<int>(i), r.records[i],
                                    {.sweep_class = r.classes[i],
                                     .offset = i == 0 ? std::vector<double>{} : r.offsets[i - 1]}));
    db_.put_evaluation(s, grasps, stored_keyframes(2, r.representatives));
    ++summary_.evaluations_simulated;
    summary_.grasps_simulated += r.records.size();
    advance(cell_.planned_grasps());
    return s.indices;
  }

  json optimize(std::vector<CellEvaluation>& evaluations) {
    OptimizerSettings os = optimizer_settings(*cell_.study, es_.grasps);
    os.check = [this](const FingerDesign& d) { check(d); };
    const OptimizationResult r = optimize_design(
        ctx_.gripper.design, os,
        [&](const FingerDesign& d, std::size_t n) {
          DesignScore score = score_of(evaluate(d, n).indices, es_.weights);
          score.infeasible = floor_broken(*cell_.study, member_name(), score.indices);
          return score;
        },
        [&](const Trial& t) {
          if (t.repeat_of >= 0 || !t.valid) advance(t.grasps);
          evaluations.push_back({trial_key(t), trial_label(t)});
        });
    return {{"evaluations", r.trials.size()}, {"start", trial_json(r.best_seed)}, {"best", trial_json(r.best)},
            {"improvement", r.best.Q - r.best_seed.Q}, {"start_fingers", fingers(r.best_seed.design)},
            {"best_fingers", fingers(r.best.design)}};
  }
  // The database key of a trial's evaluation (an invalid design's record, stored once).
  std::string trial_key(const Trial& t) {
    return t.valid ? evaluation_key(t.design, "evaluation", t.grasps) : store_invalid(t.design, t.invalid_reason);
  }

 private:
  void advance(std::size_t grasps) {
    planned_done_ += grasps;
    progress_.grasps_done(planned_done_, summary_.grasps_simulated);
  }
  const Cell& cell_;
  Cell::Member member_;
  json context_;
  ResultsDb& db_;
  BatchSummary& summary_;
  BatchProgress& progress_;
  std::size_t& planned_done_;
  LoadedContext ctx_;
  EvaluationSettings es_;
};

// A family's objective from its members' scores: geomean, min or weighted (runner/experiment.hpp), with the
// interval combined the same way (each combination rises with every member's Q).
double combine(const std::string& how, const std::vector<double>& q, const std::vector<double>& w) {
  double sum_w = 0, acc = how == "min" ? INFINITY : 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (w[i] == 0) continue;
    sum_w += w[i];
    if (how == "min") acc = std::min(acc, q[i]);
    else if (how == "weighted") acc += w[i] * q[i];
    else if (!(q[i] > 0)) return 0;
    else acc += w[i] * std::log(q[i]);
  }
  GLAB_ASSERT(sum_w > 0);
  return how == "min" ? acc : how == "weighted" ? acc / sum_w : std::exp(acc / sum_w);
}

// One design for all of a family's members, under common random numbers; each member's evaluations are its own
// (cached and shared with any single-cell study of that object and task).
json optimize_family(const Cell& c, std::vector<std::unique_ptr<CellRunner>>& runners,
                     std::vector<CellEvaluation>& evaluations) {
  const StudyDef& st = *c.study;
  std::vector<double> weights;
  for (const auto& r : runners) {
    double w = 1;
    for (const auto& [name, v] : st.cell_weights)
      if (name == r->member_name()) w = v;
    weights.push_back(w);
  }
  std::map<std::pair<std::string, std::size_t>, std::vector<double>> member_q;  // design key, grasps -> each Q
  auto evaluate = [&](const FingerDesign& d, std::size_t n) {
    DesignScore out;
    out.accepted = true;
    std::vector<double> q, lo, hi;
    for (const auto& r : runners) {
      const Evaluated x = r->evaluate(d, n);
      const DesignScore m = score_of(x.indices, r->settings().weights);
      if (!x.valid && out.infeasible.empty()) out.infeasible = r->member_name() + ": " + x.invalid_reason;
      if (out.infeasible.empty()) out.infeasible = floor_broken(st, r->member_name(), x.indices);
      out.accepted = out.accepted && m.accepted;
      q.push_back(m.Q);
      lo.push_back(m.Q_low);
      hi.push_back(m.Q_high);
    }
    member_q[{design_key(d), n}] = q;
    out.Q = combine(st.combine, q, weights);
    out.Q_low = combine(st.combine, lo, weights);
    out.Q_high = combine(st.combine, hi, weights);
    return out;
  };
  OptimizerSettings os = optimizer_settings(st, runners.front()->settings().grasps);
  os.check = [&](const FingerDesign& d) {  // every member's gripper must carry the one design
    for (const auto& r : runners) {
      try {
        r->check(d);
      } catch (const InputError& e) {
        throw InputError(r->member_name() + ": " + e.what());
      }
    }
  };
  const OptimizationResult r = optimize_design(runners.front()->context().gripper.design, os, evaluate,
      [&](const Trial& t) {
        const auto q = member_q.find({design_key(t.design), t.grasps});
        for (std::size_t i = 0; i < runners.size(); ++i) {
          if (t.repeat_of >= 0 || !t.valid) runners[i]->skip(t.grasps);
          json label = trial_label(t);
          label["member"] = runners[i]->member_name();
          if (q != member_q.end()) label["member_Q"] = q->second[i];
          evaluations.push_back({runners[i]->trial_key(t), label});
        }
      });
  json members = json::array();
  for (std::size_t i = 0; i < runners.size(); ++i) {
    // From the database: both were evaluated with the full count during the run.
    const Evaluated best = runners[i]->evaluate(r.best.design), start = runners[i]->evaluate(r.best_seed.design);
    members.push_back({{"name", runners[i]->member_name()}, {"weight", weights[i]},
                       {"best", indices_to_json(best.indices)}, {"start", indices_to_json(start.indices)}});
  }
  return {{"family", true}, {"combine", st.combine}, {"members", members},
          {"evaluations", r.trials.size()}, {"start", trial_json(r.best_seed)}, {"best", trial_json(r.best)},
          {"improvement", r.best.Q - r.best_seed.Q}, {"start_fingers", runners.front()->fingers(r.best_seed.design)},
          {"best_fingers", runners.front()->fingers(r.best.design)}};
}

}  // namespace

StoredCell run_cell(const Experiment& e, const Cell& c, const std::string& key, const json& context, int threads,
                    ResultsDb& db, BatchSummary& summary, BatchProgress& progress, std::size_t& planned_done) {
  const auto start = Clock::now();
  std::vector<std::unique_ptr<CellRunner>> runners;  // one per member (a family), or the cell's own
  if (c.members.empty())
    runners.push_back(std::make_unique<CellRunner>(e, c, Cell::Member{c.object, c.task}, context, threads, db, summary,
                                                   progress, planned_done));
  for (std::size_t i = 0; i < c.members.size(); ++i)
    runners.push_back(std::make_unique<CellRunner>(e, c, c.members[i], context["members"][i], threads, db, summary,
                                                   progress, planned_done));
  CellRunner& runner = *runners.front();
  StoredCell sc;
  sc.key = key;
  sc.experiment = e.name;
  sc.ordinal = c.ordinal;
  sc.kind = c.study->kind;
  sc.study = c.study->name;
  sc.object = c.object_name();
  sc.task = c.task_name();
  sc.design = c.design->name;
  sc.definition = {{"study", study_json(*c.study)}, {"context", context},
                   {"design", design_to_json(runner.context().gripper.design)}, {"scene", runner.scene_geometry()},
                   {"fingers", runner.fingers(runner.context().gripper.design)}};
  std::vector<CellEvaluation> evaluations;
  const StudyDef& s = *c.study;
  if (s.kind == StudyKind::evaluate) {
    const Evaluated x = runner.evaluate(runner.context().gripper.design);
    evaluations.push_back({x.key, json::object()});
    sc.result = {{"Q", x.indices.Q}, {"valid", x.valid}};
  } else if (is_slice(s.kind)) {
    const ParameterInfo* p1 = find_finger_parameter(s.first.param);
    const ParameterInfo* p2 = s.kind == StudyKind::slice2d ? find_finger_parameter(s.second.param) : nullptr;
    const std::vector<double> v1 = axis_values(s.first), v2 = p2 ? axis_values(s.second) : std::vector<double>{0};
    json best;
    double best_q = -1;
    std::size_t invalid = 0;
    std::string first_invalid;
    for (double a : v1)
      for (double b : v2) {
        FingerDesign d = runner.context().gripper.design;
        set_user_value(d, *p1, a);
        json label = {{s.first.param, a}};
        if (p2) {
          set_user_value(d, *p2, b);
          label[s.second.param] = b;
        }
        const Evaluated x = runner.evaluate(d);
        label["valid"] = x.valid;
        if (!x.valid && invalid++ == 0) first_invalid = x.invalid_reason;
        if (x.indices.Q > best_q) {
          best_q = x.indices.Q;
          best = label;
        }
        evaluations.push_back({x.key, label});
      }
    sc.result = {{"points", evaluations.size()}, {"best", best}, {"best_Q", best_q}, {"invalid_points", invalid}};
    // Points past a parameter's valid range are stored, as the landscape's Q = 0, but never silently.
    if (invalid)
      progress.warn("warning: " + c.label() + ": " + std::to_string(invalid) + " of " +
                    std::to_string(evaluations.size()) + " slice points are not valid designs and score Q = 0 (the "
                    "first: " + first_invalid + ")");
  } else if (s.kind == StudyKind::sweep) {
    for (const std::string& w : nominal_clearance_warnings(runner.context())) progress.warn("warning: " + c.label() + ": " + w);
    sc.result = runner.sweep(evaluations);
  } else if (s.kind == StudyKind::optimize && s.family()) {
    sc.result = optimize_family(c, runners, evaluations);
  } else if (s.kind == StudyKind::optimize) {
    sc.result = runner.optimize(evaluations);
  }
  if (s.kind == StudyKind::optimize && !sc.result["best"].value("valid", true))
    progress.warn("warning: " + c.label() + ": no design it evaluated is valid (the best's: " +
                  sc.result["best"].value("invalid_reason", std::string()) + "); widen or move the bounds");
  sc.seconds = since(start);
  db.put_cell(sc, evaluations);
  return sc;
}

}  // namespace glab
