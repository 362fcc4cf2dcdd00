// The results database: round trips, no doubling, digests that see results and not timings, merging, bad files.
#include "results/results_db.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <thread>

#include "../test_support.hpp"
#include "schema3.hpp"

namespace glab {
namespace {

StoredEvaluation evaluation(const std::string& key, double q) {
  StoredEvaluation e;
  e.key = key;
  e.design_key = "d-" + key;
  e.design = {{"length", 0.1}, {"cut_angle", 90.0}};
  e.indices = {{"Q", q}, {"S", {{"value", 0.1 + 0.2}, {"low", 1e-17}, {"high", 0.7}, {"n", 10}}}};
  e.summary = {{"valid", true}};
  e.seconds = 1.5;
  return e;
}

std::vector<StoredGrasp> grasps(int n) {
  std::vector<StoredGrasp> g;
  for (int i = 0; i < n; ++i) g.push_back({0, i, "success", {{"index", i}, {"slip_m", 1.0 / 3 * i}}, 10.0 + i});
  return g;
}

StoredCell cell(const std::string& key, int ordinal) {
  StoredCell c;
  c.key = key;
  c.experiment = "x";
  c.ordinal = ordinal;
  c.kind = StudyKind::evaluate;
  c.study = "evaluate";
  c.object = "cyl";
  c.task = "side";
  c.design = "flat";
  c.definition = {{"seed", 1}};
  c.result = {{"Q", 0.25}};
  return c;
}

TEST(ResultsDb, StoresAndReadsBackExactly) {
  const auto dir = test::temp_dir();
  {
    ResultsDb db(dir / "r.sqlite");
    db.put_experiment("x", "name: x\n", {"c1", "c2"});
    db.put_evaluation(evaluation("e1", 0.1 + 0.2), grasps(3));
    db.put_cell(cell("c1", 0), {{"e1", {{"cut_depth", 0.01}}}});
  }
  const ResultsDb db(dir / "r.sqlite", true);
  EXPECT_EQ(db.experiment_cells("x"), (std::vector<std::string>{"c1", "c2"}));
  const auto e = db.evaluation("e1");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->indices["Q"].get<double>(), 0.1 + 0.2);  // bit for bit, not to a printed precision
  EXPECT_EQ(e->indices["S"]["low"].get<double>(), 1e-17);
  EXPECT_EQ(e->design["cut_angle"].get<double>(), 90.0);
  const auto g = db.grasps("e1");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[2].record["slip_m"].get<double>(), 1.0 / 3 * 2);
  EXPECT_EQ(g[2].wall_ms, 12.0);
  EXPECT_FALSE(db.evaluation("e2").has_value());
  ASSERT_TRUE(db.cell("c1").has_value());
  EXPECT_FALSE(db.cell("c2").has_value());
  EXPECT_EQ(db.cell_evaluations("c1").at(0).label["cut_depth"].get<double>(), 0.01);
}

TEST(ResultsDb, WritingTheSameKeysAgainDoublesNothing) {
  const auto dir = test::temp_dir();
  ResultsDb db(dir / "r.sqlite");
  db.put_evaluation(evaluation("e1", 0.5), grasps(3));
  const std::string digest = db.results_digest();
  db.put_evaluation(evaluation("e1", 0.5), grasps(3));
  EXPECT_EQ(db.grasps("e1").size(), 3u);
  EXPECT_EQ(db.results_digest(), digest);
}

TEST(ResultsDb, DigestSeesResultsButNotTimings) {
  const auto dir = test::temp_dir();
  ResultsDb a(dir / "a.sqlite"), b(dir / "b.sqlite"), c(dir / "c.sqlite");
  StoredEvaluation slow = evaluation("e1", 0.5);
  slow.seconds = 99;
  auto slow_grasps = grasps(3);
  for (auto& g : slow_grasps) g.wall_ms *= 7;
  a.put_evaluation(evaluation("e1", 0.5), grasps(3));
  b.put_evaluation(slow, slow_grasps);
  c.put_evaluation(evaluation("e1", std::nextafter(0.5, 1.0)), grasps(3));  // one ulp of Q
  EXPECT_EQ(a.results_digest(), b.results_digest());
  EXPECT_NE(a.results_digest(), c.results_digest());
}

