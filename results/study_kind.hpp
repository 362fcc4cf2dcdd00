// The kinds of study an experiment runs, which are also the kinds of cell a results database holds and its report
// draws. Parsed once from their names (in the experiment file and the database), compared as values after that.
#pragma once

#include <optional>
#include <string_view>

namespace glab {

enum class StudyKind { evaluate, slice, slice2d, sweep, optimize };

inline const char* study_kind_name(StudyKind k) {
  switch (k) {
    case StudyKind::evaluate: return "evaluate";
    case StudyKind::slice: return "slice";
    case StudyKind::slice2d: return "slice2d";
    case StudyKind::sweep: return "sweep";
    case StudyKind::optimize: return "optimize";
  }
  return "?";
}

inline std::optional<StudyKind> study_kind_from_name(std::string_view name) {
  for (StudyKind k : {StudyKind::evaluate, StudyKind::slice, StudyKind::slice2d, StudyKind::sweep, StudyKind::optimize})
    if (name == study_kind_name(k)) return k;
  return std::nullopt;
}

inline bool is_slice(StudyKind k) { return k == StudyKind::slice || k == StudyKind::slice2d; }
// Whether the study's evaluations differ in the design (so a design it names is a starting point, not fixed).
inline bool varies_design(StudyKind k) { return is_slice(k) || k == StudyKind::optimize; }

}  // namespace glab
