// The comparison report: a markdown summary, CSV and JSON, one rate-distortion SVG per mesh, and an
// index.html that shows the tables and plots together.
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_REPORT_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_REPORT_H_

#include <string>
#include <vector>

#include "draco/core/status.h"
#include "tools/compare/comparison.h"

namespace draco_iwavelet {

// The markdown summary table (one row per mesh and a total), as printed and written to summary.md; when a
// mesh has attributes besides its positions, then the attribute tables: one row per attribute (bits, bytes
// per codec, error), one per mesh with attributes (the streams with every attribute and of the positions
// only, the check against Draco's decode, the faces matched) and the totals by attribute type.
std::string SummaryMarkdown(const std::vector<MeshComparison> &meshes, const CompareOptions &options);

// Writes into `dir` (created if missing): summary.md, results.csv (one row per mesh and codec, with the
// bytes with attributes and per attribute type), attributes.csv (one row per attribute of each mesh, with
// its bytes per codec and its error), rd.csv (one row per rate-distortion point), results.json
// (everything), rd_<mesh>.svg and index.html. Each file is written to a temporary name and renamed when
// complete.
draco::Status WriteReport(const std::string &dir, const std::vector<MeshComparison> &meshes,
                          const CompareOptions &options);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_REPORT_H_