TEST(ResultsDb, MergeOfPartsEqualsTheWhole) {
  const auto dir = test::temp_dir();
  ResultsDb whole(dir / "whole.sqlite");
  {
    ResultsDb p1(dir / "p1.sqlite"), p2(dir / "p2.sqlite");
    for (ResultsDb* db : {&whole, &p1, &p2}) db->put_experiment("x", "name: x\n", {"c1", "c2"});
    for (ResultsDb* db : {&whole, &p1}) {
      db->put_evaluation(evaluation("e1", 0.25), grasps(2));
      db->put_cell(cell("c1", 0), {{"e1", {}}});
    }
    for (ResultsDb* db : {&whole, &p2}) {
      db->put_evaluation(evaluation("e2", 0.75), grasps(4));
      db->put_cell(cell("c2", 1), {{"e2", {}}});
    }
  }
  ResultsDb merged(dir / "merged.sqlite");
  merged.merge_from(dir / "p2.sqlite");
  merged.merge_from(dir / "p1.sqlite");
  merged.merge_from(dir / "p1.sqlite");  // twice: still no doubles
  EXPECT_EQ(merged.results_digest(), whole.results_digest());
  EXPECT_EQ(merged.grasps("e1").size(), 2u);
  EXPECT_EQ(merged.experiment_cells("x").size(), 2u);
}

