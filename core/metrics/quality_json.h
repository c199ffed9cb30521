#pragma once
// The two renderings of a QualityReport: JSON (`dcquad metrics --json` and the job report's
// `quality` object must use the same names) and a compact text summary (the CLI's default).
//
// JSON names are the snake_case field names of QualityReport; ScalarStats become objects
// {"min", "mean", "max"}; histograms become arrays (sj_histogram: 10 bins of width 0.2 from -1;
// valence_histogram: index = valence, last = 12 or more); hausdorff and mean_distance are null
// when unset. Two derived booleans are added: "closed" (is_closed) and "manifold" (is_manifold).
// Thread-safety: re-entrant; no global state.

#include <string>

#include <nlohmann/json.hpp>

#include "core/metrics/quality.h"

namespace dcquad {

nlohmann::json quality_to_json(const QualityReport& report);

// A multi-line human-readable summary (about 10 lines, each ending in '\n').
std::string quality_to_text(const QualityReport& report);

}  // namespace dcquad
