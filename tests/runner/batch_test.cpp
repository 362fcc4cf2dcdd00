// The experiment runner on small experiments of a few grasps: what a cell's key holds, the stored grasps recompute the
// stored indices, optimisations past the gripper's limits, the checks before anything runs. batch_e2e_test.cpp has the
// promises over a whole experiment.
#include "runner/batch.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <thread>
#include <tuple>
#include <cmath>

#include "../results/schema3.hpp"
#include "../test_support.hpp"
#include "batch_support.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/shapes.hpp"
#include "report/html_report.hpp"
#include "results/results_db.hpp"
#include "runner/design_sheets.hpp"
#include "runner/detail/record_json.hpp"

namespace glab {
namespace {

using nlohmann::json;
using test::digest;
using test::run;
using test::small_experiment;
using test::write_experiment;


// A scene file names a neighbour's mesh by path: the cell's key holds that mesh's bytes, not only the scene's text.
TEST(Batch, ChangingAMeshAScenePointsToRerunsItsCells) {
  const auto dir = test::temp_dir();
  save_stl(make_box(Eigen::Vector3d(0.03, 0.03, 0.03)), dir / "neighbour.stl");
  std::ofstream(dir / "scene.yaml") << "neighbours:\n  - {object: " << (dir / "neighbour.stl").string()
                                    << ", pose: {position: [0.2, 0.2, 0.015], rpy: [0, 0, 0]}}\n";
  const std::string text = "name: scene-mesh\ngrasps: 2\nweights: S=1\nobjects: {cyl: {object: cylinder}}\n"
                           "tasks: {side: {task: side, scene: scene.yaml}}\ndesigns: {flat: {}}\n"
                           "studies: [{kind: evaluate}]\n";
  const BatchSummary first = run(write_experiment(dir, text), dir / "out");
  ASSERT_EQ(first.cells_done, 1u) << (first.failures.empty() ? "" : first.failures[0]);
  EXPECT_EQ(run(write_experiment(dir, text), dir / "out").cells_cached, 1u);  // nothing changed: served
  save_stl(make_box(Eigen::Vector3d(0.03, 0.03, 0.04)), dir / "neighbour.stl");  // same scene text, new mesh bytes
  const BatchSummary changed = run(write_experiment(dir, text), dir / "out");
  EXPECT_EQ(changed.cells_cached, 0u);
  EXPECT_EQ(changed.cells_done, 1u);
}

// A gripper body given as a mesh (in mm, as CAD exports it) runs end to end: planning, simulation and the report's
// pictures all use it, it is stored for the pictures, and its bytes are part of the cache key.
TEST(Batch, AMeshBodyRunsEndToEndAndIsACacheInput) {
  const auto dir = test::temp_dir();
  TriangleMesh housing = make_box(Eigen::Vector3d(90, 60, 40));  // mm, behind the jaws' mounting plane
  for (Eigen::Vector3d& v : housing.vertices) v.z() -= 20;
  save_stl(housing, dir / "housing.stl");
  std::ofstream(dir / "scene.yaml") << "gripper:\n  body: {mesh: " << (dir / "housing.stl").string()
                                    << ", unit: mm}\n  max_stroke: 0.06\n";
  const std::string text = "name: mesh-body\ngrasps: 3\nweights: S=1\nobjects: {cyl: {object: cylinder}}\n"
                           "tasks: {side: {task: side, scene: scene.yaml}}\ndesigns: {flat: {}}\n"
                           "studies: [{kind: evaluate}]\n";
  const BatchSummary first = run(write_experiment(dir, text), dir / "out");
  ASSERT_EQ(first.cells_done, 1u) << (first.failures.empty() ? "" : first.failures[0]);
  const ResultsDb db(results_path(dir / "out"), true);
  const auto cell = db.cell(db.experiment_cells("mesh-body").at(0));
  ASSERT_TRUE(cell.has_value());
  const auto body = db.mesh(cell->definition["fingers"]["body_G"]);
  ASSERT_TRUE(body.has_value());
  // Stored in G: 90 x 60 x 40 mm in metres, its front face on the fingers' base plane (length - tcp_offset back).
  const Eigen::AlignedBox3d b = body->bounding_box();
  EXPECT_NEAR(b.max().x() - b.min().x(), 0.09, 1e-9);
  EXPECT_NEAR(b.max().z(), -(0.1 - 0.025), 1e-9);
  EXPECT_NEAR(b.min().z(), -(0.1 - 0.025) - 0.04, 1e-9);
  write_report(db, "mesh-body", dir / "report.html");
  std::ifstream in(dir / "report.html");
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);
  TriangleMesh deeper = make_box(Eigen::Vector3d(90, 60, 41));  // same scene text, new body bytes
  for (Eigen::Vector3d& v : deeper.vertices) v.z() -= 20.5;        // still behind the mounting plane
  save_stl(deeper, dir / "housing.stl");
  const BatchSummary changed = run(write_experiment(dir, text), dir / "out");
  EXPECT_EQ(changed.cells_cached, 0u);
  EXPECT_EQ(changed.cells_done, 1u);
  // A design asking more stroke than the body's jaws travel is refused before anything runs, naming both.
  std::string wide = text;
  wide.replace(wide.find("flat: {}"), 8, "flat: {set: {stroke: 0.08}}");
  const std::string err = test::error_of([&] { run(write_experiment(dir, wide), dir / "out2"); });
  EXPECT_NE(err.find("task 'side': design 'flat': stroke 0.08 m exceeds the jaw travel of the gripper body ("),
            std::string::npos) << err;
  EXPECT_NE(err.find("max_stroke 0.06 m); rule: stroke <= max_stroke"), std::string::npos) << err;
}

// The report's design sheet of a design run on a gripper with a mount (the shipped example gripper: a 44 x 35 x 6 mm
// plate, two 4.5 mm holes) draws that mount, lists the design's indices with their intervals beside it, and shows
// the success space of its sweep.
TEST(Batch, TheReportsSheetOfADesignHasTheGrippersMountAndItsIndices) {
  const auto dir = test::temp_dir();
  const std::string text = "name: mounted\ngrasps: 3\nweights: S=1\nobjects: {cyl: {object: cylinder}}\n"
                           "tasks: {top: {task: top, scene: " + std::string(GRIPPERLAB_SOURCE_DIR) +
                           "/experiments/scenes/table-example-gripper.yaml}}\ndesigns: {flat: {}}\n"
                           "studies: [{kind: evaluate}, {kind: sweep, name: x, offsets: {x: [0, 0.004, 0.002]}}]\n";
  const BatchSummary first = run(write_experiment(dir, text), dir / "out");
  ASSERT_EQ(first.cells_done, 2u) << (first.failures.empty() ? "" : first.failures[0]);
  const ResultsDb db(results_path(dir / "out"), true);
  ReportOptions options;
  options.sheets = design_sheets(db, "mounted");
  ASSERT_EQ(options.sheets.size(), 1u);
  EXPECT_DOUBLE_EQ(options.sheets[0].mount.thickness, 0.006);
  EXPECT_EQ(options.sheets[0].mount.holes.size(), 2u);
  options.draw = false;
  write_report(db, "mounted", dir / "report.html", options);
  std::ifstream in(dir / "mounted-sheets" / "flat.html");
  const std::string sheet(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(sheet.find("plate 44.0 × 35.0 × 6.0 mm; 2 holes ⌀4.50 mm"), std::string::npos) << sheet.substr(0, 400);
  EXPECT_NE(sheet.find("cyl, task top</td><td title=\"95% interval, n="), std::string::npos);
  EXPECT_NE(sheet.find("results digest " + db.results_digest()), std::string::npos);
  EXPECT_NE(sheet.find("<figcaption>Success space: "), std::string::npos);
  EXPECT_NE(sheet.find("x offset (mm)"), std::string::npos);
  std::ifstream report_in(dir / "report.html");
  const std::string report(std::istreambuf_iterator<char>(report_in), {});
  EXPECT_NE(report.find("<a href=\"mounted-sheets/flat.html\">design sheet</a>"), std::string::npos);
}

TEST(Batch, StoredGraspsRecomputeTheStoredIndices) {
  const auto dir = test::temp_dir();
  std::string text = small_experiment();
  text = text.substr(0, text.find("  - {kind: slice"));  // the evaluate study only
  text.replace(text.find("grasps: 3"), 9, "grasps: 8");
  run(write_experiment(dir, text), dir / "out", 2);
  // The same results as a schema-3 database (records as JSON text), migrated: the indices recomputed from its
  // grasps are the same to the bit.
  const auto old = dir / "schema3.sqlite";
  test::write_schema3_copy(results_path(dir / "out"), old);
  { ResultsDb migrate(old); }
  auto recompute = [](const ResultsDb& db) {
    std::vector<std::pair<Indices, Indices>> v;  // recomputed, stored
    for (const std::string& key : db.experiment_cells("small"))
      for (const CellEvaluation& ce : db.cell_evaluations(key)) {
        const auto e = db.evaluation(ce.evaluation);
        EXPECT_TRUE(e.has_value());
        IndexInputs in;
        for (const StoredGrasp& g : db.grasps(ce.evaluation))
          (g.round == 0 ? in.grasps : in.perturbed).push_back(record_from_json(g.record));
        in.filtered_samples = e->indices["filtered_samples"];
        in.friction = e->summary["friction"];
        in.V = e->indices["V"];
        in.zeta = e->indices["zeta"];
        in.seed = e->summary["seed"];
        in.alignment.seed = in.seed;
        v.emplace_back(compute_indices(in, parse_weights("S=1,W=1", Weights{0, 0, 0, 0, 0, 0, 0})),
                       indices_from_json(e->indices));
      }
    return v;
  };
  const auto fresh = recompute(ResultsDb(results_path(dir / "out"), true));
  const auto migrated = recompute(ResultsDb(old, true));
  ASSERT_EQ(fresh.size(), 2u);
  ASSERT_EQ(migrated.size(), fresh.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const auto& [x, stored] = fresh[i];
    EXPECT_GT(x.outcomes.total(), 0u);
    EXPECT_EQ(x.outcomes.success, stored.outcomes.success);
    EXPECT_EQ(x.perturbed_outcomes.success, stored.perturbed_outcomes.success);
    const Indices& m = migrated[i].first;
    for (const auto& [a, b, c] : {std::tuple{x.S, stored.S, m.S}, {x.R, stored.R, m.R}, {x.C, stored.C, m.C},
                                  {x.W, stored.W, m.W}, {x.A, stored.A, m.A}}) {
      EXPECT_EQ(a.n, b.n);
      // Poses are stored as quaternions, so alignment may differ in the last bits; counts are exact.
      EXPECT_NEAR(a.value, b.value, 1e-9);
      EXPECT_NEAR(a.low, b.low, 1e-9);
      EXPECT_NEAR(a.high, b.high, 1e-9);
      EXPECT_EQ(c.value, a.value);  // from the migrated records, to the bit
      EXPECT_EQ(c.low, a.low);
      EXPECT_EQ(c.high, a.high);
    }
    EXPECT_NEAR(x.Q, stored.Q, 1e-9);
    EXPECT_EQ(m.Q, x.Q);
  }
}

// An optimize study whose search leaves the gripper's limits (stroke above its 30 mm travel): those designs are
// stored as invalid (Q 0, marked), the database reads back whole (its export names every evaluation the cell does),
// and a second run reads the cell back.
TEST(Batch, AnOptimisationPastTheGrippersLimitsStoresThoseDesignsAsInvalid) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "gripper.yaml") << "max_stroke: 0.03\n";
  std::ofstream(dir / "scene.yaml") << "gripper: gripper.yaml\n";
  const std::string text = R"(name: limits
grasps: 2
weights: S=1
objects: {cyl: {object: cylinder}}
tasks: {side: {task: side, scene: scene.yaml}}
designs: {short: {set: {stroke: 0.02}}}
studies:
  - {kind: optimize, params: [stroke], seed_designs: 4, max_evaluations: 3}
)";
  const Experiment exp = write_experiment(dir, text);
  const BatchSummary r = run(exp, dir / "out", 2);
  EXPECT_EQ(r.cells_failed, 0u) << (r.failures.empty() ? "" : r.failures[0]);
  const ResultsDb db(results_path(dir / "out"), true);
  const auto cell = db.cell(db.experiment_cells("limits")[0]);
  ASSERT_TRUE(cell.has_value());
  std::size_t invalid = 0;
  for (const CellEvaluation& ce : db.cell_evaluations(cell->key)) {
    const auto e = db.evaluation(ce.evaluation);
    ASSERT_TRUE(e.has_value()) << ce.evaluation;  // every evaluation the cell names is there
    if (!ce.label["valid"].get<bool>()) {
      ++invalid;
      EXPECT_NE(e->summary["reason"].get<std::string>().find("max_stroke 0.03"), std::string::npos) << e->summary;
    }
  }
  EXPECT_GT(invalid, 0u);
  EXPECT_TRUE(cell->result["best"]["valid"].get<bool>());
  EXPECT_NO_THROW(db.export_csv(dir / "csv"));
  const BatchSummary again = run(exp, dir / "out", 2);
  EXPECT_EQ(again.cells_cached, 1u);
}