TEST(ResultsDb, ExportWritesOneRowPerEvaluationAndPerGrasp) {
  const auto dir = test::temp_dir();
  ResultsDb db(dir / "r.sqlite");
  StoredEvaluation e = evaluation("e1", 0.5);
  nlohmann::json interval = {{"value", 0.5}, {"low", 0.25}, {"high", 0.75}, {"n", 4}};
  e.indices = {{"S", interval}, {"R", interval}, {"C", interval}, {"W", interval}, {"A", interval}, {"V", 1.0},
               {"zeta", 1.0}, {"Q", 0.5},
               {"outcomes", {{"success", 2}, {"missed", 1}, {"dropped", 1}, {"slipped", 0}, {"collision", 0},
                             {"interference", 0}, {"unstable", 0}}}};
  nlohmann::json pose = {{"position", {0, 0, 0}}, {"quaternion_wxyz", {1, 0, 0, 0}}};
  std::vector<StoredGrasp> g;
  for (int i = 0; i < 4; ++i)
    g.push_back({0, i, "success",
                 {{"index", i}, {"outcome", "success"}, {"end_reason", "held, \"fine\""}, {"X_GO_before", pose},
                  {"X_GO_after", pose}, {"interference", 0.0}, {"slip_m", 0.0}, {"wrench_epsilon", 0.1},
                  {"wrench_volume", 0.2}, {"sim_time_s", 1.0}, {"steps", 100}},
                 1.0});
  db.put_evaluation(e, g);
  db.put_cell(cell("c1", 0), {{"e1", {{"cut_depth", 0.01}}}});
  db.export_csv(dir / "csv");
  auto lines = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> v;
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  const auto ev = lines(dir / "csv/evaluations.csv"), gr = lines(dir / "csv/grasps.csv");
  ASSERT_EQ(ev.size(), 2u);
  ASSERT_EQ(gr.size(), 5u);
  auto columns = [](const std::string& l) {
    std::size_t n = 1;
    bool quoted = false;
    for (char c : l) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  EXPECT_EQ(columns(ev[1]), columns(ev[0]));
  EXPECT_EQ(columns(gr[1]), columns(gr[0]));
  EXPECT_NE(ev[1].find(",0.5,0.25,0.75,4,"), std::string::npos) << ev[1];
  EXPECT_NE(gr[1].find("\"held, \"\"fine\"\"\""), std::string::npos) << gr[1];
  // Every row names its cell, and a slice point carries its value: no join on hashes needed.
  EXPECT_EQ(ev[0].rfind("experiment,name,study,object,task,design,kind,ordinal,point_cut_depth,", 0), 0u) << ev[0];
  EXPECT_EQ(ev[1].rfind("x,evaluate/cyl/side/flat,evaluate,cyl,side,flat,evaluate,0,0.01,", 0), 0u) << ev[1];
  for (std::size_t i = 1; i < gr.size(); ++i)
    EXPECT_EQ(gr[i].rfind("x,evaluate/cyl/side/flat,evaluate,cyl,side,flat,evaluate,0,", 0), 0u) << gr[i];
}

// A sweep's grasps carry their offsets in the experiment file's units, one column per axis, 0 for the nominal grasp.
TEST(ResultsDb, ExportGivesEachSweepGraspItsOffset) {
  const auto dir = test::temp_dir();
  ResultsDb db(dir / "r.sqlite");
  StoredEvaluation e = evaluation("s1", 0);
  e.kind = "sweep";
  e.indices = {{"classes", {{"aligned", {{"count", 1}, {"share", 0.5}}}, {"missed", {{"count", 1}, {"share", 0.5}}}}}};
  e.summary = {{"valid", true}, {"offsets", {{{"axis", "x"}}, {{"axis", "roll"}}}}};
  nlohmann::json pose = {{"position", {0, 0, 0}}, {"quaternion_wxyz", {1, 0, 0, 0}}};
  nlohmann::json rec = {{"X_GO_before", pose}, {"X_GO_after", pose}, {"interference", 0.0}, {"slip_m", 0.0},
                        {"wrench_epsilon", 0.0}, {"wrench_volume", 0.0}, {"sim_time_s", 1.0}, {"steps", 1}};
  std::vector<StoredGrasp> g;
  for (const nlohmann::json& offset : {nlohmann::json::array(), nlohmann::json{0.002, 15.0}, nlohmann::json{-0.004, 30.0}}) {
    nlohmann::json r = rec;
    r["offset"] = offset;
    g.push_back({2, static_cast<int>(g.size()), "success", r, 1.0});
  }
  db.put_evaluation(e, g);
  StoredCell c = cell("c1", 0);
  c.kind = StudyKind::sweep;
  c.study = "space";
  db.put_cell(c, {{"s1", nlohmann::json::object()}});
  db.export_csv(dir / "csv");
  std::ifstream in(dir / "csv/grasps.csv");
  std::vector<std::string> rows;
  for (std::string l; std::getline(in, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("experiment,name,study,object,task,design,kind,ordinal,offset_x_m,offset_roll_deg,cell,", 0), 0u)
      << rows[0];
  EXPECT_EQ(rows[1].rfind("x,space/cyl/side/flat,space,cyl,side,flat,sweep,0,0,0,c1,s1,2,0,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("x,space/cyl/side/flat,space,cyl,side,flat,sweep,0,0.002,15,c1,", 0), 0u) << rows[2];
  EXPECT_EQ(rows[3].rfind("x,space/cyl/side/flat,space,cyl,side,flat,sweep,0,-0.004,30,c1,", 0), 0u) << rows[3];
}

std::vector<StoredFrame> frames(int n) {
  std::vector<StoredFrame> v;
  for (int i = 0; i < n; ++i) {
    StoredFrame f;
    f.t = 0.02 * i;
    f.event = i == 0 ? "start" : i == n - 1 ? "end" : "";
    f.X_WG = Eigen::Translation3d(0.1, 0.2, 0.3 - 0.01 * i) * Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized());
    f.X_WO = Eigen::Translation3d(0, 0, 0.001 * i) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ());
    f.X_WN = {Eigen::Isometry3d(Eigen::Translation3d(0.05, 0, 0))};
    f.q_right = 0.03 - 0.001 * i;
    f.q_left = 0.031 - 0.001 * i;
    v.push_back(f);
  }
  return v;
}

// Keyframes are stored in float32: read back within float rounding (6e-8 relative), their events where they were.
TEST(ResultsDb, KeyframesRoundTripInFloatPrecision) {
  const auto dir = test::temp_dir();
  const std::vector<StoredFrame> in = frames(5);
  {
    ResultsDb db(dir / "r.sqlite");
    db.put_evaluation(evaluation("e1", 0.5), grasps(3), {{0, 2, "success", in}, {0, 0, "missed", {}}});
  }
  const ResultsDb db(dir / "r.sqlite", true);
  const std::vector<StoredKeyframes> out = db.keyframes("e1");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].position, 0);  // by round, position
  EXPECT_TRUE(out[0].frames.empty());
  EXPECT_EQ(out[1].outcome, "success");
  ASSERT_EQ(out[1].frames.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const StoredFrame &a = in[i], &b = out[1].frames[i];
    EXPECT_EQ(b.event, a.event) << i;
    EXPECT_NEAR(b.t, a.t, 1e-7);
    EXPECT_NEAR(b.q_right, a.q_right, 1e-8);
    EXPECT_NEAR(b.q_left, a.q_left, 1e-8);
    EXPECT_TRUE(b.X_WG.isApprox(a.X_WG, 1e-6)) << i;
    EXPECT_TRUE(b.X_WO.isApprox(a.X_WO, 1e-6)) << i;
    ASSERT_EQ(b.X_WN.size(), 1u);
    EXPECT_TRUE(b.X_WN[0].isApprox(a.X_WN[0], 1e-6)) << i;
  }
  EXPECT_TRUE(db.keyframes("nope").empty());
}

