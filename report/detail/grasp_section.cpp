#include "report/detail/grasp_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>

#include "report/svg_chart.hpp"

namespace glab {
namespace {

using nlohmann::json;

const char* const kOutcomes[] = {"success", "interference", "dropped", "slipped", "missed", "collision", "unstable"};
constexpr std::size_t kFilmFrames = 12;  // at most, each phase boundary among them

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string esc(const std::string& s) { return xml_escape(s); }

// The frames a filmstrip shows: every phase boundary, and ticks spread evenly between them up to kFilmFrames.
std::vector<std::size_t> film_frames(const std::vector<StoredFrame>& frames) {
  std::vector<std::size_t> events, ticks, out;
  for (std::size_t i = 0; i < frames.size(); ++i) (frames[i].event.empty() ? ticks : events).push_back(i);
  out = events;
  const std::size_t room = kFilmFrames > events.size() ? kFilmFrames - events.size() : 0;
  for (std::size_t k = 0; k < std::min(room, ticks.size()); ++k)
    out.push_back(ticks[(2 * k + 1) * ticks.size() / (2 * std::min(room, ticks.size()))]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string frame_title(const StoredFrame& f) {
  return "t = " + fmt("%.3f", f.t) + " s" + (f.event.empty() ? std::string() : ", " + f.event) + ", opening " +
         fmt("%.1f", (f.q_right + f.q_left) * 1e3) + " mm";
}

std::string filmstrip(const StoredKeyframes& k, const std::vector<std::size_t>& which,
                      const std::vector<std::string>& uris, const std::string& view, const std::string& caption) {
  std::string imgs;
  for (std::size_t i = 0; i < which.size() && i < uris.size(); ++i) {
    const StoredFrame& f = k.frames[which[i]];
    imgs += "<img src=\"" + uris[i] + "\" alt=\"" + esc(frame_title(f)) + "\" title=\"" + esc(frame_title(f)) + "\"" +
            (f.event.empty() ? std::string() : " data-event=\"" + esc(f.event) + "\"") + ">";
  }
  const std::string last = std::to_string(uris.empty() ? 0 : uris.size() - 1);
  return "<figure class=\"film\"><div class=\"frames\">" + imgs +
         "</div><div class=\"controls\" hidden><button type=\"button\" class=\"play\">Play</button><input "
         "type=\"range\" min=\"0\" max=\"" + last + "\" value=\"" + last +
         "\" aria-label=\"keyframe\"><output></output></div>" + view + "<figcaption>" + caption + "</figcaption></figure>";
}

// The object's position in the gripper frame at a keyframe.
Eigen::Vector3d p_GO(const StoredFrame& f) { return (f.X_WG.inverse() * f.X_WO).translation(); }

const StoredFrame* event_frame(const StoredKeyframes& k, const std::string& event) {
  for (const StoredFrame& f : k.frames)
    if (f.event == event) return &f;
  return nullptr;
}

}  // namespace

const char* const kFilmstripStyle = R"css(
.film .frames{display:flex;flex-wrap:wrap;gap:2px}.film .frames img{width:calc(25% - 4px)}
.film.live .frames img{display:none;width:100%}.film.live .frames img.on{display:block}
.film .controls{display:flex;gap:.5em;align-items:center;font-size:85%;margin:.3em 0}.film .controls[hidden]{display:none}
.film .controls input{flex:1}.film output{min-width:16em}
.view3d canvas{width:100%;aspect-ratio:3/2;display:block;border:1px solid #ddd;cursor:grab}.view3d[hidden]{display:none}
.view3d .toggles{font-size:85%;display:flex;flex-wrap:wrap;gap:.2em .8em;margin:.2em 0}
@media print{.film .controls,.view3d{display:none!important}.film .frames img,.film.live .frames img{display:none!important}
.film .frames img[data-event]{display:inline-block!important;width:calc(25% - 4px)}}
)css";

// Each filmstrip becomes one frame with a slider and a play button; without the script every frame shows in a row.
// report.html#check-filmstrips moves every slider and plays every strip, and says what it saw in #film-check (the
// browser test reads it).
const char* const kFilmstripScript = R"js(<script>
(function () {
  function setup(film) {
    var imgs = film.querySelectorAll('.frames img'), ctl = film.querySelector('.controls');
    if (!imgs.length || !ctl) return;
    var range = ctl.querySelector('input'), out = ctl.querySelector('output'), play = ctl.querySelector('button');
    var timer = null;
    function show(i) {
      for (var k = 0; k < imgs.length; ++k) imgs[k].classList.toggle('on', k === i);
      range.value = i; film.setAttribute('data-shown', i); out.textContent = imgs[i].title;
      film.dispatchEvent(new CustomEvent('glab-frame', {detail: i}));  // the 3D view (scene_view.hpp) follows
    }
    function stop() { if (timer) { clearInterval(timer); timer = null; } play.textContent = 'Play'; }
    range.addEventListener('input', function () { stop(); show(+range.value); });
    play.addEventListener('click', function () {
      if (timer) { stop(); return; }
      var i = +range.value >= imgs.length - 1 ? 0 : +range.value;
      show(i); play.textContent = 'Pause';
      timer = setInterval(function () { if (i >= imgs.length - 1) { stop(); return; } show(++i); }, 250);
    });
    ctl.hidden = false; film.classList.add('live'); show(imgs.length - 1);
  }
  var films = document.querySelectorAll('.film');
  for (var i = 0; i < films.length; ++i) setup(films[i]);
  if (location.hash !== '#check-filmstrips') return;
  var slid = 0, played = 0, p = document.getElementById('film-check');
  function visible(film) {
    var imgs = film.querySelectorAll('.frames img'), seen = [];
    for (var k = 0; k < imgs.length; ++k) if (getComputedStyle(imgs[k]).display !== 'none') seen.push(imgs[k]);
    return seen;
  }
  for (var j = 0; j < films.length; ++j) {
    var film = films[j], before = visible(film), range = film.querySelector('input');
    range.value = 0; range.dispatchEvent(new Event('input'));
    var after = visible(film);
    if (before.length === 1 && after.length === 1 && after[0] !== before[0] && after[0].src !== before[0].src &&
        film.getAttribute('data-shown') === '0') ++slid;
    film.querySelector('button').click();
  }
  setTimeout(function () {
    for (var j = 0; j < films.length; ++j) if (+films[j].getAttribute('data-shown') > 0) ++played;
    p.textContent = 'filmstrips: ' + films.length + ', slider moved the frame in ' + slid + ', played ' + played;
    p.setAttribute('data-films', films.length); p.setAttribute('data-slid', slid); p.setAttribute('data-played', played);
  }, 1000);
})();
</script>)js";

std::string outcome_breakdown(const std::vector<GraspCell>& cells) {
  StackedBars chart;
  chart.title = "Outcomes of the simulated grasps";
  chart.x_label = "grasps";
  std::vector<std::vector<double>> counts;
  bool objects = false;
  for (const GraspCell& c : cells) objects = objects || c.cell->object != cells.front().cell->object;
  for (const GraspCell& c : cells) {
    const json& o = c.evaluation->indices.at("outcomes");
    if (!o.is_object()) continue;
    chart.rows.push_back(c.cell->design + " · " + c.cell->task + (objects ? " · " + c.cell->object : ""));
    std::vector<double> row;
    for (const char* k : kOutcomes) row.push_back(o.value(k, 0.0));
    counts.push_back(row);
  }
  if (chart.rows.empty()) return "";
  for (std::size_t k = 0; k < std::size(kOutcomes); ++k) {
    const bool any = std::any_of(counts.begin(), counts.end(), [&](const auto& r) { return r[k] > 0; });
    if (!any) continue;
    chart.classes.push_back(kOutcomes[k]);
    for (std::size_t r = 0; r < counts.size(); ++r) {
      if (chart.counts.size() <= r) chart.counts.emplace_back();
      chart.counts[r].push_back(counts[r][k]);
    }
  }
  return "<figure class=\"wide\">" + svg_stacked_bars(chart) +
         "<figcaption>Where each design loses its grasps: the targets' outcomes per design and task (perturbed "
         "re-runs not counted).</figcaption></figure>";
}

std::string outcome_rule(const StoredGrasp& g, const StoredKeyframes* k, const json& scene) {
  const json& r = g.record;
  const std::string why = esc(r.value("end_reason", std::string()));
  const std::string at = " at t = " + fmt("%.3f", r.value("sim_time_s", 0.0)) + " s";
  const std::string& o = g.outcome;
  if (o == "success") return "held: " + why + "; slip " + fmt("%.2f", r.value("slip_m", 0.0) * 1e3) + " mm";
  if (o == "collision")
    return "<b>collision</b> (rule: the gripper touches the table or a fixed obstacle, or presses an object too deep "
           "before the close): " + why + at;
  if (o == "missed") {
    std::string s = "<b>missed</b> (rule: the closed fingers do not both touch the object)";
    if (k && !k->frames.empty())
      s += ": the fingers stopped at an opening of " + fmt("%.1f", (k->frames.back().q_right + k->frames.back().q_left) * 1e3) + " mm";
    return s;
  }
  if (o == "slipped")
    return "<b>slipped</b> (rule: the object moves more than 10 mm in the hand during lift and hold): it moved " +
           fmt("%.1f", r.value("slip_m", 0.0) * 1e3) + " mm";
  if (o == "dropped") {
    std::string s = "<b>dropped</b> (rule: not held after the lift, or fallen onto the table): " + why;
    const StoredFrame* held = k ? event_frame(*k, "fingers stopped") : nullptr;
    if (held)
      for (const StoredFrame& f : k->frames)
        if (f.t > held->t && (p_GO(f) - p_GO(*held)).norm() > 5e-3) {
          s += "; the object left the fingers' hold (5 mm) at t = " + fmt("%.3f", f.t) + " s";
          break;
        }
    return s + "; the run ended" + at;
  }
  if (o == "interference") {
    std::string s = "<b>interference</b> (rule: the neighbours' summed motion, m + rad, exceeds the task's limit): " +
                    fmt("%.3f", r.value("interference", 0.0));
    if (k && k->frames.size() > 1 && scene.contains("neighbours")) {
      const StoredFrame &a = k->frames.front(), &b = k->frames.back();
      for (std::size_t n = 0; n < a.X_WN.size() && n < scene.at("neighbours").size(); ++n) {
        const double moved = (b.X_WN[n].translation() - a.X_WN[n].translation()).norm();
        const double turned = Eigen::AngleAxisd(b.X_WN[n].linear() * a.X_WN[n].linear().transpose()).angle();
        if (moved > 1e-4 || turned > 1e-3)
          s += "; " + esc(scene.at("neighbours")[n].value("name", "neighbour")) + " moved " + fmt("%.1f", moved * 1e3) +
               " mm and turned " + fmt("%.1f", turned * 180 / std::numbers::pi) + "°";
      }
    }
    return s;
  }
  return "<b>" + esc(o) + "</b>: " + why + at;
}

std::string grasp_gallery(const ResultsDb& db, const GraspCell& c, const std::vector<StoredGrasp>& grasps,
                          Pictures& pictures, SceneViews& views) {
  const json& def = c.cell->definition;
  if (!def.contains("scene") || !def.contains("fingers")) return "";
  const std::vector<StoredKeyframes> reps = db.keyframes(c.evaluation->key);
  if (reps.empty()) return "";
  const std::string label = esc(c.cell->design + " on " + c.cell->object + ", task " + c.cell->task);
  std::string out;
  for (const StoredKeyframes& k : reps) {
    const auto g = std::find_if(grasps.begin(), grasps.end(),
                                [&](const StoredGrasp& x) { return x.round == k.round && x.position == k.position; });
    if (g == grasps.end()) continue;
    const std::string rule = outcome_rule(*g, &k, def.at("scene"));
    const std::string title = (k.outcome == "success" ? "A success" : "Failure: " + esc(k.outcome)) + ", " + label +
                              " (grasp " + std::to_string(k.position) + ")";
    std::string end;
    if (k.frames.empty()) {
      end = "<img src=\"" + pictures.gripper_at(def.at("scene"), def.at("fingers"), *g) + "\" alt=\"" + title + "\">";
      out += "<figure>" + end + "<figcaption>" + title + ", the open gripper at the grasp pose (the approach was "
             "blocked before anything moved): " + rule + ".</figcaption></figure>";
      continue;
    }
    const json& scene = def.at("scene");
    const json& fingers = def.at("fingers");
    const Camera camera = pictures.grasp_camera(scene, fingers, k);  // one for the end state, the strip and the view
    const std::vector<std::string> end_uri =
        pictures.keyframes(scene, fingers, k, camera, {k.frames.size() - 1}, pictures.width(), pictures.height());
    const std::vector<std::size_t> which = film_frames(k.frames);
    const std::vector<std::string> uris =
        pictures.keyframes(scene, fingers, k, camera, which, pictures.width() * 2 / 3, pictures.height() * 2 / 3);
    out += "<figure class=\"end-state\"><img src=\"" + end_uri.front() + "\" alt=\"end state\"><figcaption>" + title +
           ", its end state (" + esc(frame_title(k.frames.back())) + "): " + rule + ".</figcaption></figure>";
    out += filmstrip(k, which, uris, views.view(scene, fingers, k, camera, which), "Keyframes of the same grasp: " + std::to_string(which.size()) + " of " +
                                         std::to_string(k.frames.size()) + " stored (every phase boundary).");
  }
  return out;
}

}  // namespace glab