// One design for a part family: the objective is the weighted geometric mean of each member's stored Q (recomputed
// here from the members' own evaluations), a floor (W >= 0.2 on the box) makes a design infeasible (Q 0, marked), and
// the members' evaluations are the cache's: a single-cell study of one member with the same seed reuses the family's
// seeds.
TEST(Batch, AFamilyOptimisesOneDesignForEveryMemberFromTheirOwnEvaluations) {
  const auto dir = test::temp_dir();
  const std::string text = R"(name: family
grasps: 2
weights: S=1,W=1
stress_limit: 25e6
objects:
  cyl: {object: cylinder}
  box: {object: box}
tasks:
  side: {task: side}
designs:
  flat: {}
studies:
  - {kind: optimize, name: family, params: [cut_depth, cut_angle], seed_designs: 2, max_evaluations: 2,
     combine: geomean, cell_weights: {cyl/side: 2}, floors: {box/side: {W: 0.2}}}
  - {kind: optimize, name: alone, objects: [cyl], params: [cut_depth, cut_angle], seed_designs: 2, max_evaluations: 2}
)";
  const BatchSummary r = run(write_experiment(dir, text), dir / "out", 2);
  ASSERT_EQ(r.cells, 2u);  // the family, and the single study of cyl
  EXPECT_EQ(r.cells_failed, 0u) << (r.failures.empty() ? "" : r.failures[0]);
  EXPECT_GE(r.evaluations_cached, 2u);  // the single study's two seeds were the family's
  const ResultsDb db(results_path(dir / "out"), true);
  const auto family = db.cell(db.experiment_cells("family")[0]);
  ASSERT_TRUE(family.has_value());
  EXPECT_EQ(family->object, "cyl+box");
  EXPECT_EQ(family->result["members"].size(), 2u);
  std::map<int, std::map<std::string, json>> trials;  // number -> member -> (label, member indices)
  for (const CellEvaluation& ce : db.cell_evaluations(family->key)) {
    const auto e = db.evaluation(ce.evaluation);
    ASSERT_TRUE(e.has_value());
    trials[ce.label["number"].get<int>()][ce.label["member"].get<std::string>()] = {{"label", ce.label},
                                                                                   {"indices", e->indices}};
  }
  ASSERT_GE(trials.size(), 3u);
  std::size_t infeasible = 0;
  for (const auto& [number, members] : trials) {
    ASSERT_EQ(members.size(), 2u);
    const json& label = members.at("cyl/side")["label"];
    if (!label["valid"].get<bool>()) continue;
    const double q_cyl = members.at("cyl/side")["indices"]["Q"], q_box = members.at("box/side")["indices"]["Q"];
    const double w_box = members.at("box/side")["indices"]["W"]["value"];
    if (w_box < 0.2) {
      ++infeasible;
      EXPECT_EQ(label["Q"].get<double>(), 0.0);
      EXPECT_NE(label.value("infeasible", "").find("(floor on box/side)"), std::string::npos) << label.dump();
    } else {
      EXPECT_FALSE(label.contains("infeasible")) << label.dump();
      EXPECT_NEAR(label["Q"].get<double>(), std::cbrt(q_cyl * q_cyl * q_box), 1e-12) << number;  // weights 2 and 1
    }
  }
  EXPECT_GE(infeasible, 1u);  // these seeds and grasps give designs on both sides of the floor
  EXPECT_GT(family->result["best"]["Q"].get<double>(), 0.0);
  // The report draws the family: its members' radars and the compromise against the single-cell optimum.
  write_report(db, "family", dir / "report.html");
  std::ifstream html(dir / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(page.find("One design for cyl/side, box/side"), std::string::npos);
  EXPECT_NE(page.find("optimised alone"), std::string::npos);
}