// The digest sees keyframes (they are results), and a merge carries them.
TEST(ResultsDb, DigestAndMergeCoverKeyframes) {
  const auto dir = test::temp_dir();
  ResultsDb a(dir / "a.sqlite"), b(dir / "b.sqlite");
  a.put_evaluation(evaluation("e1", 0.5), grasps(1), {{0, 0, "success", frames(3)}});
  std::vector<StoredFrame> other = frames(3);
  other[1].q_left += 1e-4;
  b.put_evaluation(evaluation("e1", 0.5), grasps(1), {{0, 0, "success", other}});
  EXPECT_NE(a.results_digest(), b.results_digest());
  ResultsDb merged(dir / "m.sqlite");
  merged.merge_from(dir / "a.sqlite");
  EXPECT_EQ(merged.results_digest(), a.results_digest());
  EXPECT_EQ(merged.keyframes("e1").size(), 1u);
}

// Keyframes whose blob does not match their layout are a damaged file, said so, never a read past the end.
TEST(ResultsDb, DamagedKeyframesAreAnErrorNamingTheFile) {
  const auto dir = test::temp_dir();
  {
    ResultsDb db(dir / "r.sqlite");
    db.put_evaluation(evaluation("e1", 0.5), grasps(1), {{0, 0, "success", frames(2)}});
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open((dir / "r.sqlite").c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "UPDATE keyframes SET layout = '{\"neighbours\": 3, \"events\": []}'", nullptr, nullptr,
                         nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const ResultsDb db(dir / "r.sqlite", true);
  const std::string err = test::error_of([&] { db.keyframes("e1"); });
  EXPECT_NE(err.find("r.sqlite"), std::string::npos) << err;
  EXPECT_NE(err.find("keyframes"), std::string::npos) << err;
}

// A damaged meshes row (a blob of the wrong length, indices past the vertices, a NaN) is an error naming the file and
// the row, never an out-of-range read or an abort.
// SQLite lets a TEXT primary key be NULL or a blob; the cell under such a key cannot be looked up by it (the
// fuzzer's results_db target found the export reading the missing cell: regressions/results_db/a-cell-whose-key-*).
TEST(ResultsDb, ACellWhoseKeyIsNotATextIsAnErrorNamingTheFile) {
  const auto dir = test::temp_dir();
  for (const char* damage : {"UPDATE cells SET key = NULL", "UPDATE cells SET key = CAST('c1' AS BLOB)"}) {
    std::filesystem::remove(dir / "r.sqlite");
    {
      ResultsDb db(dir / "r.sqlite");
      db.put_evaluation(evaluation("e1", 0.25), grasps(2));
      db.put_cell(cell("c1", 0), {{"e1", {}}});
      EXPECT_EQ(db.cell_keys(), std::vector<std::string>{"c1"});
    }
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "r.sqlite").c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, damage, nullptr, nullptr, nullptr), SQLITE_OK) << damage;
    sqlite3_close(raw);
    const ResultsDb db(dir / "r.sqlite", true);
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0) (void)db.cell_keys();
        else db.export_csv(dir / "csv");
        ADD_FAILURE() << damage << ": no error";
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("r.sqlite"), std::string::npos) << what;
        EXPECT_NE(what.find(std::strstr(damage, "NULL") ? "null" : "blob"), std::string::npos) << what;
        EXPECT_NE(what.find("damaged"), std::string::npos) << what;
      }
    }
  }
}

