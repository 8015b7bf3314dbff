#include "tools/compare/report.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>

#include "nlohmann/json.hpp"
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

draco::Status WriteFile(const std::string &path, const std::string &text) {
  if (tools::WriteFileAtomically(path, text)) return draco::OkStatus();
  return draco::Status(draco::Status::IO_ERROR, "cannot write '" + path + "'");
}

std::string RdSvg(const MeshComparison &m) {
  PlotSeries iw{"iwavelet, level by level", "#d62728", {}}, draco{"Draco cl 10, qp 4..16", "#1f77b4", {}};
  for (const RdPoint &p : m.rate_distortion) {
    const double error = m.diagonal > 0 ? 100 * p.error.rms / m.diagonal : p.error.rms;
    if (p.codec == "iwavelet") {
      iw.points.push_back({static_cast<double>(p.bytes), error, "L" + std::to_string(p.setting)});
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
  return RenderSvgPlot(options, {iw, draco});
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
  md += "\nqp " + std::to_string(options.quantization_bits) + ", positions only; times are the median of " +
        std::to_string(options.runs) + " runs after a warm-up, in this process. " + std::to_string(t.above_1_5) +
        " meshes above 1.5 x Draco cl 10.\n";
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
      "encode_ms,decode_ms,lossless,max_error,rms_error,hausdorff,diagonal\n";
  std::string rd = "mesh,codec,setting,bytes,vertices,faces,max_error,rms_error,hausdorff,rms_percent_of_diagonal\n";
  nlohmann::json json = {
      {"quantization_bits", options.quantization_bits}, {"runs", options.runs}, {"meshes", nlohmann::json::array()}};
  for (const MeshComparison &m : meshes) {
    nlohmann::json jm = {
        {"name", m.name},         {"path", m.path},     {"vertices", m.vertices},    {"faces", m.faces},
        {"diagonal", m.diagonal}, {"levels", m.levels}, {"base_faces", m.base_faces}};
    for (const CodecResult &c : m.codecs) {
      csv += m.name + "," + c.codec + "," + std::to_string(m.vertices) + "," + std::to_string(m.faces) + "," +
             std::to_string(c.bytes) + "," + std::to_string(c.base_bytes) + "," + std::to_string(c.connectivity_bytes) +
             "," + std::to_string(c.geometry_bytes) + "," + std::to_string(c.attribute_bytes) + "," +
             Fixed(c.encode_ms, 3) + "," + Fixed(c.decode_ms, 3) + "," + (c.lossless ? "1" : "0") + "," +
             Sci(c.error.max) + "," + Sci(c.error.rms) + "," + Sci(c.error.hausdorff) + "," + Sci(m.diagonal) + "\n";
      jm["codecs"].push_back({{"codec", c.codec},
                              {"bytes", c.bytes},
                              {"base_bytes", c.base_bytes},
                              {"connectivity_bytes", c.connectivity_bytes},
                              {"geometry_bytes", c.geometry_bytes},
                              {"attribute_bytes", c.attribute_bytes},
                              {"encode_ms", c.encode_ms},
                              {"decode_ms", c.decode_ms},
                              {"lossless", c.lossless},
                              {"error", ErrorJson(c.error)}});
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
    }
    json["meshes"].push_back(jm);
    if (!m.rate_distortion.empty()) DRACO_RETURN_IF_ERROR(WriteFile(dir + "/rd_" + m.name + ".svg", RdSvg(m)));
  }
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/results.csv", csv));
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/rd.csv", rd));
  DRACO_RETURN_IF_ERROR(WriteFile(dir + "/results.json", json.dump(1) + "\n"));

  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>iwavelet against Draco</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;font-size:13px}"
      "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}td:first-child{text-align:left}"
      "figure{display:inline-block;margin:1em}</style>\n</head>\n<body>\n<h1>iwavelet against Draco</h1>\n<p>qp " +
      std::to_string(options.quantization_bits) + ", positions only. Data: <a href=\"results.csv\">results.csv</a>, " +
      "<a href=\"rd.csv\">rd.csv</a>, <a href=\"results.json\">results.json</a>, <a "
      "href=\"summary.md\">summary.md</a>.</p>\n"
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