// An object or scene a cell would fail on is an input error of the experiment, found before anything runs: one line
// naming the files, and no results folder made. Before, each surfaced as failed cells, exit 1, one line per cell.
TEST(Batch, ObjectsAndScenesAreCheckedBeforeAnythingRuns) {
  const auto dir = test::temp_dir();
  {
    std::ofstream stl(dir / "open.stl");  // one triangle: no solid
    stl << "solid open\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
           "endfacet\nendsolid open\n";
  }
  std::ofstream(dir / "crowded.yaml") << "neighbours:\n  - {offset: [0.01, 0, 0]}\n";
  std::string text = small_experiment();
  text = text.substr(0, text.find("  - {kind: slice"));
  std::string open = text;
  open.replace(open.find("  cyl: {object: cylinder}"), 25, "  cyl: {object: cylinder}\n  sheet: {object: open.stl}");
  std::string message = test::error_of([&] { run(write_experiment(dir, open), dir / "out"); });
  EXPECT_NE(message.find("small.yaml: object 'sheet': object " + (dir / "open.stl").string() +
                         ": the mesh encloses 0 m^3"), std::string::npos) << message;  // capped: a sheet
  std::string crowded = text;
  crowded.replace(crowded.find("  side: {task: side}"), 20, "  side: {task: side, scene: crowded.yaml}");
  message = test::error_of([&] { run(write_experiment(dir, crowded), dir / "out"); });
  EXPECT_NE(message.find("small.yaml: task 'side' on object 'cyl': " + (dir / "crowded.yaml").string() +
                         ": target cylinder and neighbour 1 cylinder (neighbour) overlap by"), std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// A slice past a parameter's valid range stores those points as invalid (Q = 0), and counts them in the cell.
TEST(Batch, SlicePointsPastTheValidRangeAreCounted) {
  const auto dir = test::temp_dir();
  std::string text = small_experiment();
  text = text.substr(0, text.find("  - {kind: evaluate}")) +
         "  - {kind: slice, designs: [cut], param: cut_depth, from: -0.01, to: 0.01, steps: 3}\n";
  const BatchSummary s = run(write_experiment(dir, text), dir / "out");
  ASSERT_EQ(s.cells_done, 1u);
  const ResultsDb db(results_path(dir / "out"), true);
  const auto cell = db.cell(db.experiment_cells("small").at(0));
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(cell->result["points"].get<int>(), 3);
  EXPECT_EQ(cell->result["invalid_points"].get<int>(), 1);  // cut_depth = -0.01; 0 and 0.01 are valid
}

// Two files of one experiment name in one folder: the second would replace the first's record. An edited file, the
// same path, is the same experiment.
TEST(Batch, ADifferentExperimentOfTheSameNameInOneFolderIsRefused) {
  const auto dir = test::temp_dir();
  std::string text = small_experiment();
  text = text.substr(0, text.find("  - {kind: slice"));
  ASSERT_EQ(run(write_experiment(dir, text), dir / "out").cells_done, 2u);
  std::filesystem::create_directories(dir / "other");
  std::string other = text;
  other.replace(other.find("grasps: 3"), 9, "grasps: 2");
  std::ofstream(dir / "other" / "small.yaml") << other;
  const std::string message = test::error_of([&] { run(load_experiment(dir / "other" / "small.yaml"), dir / "out"); });
  EXPECT_NE(message.find("holds experiment 'small' from " + (dir / "small.yaml").string() + "; " +
                         (dir / "other" / "small.yaml").string() + " is a different experiment of that name"),
            std::string::npos) << message;
  EXPECT_EQ(run(write_experiment(dir, other), dir / "out").cells_done, 2u);  // the first file, edited
}

}  // namespace
}  // namespace glab