TEST(ResultsDb, DamagedMeshesAreAnErrorNamingTheFileAndTheRow) {
  const auto dir = test::temp_dir();
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2}, {0, 1, 3}};
  std::string key;
  {
    ResultsDb db(dir / "r.sqlite");
    key = db.put_mesh(m);
  }
  const char* damages[] = {
      "UPDATE meshes SET vertices = randomblob(13)",
      "UPDATE meshes SET vertices = substr(vertices, 1, 48)",  // two whole vertices: faces name the third
      "UPDATE meshes SET faces = x'ffffffff0000000001000000'",
      "UPDATE meshes SET vertices = x'000000000000f87f' || substr(vertices, 9)",  // a NaN coordinate
  };
  for (const char* sql : damages) {
    {
      ResultsDb db(dir / "r.sqlite");
      db.put_mesh(m);
    }
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "r.sqlite").c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "DELETE FROM meshes", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
    {
      ResultsDb db(dir / "r.sqlite");
      db.put_mesh(m);
    }
    ASSERT_EQ(sqlite3_open((dir / "r.sqlite").c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    sqlite3_close(raw);
    const ResultsDb db(dir / "r.sqlite", true);
    const std::string err = test::error_of([&] { db.mesh(key); });
    EXPECT_NE(err.find("r.sqlite: meshes row '" + key + "'"), std::string::npos) << sql << ": " << err;
    EXPECT_NE(err.find("damaged"), std::string::npos) << err;
  }
}

TEST(ResultsDb, AFileThatIsNotAResultsDatabaseIsAnErrorNamingIt) {
  const auto dir = test::temp_dir();
  {
    std::ofstream f(dir / "notes.sqlite");
    f << "just text\n";
  }
  const std::string err = test::error_of([&] { ResultsDb db(dir / "notes.sqlite"); });
  EXPECT_NE(err.find("notes.sqlite"), std::string::npos) << err;
  EXPECT_NE(test::error_of([&] { ResultsDb db(dir / "missing.sqlite", true); }).find("no such results database"),
            std::string::npos);
}

