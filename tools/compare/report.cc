#include "tools/compare/report.h"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <map>

#include "nlohmann/json.hpp"
#include "tools/compare/lod_anchor.h"
#include "tools/compare/svg_plot.h"
#include "tools/tool_common.h"

namespace draco_iwavelet {
namespace {

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string Sci(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.4g", v);
  return buffer;
}

double Bpv(size_t bytes, uint32_t vertices) { return vertices == 0 ? 0 : 8.0 * static_cast<double>(bytes) / vertices; }

const CodecResult *Find(const MeshComparison &m, const std::string &codec) {
  for (const CodecResult &c : m.codecs) {
    if (c.codec == codec) return &c;
  }
  return nullptr;
}

// One row of the summary, as cells (shared by the markdown and the HTML table).
std::vector<std::string> SummaryHeader() {
  return {"mesh",
          "V",
          "F",
          "levels",
          "base F",
          "iwavelet bytes",
          "bpv (base / conn / geom)",
          "Draco cl7 bytes",
          "Draco cl10 bytes",
          "ratio to cl10",
          "cl10 bpv (conn / geom)",
          "enc ms",
          "cl10 enc ms",
          "dec ms",
          "cl10 dec ms",
          "lossless",
          "RMS error, % of diagonal"};
}

std::vector<std::string> SummaryRow(const MeshComparison &m) {
  const CodecResult &iw = *Find(m, "iwavelet"), &cl7 = *Find(m, "draco_cl7"), &cl10 = *Find(m, "draco_cl10");
  const uint32_t v = m.vertices;
  return {m.name,
          std::to_string(m.vertices),
          std::to_string(m.faces),
          std::to_string(m.levels),
          std::to_string(m.base_faces),
          std::to_string(iw.bytes),
          Fixed(Bpv(iw.bytes, v), 2) + " (" + Fixed(Bpv(iw.base_bytes, v), 2) + " / " +
              Fixed(Bpv(iw.connectivity_bytes, v), 2) + " / " + Fixed(Bpv(iw.geometry_bytes, v), 2) + ")",
          std::to_string(cl7.bytes),
          std::to_string(cl10.bytes),
          Fixed(static_cast<double>(iw.bytes) / static_cast<double>(cl10.bytes), 3),
          Fixed(Bpv(cl10.connectivity_bytes, v), 2) + " / " + Fixed(Bpv(cl10.geometry_bytes, v), 2),
          Fixed(iw.encode_ms, 1),
          Fixed(cl10.encode_ms, 1),
          Fixed(iw.decode_ms, 1),
          Fixed(cl10.decode_ms, 1),
          iw.lossless && cl7.lossless ? "yes" : "NO",
          m.diagonal > 0 ? Sci(100 * iw.error.rms / m.diagonal) : "-"};
}

struct Totals {
  size_t iwavelet = 0, cl7 = 0, cl10 = 0;
  int lossless = 0, meshes = 0, above_1_5 = 0;
};

Totals Sum(const std::vector<MeshComparison> &meshes) {
  Totals t;
  for (const MeshComparison &m : meshes) {
    const CodecResult &iw = *Find(m, "iwavelet"), &cl10 = *Find(m, "draco_cl10");
    t.iwavelet += iw.bytes;
    t.cl7 += Find(m, "draco_cl7")->bytes;
    t.cl10 += cl10.bytes;
    t.lossless += iw.lossless;
    t.above_1_5 += iw.bytes > 1.5 * static_cast<double>(cl10.bytes);
    ++t.meshes;
  }
  return t;
}

// ---------------------------------------------------------------------------------------------------------
// The attribute tables (only when a mesh has attributes besides its positions).

using GA = draco::GeometryAttribute;

bool HasAttributes(const std::vector<MeshComparison> &meshes) {
  for (const MeshComparison &m : meshes) {
    if (!m.attributes.empty()) return true;
  }
  return false;
}

// "-qn 8 -qc 8 -qt 10 -qg 8 -qtg 8 -qw 8": the settings, as the flags spell them.
std::string AttributeFlags(const CompareOptions &options) {
  const std::pair<const char *, GA::Type> flags[] = {{"-qn", GA::NORMAL},    {"-qc", GA::COLOR},
                                                     {"-qt", GA::TEX_COORD}, {"-qg", GA::GENERIC},
                                                     {"-qtg", GA::TANGENT},  {"-qw", GA::WEIGHTS}};
  std::string s;
  for (const auto &f : flags) {
    s += (s.empty() ? "" : " ") + std::string(f.first) + " " + std::to_string(options.attribute_bits[f.second]);
  }
  return s;
}

std::string Ratio(int64_t a, int64_t b) { return b > 0 ? Fixed(static_cast<double>(a) / b, 3) : "-"; }

size_t CodecIndex(const MeshComparison &m, const std::string &codec) {
  for (size_t i = 0; i < m.codecs.size(); ++i) {
    if (m.codecs[i].codec == codec) return i;
  }
  return 0;
}

// A table as cells: the header, the rows, and per column 'l' or 'r' (markdown alignment).
struct Table {
  std::vector<std::string> header;
  std::string align;
  std::vector<std::vector<std::string>> rows;
};

std::string Markdown(const Table &t) {
  std::string md;
  for (const std::string &h : t.header) md += "| " + h + " ";
  md += "|\n|";
  for (const char a : t.align) md += a == 'r' ? "--:|" : "---|";
  md += "\n";
  for (const auto &row : t.rows) {
    for (const std::string &cell : row) md += "| " + cell + " ";
    md += "|\n";
  }
  return md;
}

std::string Html(const Table &t) {
  std::string html = "<table>\n<tr>";
  for (const std::string &h : t.header) html += "<th>" + XmlEscape(h) + "</th>";
  html += "</tr>\n";
  for (const auto &row : t.rows) {
    html += "<tr>";
    for (const std::string &cell : row) {
      const bool bold = cell.size() > 4 && cell.compare(0, 2, "**") == 0 && tools::EndsWith(cell, "**");
      html += bold ? "<th>" + XmlEscape(cell.substr(2, cell.size() - 4)) + "</th>" : "<td>" + XmlEscape(cell) + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

// One row per attribute of every mesh.
Table AttributeTable(const std::vector<MeshComparison> &meshes) {
  Table t{{"mesh", "attribute", "values", "bits (0: exact)", "iwavelet bytes", "Draco cl7 bytes", "Draco cl10 bytes",
           "ratio to cl10", "error unit", "error mean", "error max"},
          "lllrrrrrlrr",
          {}};
  for (const MeshComparison &m : meshes) {
    const size_t iw = CodecIndex(m, "iwavelet"), cl7 = CodecIndex(m, "draco_cl7"), cl10 = CodecIndex(m, "draco_cl10");
    for (const AttributeResult &a : m.attributes) {
      if (a.dropped) {
        t.rows.push_back({m.name, a.name, a.values, "dropped", "-", "-", "-", "-", "-", "-", "-"});
        continue;
      }
      t.rows.push_back({m.name, a.name, a.values, a.is_float ? std::to_string(a.bits) : "exact",
                        std::to_string(a.bytes[iw]), std::to_string(a.bytes[cl7]), std::to_string(a.bytes[cl10]),
                        Ratio(a.bytes[iw], a.bytes[cl10]), AttributeErrorUnitName(a.error.unit), Sci(a.error.mean),
                        Sci(a.error.max)});
    }
  }
  return t;
}

// One row per mesh with attributes: the streams with every attribute and of the positions only, the check
// against Draco's decode, the faces matched for the errors; a total.
Table AttributeMeshTable(const std::vector<MeshComparison> &meshes) {
  Table t{{"mesh", "attributes", "iwavelet bytes (all / positions)", "Draco cl7 bytes (all / positions)",
           "Draco cl10 bytes (all / positions)", "ratio to cl10 (all)", "attributes = Draco",
           "faces matched (unmatched input / decoded)"},
          "lrrrrrll",
          {}};
  size_t total[3][2] = {};
  int lossless = 0, count = 0;
  for (const MeshComparison &m : meshes) {
    if (m.attributes.empty()) continue;
    const CodecResult *c[3] = {Find(m, "iwavelet"), Find(m, "draco_cl7"), Find(m, "draco_cl10")};
    std::vector<std::string> row = {m.name, std::to_string(m.attributes.size())};
    for (int i = 0; i < 3; ++i) {
      row.push_back(std::to_string(c[i]->bytes_with_attributes) + " / " + std::to_string(c[i]->bytes));
      total[i][0] += c[i]->bytes_with_attributes;
      total[i][1] += c[i]->bytes;
    }
    const bool same = c[0]->attributes_lossless && c[1]->attributes_lossless;
    lossless += same;
    ++count;
    const FaceMatching &f = m.attribute_faces;
    row.push_back(
        Ratio(static_cast<int64_t>(c[0]->bytes_with_attributes), static_cast<int64_t>(c[2]->bytes_with_attributes)));
    row.push_back(same ? "yes" : "NO");
    row.push_back(std::to_string(f.matched_faces) + " (" + std::to_string(f.unmatched_input_faces) + " / " +
                  std::to_string(f.unmatched_decoded_faces) + ")");
    t.rows.push_back(std::move(row));
  }
  std::vector<std::string> row = {"**total**", ""};
  for (int i = 0; i < 3; ++i) row.push_back(std::to_string(total[i][0]) + " / " + std::to_string(total[i][1]));
  row.push_back(Ratio(static_cast<int64_t>(total[0][0]), static_cast<int64_t>(total[2][0])));
  row.push_back(std::to_string(lossless) + " of " + std::to_string(count));
  row.push_back("");
  t.rows.push_back(std::move(row));
  return t;
}

struct TypeTotal {
  int attributes = 0, meshes = 0;
  int64_t bytes[3] = {0, 0, 0};  // iwavelet, draco_cl7, draco_cl10
};

// The attributes coded (not dropped), summed by type over the meshes, in the order of the types.
std::map<int, TypeTotal> TypeTotals(const std::vector<MeshComparison> &meshes) {
  std::map<int, TypeTotal> totals;
  for (const MeshComparison &m : meshes) {
    const size_t index[3] = {CodecIndex(m, "iwavelet"), CodecIndex(m, "draco_cl7"), CodecIndex(m, "draco_cl10")};
    std::map<int, bool> seen;
    for (const AttributeResult &a : m.attributes) {
      if (a.dropped) continue;
      TypeTotal &t = totals[a.type];
      ++t.attributes;
      if (!seen[a.type]) ++t.meshes, seen[a.type] = true;
      for (int i = 0; i < 3; ++i) t.bytes[i] += a.bytes[index[i]];
    }
  }
  return totals;
}

Table TypeTable(const std::vector<MeshComparison> &meshes) {
  Table t{{"attribute type", "meshes", "attributes", "iwavelet bytes", "Draco cl7 bytes", "Draco cl10 bytes",
           "ratio to cl10"},
          "lrrrrrr",
          {}};
  TypeTotal all;
  for (const auto &[type, total] : TypeTotals(meshes)) {
    t.rows.push_back({AttributeTypeName(type), std::to_string(total.meshes), std::to_string(total.attributes),
                      std::to_string(total.bytes[0]), std::to_string(total.bytes[1]), std::to_string(total.bytes[2]),
                      Ratio(total.bytes[0], total.bytes[2])});
    all.attributes += total.attributes;
    for (int i = 0; i < 3; ++i) all.bytes[i] += total.bytes[i];
  }
  t.rows.push_back({"**all**", "", std::to_string(all.attributes), std::to_string(all.bytes[0]),
                    std::to_string(all.bytes[1]), std::to_string(all.bytes[2]), Ratio(all.bytes[0], all.bytes[2])});
  return t;
}

std::string AttributeNote(const CompareOptions &options) {
  return "Attributes at " + AttributeFlags(options) + " for both codecs (qp " +
         std::to_string(options.quantization_bits) +
         "). This codec's bytes per attribute: its chunks in the base and in every level; Draco's: its stream "
         "with every attribute minus its stream with that attribute removed, at the same cl. \"all\": the "
         "stream with every attribute, \"positions\": the positions-only stream of the first table. Errors of "
         "this codec's decode against the input (equal to Draco's where \"attributes = Draco\" says yes), "
         "corner by corner: normals as the angle in degrees, texture coordinates as the distance in texels of a " +
         std::to_string(options.attribute_error.texture_size) + " x " +
         std::to_string(options.attribute_error.texture_size) +
         " texture, the rest as the absolute difference per component, as stored.\n";
}

// Per codec, the bytes of the mesh's attributes of `type` (the settings keep).
int64_t TypeBytes(const MeshComparison &m, size_t codec, int type) {
  int64_t bytes = 0;
  for (const AttributeResult &a : m.attributes) {
    if (!a.dropped && a.type == type) bytes += a.bytes[codec];
  }
  return bytes;
}

std::string LowerName(int type) {
  std::string s = AttributeTypeName(type);
  for (char &ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

draco::Status WriteFile(const std::string &path, const std::string &text) {
  if (tools::WriteFileAtomically(path, text)) return draco::OkStatus();
  return draco::Status(draco::Status::IO_ERROR, "cannot write '" + path + "'");
}

std::string RdSvg(const MeshComparison &m) {
  PlotSeries iw{"iwavelet, level by level", "#d62728", {}}, draco{"Draco cl 10, qp 4..16", "#1f77b4", {}};
  PlotSeries lod{"meshoptimizer LOD + Draco", "#2ca02c", {}, PlotMarker::kDiamond};
  for (const RdPoint &p : m.rate_distortion) {
    const double error = m.diagonal > 0 ? 100 * p.error.rms / m.diagonal : p.error.rms;
    if (p.codec == "iwavelet") {
      iw.points.push_back({static_cast<double>(p.bytes), error, "L" + std::to_string(p.setting)});
    } else if (p.codec == kCutCodec) {
      continue;  // in the LOD table
    } else if (p.codec == kLodCodec) {
      lod.points.push_back(
          {static_cast<double>(p.bytes), error, "1/" + std::to_string(p.setting) + (p.sloppy ? " sloppy" : "")});
    } else {
      draco.points.push_back({static_cast<double>(p.bytes), error, "qp" + std::to_string(p.setting)});
    }
  }
  PlotOptions options;
  options.title = m.name + ": rate-distortion (" + std::to_string(m.vertices) + " vertices)";
  options.x_label = "bytes (this codec: the stream prefix that decodes the level)";
  options.y_label = "RMS distance, % of the bounding-box diagonal";
  options.log_x = true;
  options.log_y = true;
  std::vector<PlotSeries> series = {iw, draco};
  if (!lod.points.empty()) series.push_back(lod);
  return RenderSvgPlot(options, series);
}

std::string Percent(const MeshComparison &m, double error) {
  return m.diagonal > 0 ? Sci(100 * error / m.diagonal) : "-";
}

std::string RatioText(double r) { return std::isfinite(r) ? Fixed(r, 2) : "-"; }

// The anchor (lod_anchor.h): per mesh and LOD, the LOD's faces, bytes and errors, this codec's best prefix
// of at most as many bytes, and the ratios of its errors to the LOD's. Empty without rate-distortion points.
Table LodTable(const std::vector<MeshComparison> &meshes) {
  Table t{{"mesh", "LOD", "LOD faces", "LOD bytes", "LOD RMS %", "LOD Hausdorff %", "prefix level", "prefix faces",
           "prefix bytes", "prefix RMS %", "prefix Hausdorff %", "RMS ratio", "Hausdorff ratio"},
          "llrrrrrrrrrrr",
          {}};
  for (const MeshComparison &m : meshes) {
    if (m.rate_distortion.empty()) continue;
    const std::vector<LodPrefixComparison> lods = CompareLodsWithPrefixes(m.rate_distortion);
    if (lods.empty()) {
      t.rows.push_back({m.name, "none: under " + std::to_string(LodAnchorOptions().min_faces) + " faces", "", "", "",
                        "", "", "", "", "", "", "", ""});
      continue;
    }
    size_t base_bytes = 0;
    for (const RdPoint &p : m.rate_distortion) {
      if (p.codec == "iwavelet" && p.setting == 0) base_bytes = p.bytes;
    }
    for (const LodPrefixComparison &c : lods) {
      std::vector<std::string> row = {m.name,
                                      "1/" + std::to_string(c.lod.setting) + (c.lod.sloppy ? " (sloppy)" : ""),
                                      std::to_string(c.lod.faces),
                                      std::to_string(c.lod.bytes),
                                      Percent(m, c.lod.error.rms),
                                      Percent(m, c.lod.error.hausdorff)};
      if (c.prefix_fits) {
        row.insert(row.end(),
                   {std::to_string(c.prefix.setting) + (c.prefix.partial ? " (cut)" : ""),
                    std::to_string(c.prefix.faces), std::to_string(c.prefix.bytes), Percent(m, c.prefix.error.rms),
                    Percent(m, c.prefix.error.hausdorff), RatioText(c.rms_ratio), RatioText(c.hausdorff_ratio)});
      } else {
        row.insert(row.end(), {"no prefix fits (base " + std::to_string(base_bytes) + " B)", "", "", "", "", "", ""});
      }
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

// Issue 19's second test, per mesh: at every budget from this codec's base to its whole stream, its best
// prefix against the best Draco stream (cl 10, one per qp) that fits. The budgets that decide are the
// base's bytes (against the largest Draco stream not above them) and the bytes of every Draco stream
// between the base and the whole stream; the last row per mesh counts where the prefix errs less.
Table LadderTable(const std::vector<MeshComparison> &meshes) {
  Table t{{"mesh", "budget", "Draco qp", "Draco bytes", "Draco RMS %", "prefix level", "prefix bytes", "prefix RMS %",
           "RMS ratio"},
          "llrrrrrrr",
          {}};
  for (const MeshComparison &m : meshes) {
    const RdPoint *base = nullptr, *whole = nullptr;
    for (const RdPoint &p : m.rate_distortion) {
      if (p.codec != "iwavelet") continue;
      if (p.setting == 0) base = &p;
      if (whole == nullptr || p.setting > whole->setting) whole = &p;
    }
    if (base == nullptr) continue;
    std::vector<LodPrefixComparison> points = ComparePointsWithPrefixes(m.rate_distortion, "draco_cl10");
    // The largest Draco stream below the base decides at the base's own budget.
    const LodPrefixComparison *below = nullptr;
    for (const LodPrefixComparison &c : points) {
      if (c.lod.bytes < base->bytes && (below == nullptr || c.lod.bytes > below->lod.bytes)) below = &c;
    }
    int better = 0, budgets = 0;
    const auto add = [&](const std::string &budget, const RdPoint &draco, const RdPoint &prefix) {
      ++budgets;
      better += prefix.error.rms < draco.error.rms ? 1 : 0;
      t.rows.push_back({m.name, budget, std::to_string(draco.setting), std::to_string(draco.bytes),
                        Percent(m, draco.error.rms), std::to_string(prefix.setting) + (prefix.partial ? " (cut)" : ""),
                        std::to_string(prefix.bytes), Percent(m, prefix.error.rms),
                        RatioText(draco.error.rms > 0 ? prefix.error.rms / draco.error.rms : 0)});
    };
    if (below != nullptr) add(std::to_string(base->bytes) + " (the base)", below->lod, *base);
    for (const LodPrefixComparison &c : points) {
      if (c.lod.bytes < base->bytes || c.lod.bytes > whole->bytes || !c.prefix_fits) continue;
      add(std::to_string(c.lod.bytes), c.lod, c.prefix);
    }
    if (budgets > 0) {
      t.rows.push_back({m.name, "prefix better at", std::to_string(better) + " of " + std::to_string(budgets), "", "",
                        "", "", "", ""});
    }
  }
  return t;
}

std::string LadderNote() {
  return "Against Draco's qp ladder (cl 10, positions only), at every budget from this codec's base to its whole "
         "stream: this codec's best mesh within the budget (a whole level's prefix or the stream cut there, as for "
         "the LODs) against the best Draco stream that fits, and the ratio of their RMS errors (below 1: the prefix "
         "is better). Draco's best error is the same from one of its streams' bytes to the next while the prefix's "
         "only falls, so the budgets that decide are the base's bytes and each Draco stream's bytes up to the whole "
         "stream's.\n";
}

std::string LodNote(const CompareOptions &options) {
  const LodAnchorOptions lod;
  std::string sizes;
  for (size_t i = 0; i < lod.divisors.size(); ++i) {
    sizes += (i == 0 ? "1/" : i + 1 == lod.divisors.size() ? " and 1/" : ", 1/") + std::to_string(lod.divisors[i]);
  }
  return "The anchor: each mesh simplified by meshoptimizer (meshopt_simplify on the original positions to " + sizes +
         " of its faces, its error cap " + Sci(lod.target_error) +
         " relative to the mesh's extent, so that the face count decides; meshopt_simplifySloppy, marked, where "
         "meshopt_simplify stops above " +
         Fixed(lod.max_overshoot, 1) + " x the target), each LOD coded by Draco cl 10 at qp " +
         std::to_string(options.quantization_bits) +
         ", positions only, its error measured against the original as this codec's. Prefix: this codec's best "
         "mesh within the LOD's bytes: its finest level whose stream prefix fits, or the stream cut at the LOD's "
         "bytes as a loader decodes it (marked cut: the level the bytes cut short, its new vertices without their "
         "details at the wavelet's prediction): of all of them, the one of the lowest RMS error. Ratio: the prefix's "
         "error over the LOD's (below 1: the prefix is better). Errors in % of the bounding-box diagonal; meshes "
         "under " +
         std::to_string(lod.min_faces) + " faces get no LODs.\n";
}

nlohmann::json ErrorJson(const ErrorStats &e) { return {{"max", e.max}, {"rms", e.rms}, {"hausdorff", e.hausdorff}}; }

}  // namespace

std::string SummaryMarkdown(const std::vector<MeshComparison> &meshes, const CompareOptions &options) {
  std::string md;
  const std::vector<std::string> header = SummaryHeader();
  for (const std::string &h : header) md += "| " + h + " ";
  md += "|\n|---|";
  for (size_t i = 1; i < header.size(); ++i) md += i + 2 >= header.size() ? "---|" : "--:|";
  md += "\n";
  for (const MeshComparison &m : meshes) {
    for (const std::string &cell : SummaryRow(m)) md += "| " + cell + " ";
    md += "|\n";
  }
  const Totals t = Sum(meshes);
  md += "| **total** | | | | | " + std::to_string(t.iwavelet) + " | | " + std::to_string(t.cl7) + " | " +
        std::to_string(t.cl10) + " | " + Fixed(t.cl10 ? static_cast<double>(t.iwavelet) / t.cl10 : 0, 3) +
        " | | | | | | " + std::to_string(t.lossless) + " of " + std::to_string(t.meshes) + " | |\n";
  const std::string base_cl = options.compression_level == EncodeOptions::kAutoCompressionLevel
                                  ? ""
                                  : " (this codec's base at cl " + std::to_string(options.compression_level) + ")";
  md += "\nqp " + std::to_string(options.quantization_bits) + base_cl + ", positions only; times are the median of " +
        std::to_string(options.runs) + " runs after a warm-up, in this process. " + std::to_string(t.above_1_5) +
        " meshes above 1.5 x Draco cl 10.\n";
  if (const Table lods = LodTable(meshes); !lods.rows.empty()) {
    md += "\n" + LodNote(options) + "\n" + Markdown(lods);
  }
  if (const Table ladder = LadderTable(meshes); !ladder.rows.empty()) {
    md += "\n" + LadderNote() + "\n" + Markdown(ladder);
  }
  if (HasAttributes(meshes)) {
    md += "\n" + AttributeNote(options) + "\n" + Markdown(AttributeTable(meshes)) + "\n" +
          Markdown(AttributeMeshTable(meshes)) + "\nBy attribute type, over the meshes:\n\n" +
          Markdown(TypeTable(meshes));
  }
  return md;
}

draco::Status WriteReport(const std::string &dir, const std::vector<MeshComparison> &meshes,
                          const CompareOptions &options) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
    return draco::Status(draco::Status::IO_ERROR, "cannot create the directory '" + dir + "'");
  }
  const std::string summary = SummaryMarkdown(meshes, options);
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/summary.md", summary));

  std::string csv =
      "mesh,codec,vertices,faces,bytes,base_bytes,connectivity_bytes,geometry_bytes,attribute_bytes,"
      "encode_ms,decode_ms,lossless,max_error,rms_error,hausdorff,diagonal,bytes_with_attributes,attributes_lossless";
  for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) csv += "," + LowerName(type) + "_bytes";
  csv += "\n";
  std::string attributes_csv =
      "mesh,attribute,type,values,bits,dropped,iwavelet_bytes,draco_cl7_bytes,draco_cl10_bytes,error_unit,error_mean,"
      "error_max,error_max_per_component,corners,skipped_corners,matched_faces,unmatched_input_faces,"
      "unmatched_decoded_faces,attributes_lossless\n";
  std::string rd = "mesh,codec,setting,bytes,vertices,faces,max_error,rms_error,hausdorff,rms_percent_of_diagonal\n";
  nlohmann::json json = {
      {"quantization_bits", options.quantization_bits}, {"runs", options.runs}, {"meshes", nlohmann::json::array()}};
  for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) {
    json["attribute_quantization_bits"][AttributeTypeName(type)] = options.attribute_bits[type];
  }
  json["texture_size"] = options.attribute_error.texture_size;
  json["iwavelet_base_cl"] = options.compression_level == EncodeOptions::kAutoCompressionLevel
                                 ? nlohmann::json("auto")
                                 : nlohmann::json(options.compression_level);
  json["attribute_totals"] = nlohmann::json::array();
  for (const auto &[type, total] : TypeTotals(meshes)) {
    json["attribute_totals"].push_back(
        {{"type", AttributeTypeName(type)},
         {"meshes", total.meshes},
         {"attributes", total.attributes},
         {"bytes", {{"iwavelet", total.bytes[0]}, {"draco_cl7", total.bytes[1]}, {"draco_cl10", total.bytes[2]}}}});
  }
  for (const MeshComparison &m : meshes) {
    nlohmann::json jm = {
        {"name", m.name},         {"path", m.path},     {"vertices", m.vertices},    {"faces", m.faces},
        {"diagonal", m.diagonal}, {"levels", m.levels}, {"base_faces", m.base_faces}};
    for (size_t ci = 0; ci < m.codecs.size(); ++ci) {
      const CodecResult &c = m.codecs[ci];
      csv += m.name + "," + c.codec + "," + std::to_string(m.vertices) + "," + std::to_string(m.faces) + "," +
             std::to_string(c.bytes) + "," + std::to_string(c.base_bytes) + "," + std::to_string(c.connectivity_bytes) +
             "," + std::to_string(c.geometry_bytes) + "," + std::to_string(c.attribute_bytes) + "," +
             Fixed(c.encode_ms, 3) + "," + Fixed(c.decode_ms, 3) + "," + (c.lossless ? "1" : "0") + "," +
             Sci(c.error.max) + "," + Sci(c.error.rms) + "," + Sci(c.error.hausdorff) + "," + Sci(m.diagonal) + "," +
             std::to_string(c.bytes_with_attributes) + "," + (c.attributes_lossless ? "1" : "0");
      for (int type = GA::POSITION + 1; type < GA::NAMED_ATTRIBUTES_COUNT; ++type) {
        csv += "," + std::to_string(TypeBytes(m, ci, type));
      }
      csv += "\n";
      jm["codecs"].push_back({{"codec", c.codec},
                              {"bytes", c.bytes},
                              {"base_bytes", c.base_bytes},
                              {"connectivity_bytes", c.connectivity_bytes},
                              {"geometry_bytes", c.geometry_bytes},
                              {"attribute_bytes", c.attribute_bytes},
                              {"encode_ms", c.encode_ms},
                              {"decode_ms", c.decode_ms},
                              {"lossless", c.lossless},
                              {"error", ErrorJson(c.error)},
                              {"bytes_with_attributes", c.bytes_with_attributes},
                              {"attributes_lossless", c.attributes_lossless}});
    }
    const FaceMatching &f = m.attribute_faces;
    jm["attributes"] = nlohmann::json::array();
    const bool same = Find(m, "iwavelet")->attributes_lossless && Find(m, "draco_cl7")->attributes_lossless;
    for (const AttributeResult &a : m.attributes) {
      nlohmann::json ja = {{"id", a.id},          {"name", a.name},      {"type", AttributeTypeName(a.type)},
                           {"values", a.values},  {"float", a.is_float}, {"bits", a.bits},
                           {"dropped", a.dropped}};
      std::string per_component;
      if (!a.dropped) {
        for (size_t ci = 0; ci < m.codecs.size(); ++ci) ja["bytes"][m.codecs[ci].codec] = a.bytes[ci];
        ja["error"] = {{"unit", AttributeErrorUnitName(a.error.unit)},
                       {"mean", a.error.mean},
                       {"max", a.error.max},
                       {"max_per_component", a.error.max_per_component},
                       {"corners", a.error.corners},
                       {"skipped_corners", a.error.skipped_corners}};
        for (const double d : a.error.max_per_component) per_component += (per_component.empty() ? "" : " ") + Sci(d);
      }
      jm["attributes"].push_back(ja);
      const auto bytes = [&](const char *codec) {
        return a.dropped ? std::string() : std::to_string(a.bytes[CodecIndex(m, codec)]);
      };
      attributes_csv +=
          m.name + "," + a.name + "," + AttributeTypeName(a.type) + "," + a.values + "," + std::to_string(a.bits) +
          "," + (a.dropped ? "1" : "0") + "," + bytes("iwavelet") + "," + bytes("draco_cl7") + "," +
          bytes("draco_cl10") + "," + (a.dropped ? "" : AttributeErrorUnitName(a.error.unit)) + "," +
          (a.dropped ? "" : Sci(a.error.mean)) + "," + (a.dropped ? "" : Sci(a.error.max)) + "," + per_component + "," +
          std::to_string(a.error.corners) + "," + std::to_string(a.error.skipped_corners) + "," +
          std::to_string(f.matched_faces) + "," + std::to_string(f.unmatched_input_faces) + "," +
          std::to_string(f.unmatched_decoded_faces) + "," + (same ? "1" : "0") + "\n";
    }
    if (!m.attributes.empty()) {
      jm["attribute_faces"] = {{"input_faces", f.input_faces},
                               {"decoded_faces", f.decoded_faces},
                               {"matched_faces", f.matched_faces},
                               {"flipped_faces", f.flipped_faces},
                               {"ambiguous_faces", f.ambiguous_faces},
                               {"unmatched_input_faces", f.unmatched_input_faces},
                               {"unmatched_decoded_faces", f.unmatched_decoded_faces}};
    }
    for (const RdPoint &p : m.rate_distortion) {
      rd += m.name + "," + p.codec + "," + std::to_string(p.setting) + "," + std::to_string(p.bytes) + "," +
            std::to_string(p.vertices) + "," + std::to_string(p.faces) + "," + Sci(p.error.max) + "," +
            Sci(p.error.rms) + "," + Sci(p.error.hausdorff) + "," +
            Sci(m.diagonal > 0 ? 100 * p.error.rms / m.diagonal : 0) + "\n";
      jm["rate_distortion"].push_back({{"codec", p.codec},
                                       {"setting", p.setting},
                                       {"bytes", p.bytes},
                                       {"vertices", p.vertices},
                                       {"faces", p.faces},
                                       {"error", ErrorJson(p.error)}});
      if (p.codec == kLodCodec) jm["rate_distortion"].back()["sloppy"] = p.sloppy;
      if (p.codec == kCutCodec) jm["rate_distortion"].back()["partial"] = p.partial;
    }
    json["meshes"].push_back(jm);
    if (!m.rate_distortion.empty()) DRACO_RETURN_IF_ERROR(WriteFile(dir + "/rd_" + m.name + ".svg", RdSvg(m)));
  }
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/results.csv", csv));
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/attributes.csv", attributes_csv));
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/rd.csv", rd));
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/results.json", json.dump(1) + "\n"));

  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>iwavelet against Draco</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:13px}"
      "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}td:first-child{text-align:left}"
      "figure{display:inline-block;margin:1em}</style>\n</head>\n<body>\n<h1>iwavelet against Draco</h1>\n<p>qp " +
      std::to_string(options.quantization_bits) + ", positions only. Data: <a href=\"results.csv\">results.csv</a>, " +
      "<a href=\"rd.csv\">rd.csv</a>, <a href=\"attributes.csv\">attributes.csv</a>, <a "
      "href=\"results.json\">results.json</a>, <a href=\"summary.md\">summary.md</a>.</p>\n"
      "<table>\n<tr>";
  for (const std::string &h : SummaryHeader()) html += "<th>" + XmlEscape(h) + "</th>";
  html += "</tr>\n";
  for (const MeshComparison &m : meshes) {
    html += "<tr>";
    for (const std::string &cell : SummaryRow(m)) html += "<td>" + XmlEscape(cell) + "</td>";
    html += "</tr>\n";
  }
  const Totals t = Sum(meshes);
  html += "<tr><th>total</th><td></td><td></td><td></td><td></td><td>" + std::to_string(t.iwavelet) +
          "</td><td></td><td>" + std::to_string(t.cl7) + "</td><td>" + std::to_string(t.cl10) + "</td><td>" +
          Fixed(t.cl10 ? static_cast<double>(t.iwavelet) / t.cl10 : 0, 3) +
          "</td><td colspan=\"7\"></td></tr>\n</table>\n";
  if (HasAttributes(meshes)) {
    html += "<h2>Attributes</h2>\n<p>" + XmlEscape(AttributeNote(options)) + "</p>\n" + Html(AttributeTable(meshes)) +
            "<p></p>\n" + Html(AttributeMeshTable(meshes)) + "<p>By attribute type, over the meshes:</p>\n" +
            Html(TypeTable(meshes));
  }
  if (const Table lods = LodTable(meshes); !lods.rows.empty()) {
    html += "<h2>Against separately simplified LODs</h2>\n<p>" + XmlEscape(LodNote(options)) + "</p>\n" + Html(lods);
  }
  if (const Table ladder = LadderTable(meshes); !ladder.rows.empty()) {
    html += "<h2>Against Draco's qp ladder</h2>\n<p>" + XmlEscape(LadderNote()) + "</p>\n" + Html(ladder);
  }
  html += "<h2>Rate-distortion</h2>\n";
  for (const MeshComparison &m : meshes) {
    if (m.rate_distortion.empty()) continue;
    html += "<figure><img src=\"rd_" + XmlEscape(m.name) + ".svg\" alt=\"rate-distortion of " + XmlEscape(m.name) +
            "\"><figcaption>" + XmlEscape(m.name) + "</figcaption></figure>\n";
  }
  html += "</body>\n</html>\n";
  return WriteFile(dir + "/index.html", html);
}

}  // namespace draco_iwavelet