TEST(ResultsDb, AnOlderSchemasDatabaseIsRecognisedNotMisread) {
  // Schema 1 keyed its cache with a 64-bit FNV-1a hash: its keys can never match this version's, so reading it
  // would recompute everything beside stale rows. It is refused, saying why.
  const auto file = test::temp_dir() / "old.sqlite";
  { ResultsDb db(file); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version=1", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const std::string err = test::error_of([&] { ResultsDb db(file); });
  EXPECT_NE(err.find("old.sqlite: results database schema 1 (an older gripperlab's"), std::string::npos) << err;
  EXPECT_NE(err.find("rule: this gripperlab reads schema 4"), std::string::npos) << err;
  for (const int newer : {5, 40}) {  // a later gripperlab's format is refused, never guessed at
    ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, ("PRAGMA user_version=" + std::to_string(newer)).c_str(), nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
    const std::string e = test::error_of([&] { ResultsDb db(file); });
    EXPECT_NE(e.find("schema " + std::to_string(newer) + "; rule: this gripperlab reads schema 4"),
              std::string::npos) << e;
  }
}

std::int64_t user_version(const std::filesystem::path& file) {
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA user_version", -1, &s, nullptr);
  sqlite3_step(s);
  const std::int64_t v = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(raw);
  return v;
}

// Records of every shape a schema-3 run wrote: a target's with all its contacts, a perturbed one, a swept one with
// its offset, one with a field today's columns do not hold to the bit.
std::vector<StoredGrasp> schema3_grasps() {
  nlohmann::json contacts = nlohmann::json::array();
  for (int i = 0; i < 40; ++i)
    contacts.push_back({{"point", {i / 3.0, -i / 7.0, 1e-3 / (i + 1)}}, {"normal", {0.6, -0.8, 1.0 / 3}},
                        {"force", {i * 0.1, 1.0 / (i + 3), -2.5}}, {"finger", i % 3 - 1}});
  const nlohmann::json pose = {{"position", {0.1, -0.2, 1.0 / 3}}, {"quaternion_wxyz", {0.5, 0.5, -0.5, 0.5}}};
  const nlohmann::json base = {{"outcome", "success"}, {"end_reason", "held"}, {"X_GO_before", pose},
                               {"X_GO_after", pose}, {"interference", 1.0 / 7}, {"slip_m", 1e-5 / 3},
                               {"hold_creep_m", 2e-6}, {"lift_gain_m", 0.05}, {"wrench_epsilon", 0.1 + 0.2},
                               {"wrench_volume", 1e-7}, {"sim_time_s", 2.0}, {"steps", 4321},
                               {"phase_steps", {{"approach", 1}, {"close", 2}, {"lift", 3}, {"hold", 4}}},
                               {"max_penetration_m", 1e-4}, {"contacts", contacts}};
  nlohmann::json target = base, perturbed = base, swept = base, odd = base;
  target["index"] = 12;
  target["X_OG"] = pose;
  perturbed["perturbs"] = 12;
  perturbed["X_WG"] = pose;
  swept["class"] = "success";
  swept["offset"] = {0.001, -0.002};
  odd["outcome"] = "dropped";
  odd["slip_m"] = -0.0;
  odd.erase("contacts");
  return {{0, 0, "success", target, 12.5}, {1, 0, "success", perturbed, 3.0}, {2, 0, "success", swept, 4.0},
          {2, 1, "dropped", odd, 5.0}};
}

// A schema-4 database of one cell whose evaluation holds `grasps`; its digest.
std::string write_one_cell(const std::filesystem::path& file, const std::vector<StoredGrasp>& grasps) {
  ResultsDb db(file);
  db.put_experiment("x", "name: x\n", {"c1"});
  db.put_evaluation(evaluation("e1", 0.25), grasps);
  db.put_cell(cell("c1", 0), {{"e1", nlohmann::json::object()}});
  return db.results_digest();
}

// A schema-3 database is refused read-only (saying how to migrate it) and left as it is; opened for writing it is
// migrated in place, to the same records and the same digest as schema 3 computed, equal to a schema-4 database
// written with the same results.
TEST(ResultsDb, ASchema3DatabaseIsMigratedInPlaceToTheSameRecordsAndDigest) {
  const auto dir = test::temp_dir();
  const auto fresh = dir / "fresh.sqlite", old = dir / "old.sqlite";
  const std::vector<StoredGrasp> records = schema3_grasps();
  const std::string digest = write_one_cell(fresh, records);
  test::write_schema3_copy(fresh, old);
  ASSERT_EQ(user_version(old), 3);
  EXPECT_EQ(test::schema3_digest(old), digest) << "the digest does not depend on the encoding";

  const std::string err = test::error_of([&] { const ResultsDb db(old, true); });
  EXPECT_NE(err.find("old.sqlite: results database schema 3 (grasp records as JSON text)"), std::string::npos) << err;
  EXPECT_NE(err.find("`gripperlab migrate " + old.string() + "`"), std::string::npos) << err;
  EXPECT_EQ(user_version(old), 3) << "a read-only open changes nothing";

  const auto before = std::filesystem::file_size(old);
  { ResultsDb migrate(old); }
  EXPECT_EQ(user_version(old), 4);
  EXPECT_LT(std::filesystem::file_size(old), before) << "the JSON text's pages are given back";
  const ResultsDb db(old, true);
  EXPECT_EQ(db.results_digest(), digest);
  const std::vector<StoredGrasp> back = db.grasps("e1");
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].record, records[i].record) << i;
    EXPECT_EQ(back[i].record.dump(), records[i].record.dump()) << i;
    EXPECT_EQ(back[i].outcome, records[i].outcome);
    EXPECT_EQ(back[i].wall_ms, records[i].wall_ms);
  }
  EXPECT_FALSE(db.grasp_summaries("e1")[0].record.contains("contacts"));
  EXPECT_EQ(db.grasp_summaries("e1")[0].record["X_OG"], records[0].record["X_OG"]);
}

// Two writers that open the same schema-3 database at once (two shards' runs, a run and a merge): one migrates it,
// the other finds it migrated once it has the lock, and neither fails. Both read the version before either migrates,
// so the second must check again under the lock.
TEST(ResultsDb, TwoWritersOpeningASchema3DatabaseAtOnceMigrateItOnce) {
  const auto dir = test::temp_dir();
  const auto fresh = dir / "fresh.sqlite", old = dir / "old.sqlite";
  std::vector<StoredGrasp> many;
  for (int i = 0; i < 2000; ++i) {  // enough that a migration takes long enough for both to read the version first
    StoredGrasp g = schema3_grasps()[static_cast<std::size_t>(i % 4)];
    g.round = i % 3;
    g.position = i;
    many.push_back(std::move(g));
  }
  const std::string digest = write_one_cell(fresh, many);
  test::write_schema3_copy(fresh, old);
  std::atomic<int> ready{0};
  std::string errors[2];
  auto open = [&](int i) {
    ++ready;
    while (ready < 2) std::this_thread::yield();
    try {
      ResultsDb db(old);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  };
  std::thread a(open, 0), b(open, 1);
  a.join();
  b.join();
  EXPECT_EQ(errors[0], "");
  EXPECT_EQ(errors[1], "");
  EXPECT_EQ(user_version(old), 4);
  EXPECT_EQ(ResultsDb(old, true).results_digest(), digest);
}

// The switch to WAL reads the header and then upgrades to a write lock, and SQLite gives that upgrade no busy handler:
// many writers opening one small schema-3 file at once meet there, and each must still open it.
TEST(ResultsDb, EightWritersSwitchingOneSchema3FileToWalAtOnceAllOpenIt) {
  const auto dir = test::temp_dir();
  const auto fresh = dir / "fresh.sqlite";
  const std::string digest = write_one_cell(fresh, schema3_grasps());
  constexpr int kWriters = 8;
  for (int round = 0; round < 10; ++round) {
    const auto old = dir / ("old" + std::to_string(round) + ".sqlite");
    test::write_schema3_copy(fresh, old);
    std::atomic<int> ready{0};
    std::vector<std::string> errors(kWriters);
    std::vector<std::thread> writers;
    for (int i = 0; i < kWriters; ++i)
      writers.emplace_back([&, i] {
        ++ready;
        while (ready < kWriters) std::this_thread::yield();
        try {
          ResultsDb db(old);
        } catch (const std::exception& e) {
          errors[static_cast<std::size_t>(i)] = e.what();
        }
      });
    for (auto& w : writers) w.join();
    for (int i = 0; i < kWriters; ++i) EXPECT_EQ(errors[static_cast<std::size_t>(i)], "") << "round " << round;
    EXPECT_EQ(ResultsDb(old, true).results_digest(), digest);
  }
}

TEST(ResultsDb, MeshKeysAreTheContentHashOfTheMesh) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  ResultsDb db(test::temp_dir() / "m.sqlite");
  const std::string key = db.put_mesh(m);
  EXPECT_EQ(key, mesh_hash(m).hex());
  ASSERT_TRUE(db.mesh(key).has_value());
  EXPECT_EQ(db.mesh(key)->vertices, m.vertices);
}

}  // namespace
}  // namespace glab
