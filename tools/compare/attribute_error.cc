#include "tools/compare/attribute_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "draco/attributes/point_attribute.h"
#include "testdata/draco_reference.h"

namespace draco_iwavelet {
namespace {

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }

using GA = draco::GeometryAttribute;
using Permutation = std::array<uint8_t, 3>;  // input corner k <-> decoded corner p[k]

constexpr Permutation kRotations[3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}};
constexpr Permutation kPermutations[6] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};

// An attribute's values as doubles, as stored: values[v * components + c] (testdata::AttributeValue).
struct Values {
  const draco::PointAttribute *attribute = nullptr;
  int components = 0;
  std::vector<double> values;
  const double *At(draco::PointIndex point) const {
    const uint32_t v = attribute->mapped_index(point).value();
    return v < attribute->size() ? values.data() + size_t{v} * components : nullptr;
  }
};

Values ReadValues(const draco::PointAttribute &attribute) {
  Values out;
  out.attribute = &attribute;
  out.components = attribute.num_components();
  out.values.reserve(size_t{attribute.size()} * out.components);
  for (uint32_t v = 0; v < attribute.size(); ++v) {
    std::vector<double> value = testdata::AttributeValue(attribute, draco::AttributeValueIndex(v));
    value.resize(out.components, 0.0);
    out.values.insert(out.values.end(), value.begin(), value.end());
  }
  return out;
}

// One face on the grid: its three grid points (corner order of the face), the sort key (the least
// rotation, or for the second pass the sorted points), and the face's index.
struct GridFace {
  std::array<IntPosition, 3> points;
  std::array<int32_t, 9> key;
  uint32_t face;
};

std::array<int32_t, 9> KeyOf(const IntPosition &a, const IntPosition &b, const IntPosition &c) {
  return {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]};
}
std::array<int32_t, 9> OrientedKey(const std::array<IntPosition, 3> &p) {
  std::array<int32_t, 9> best = KeyOf(p[0], p[1], p[2]);
  best = std::min(best, KeyOf(p[1], p[2], p[0]));
  return std::min(best, KeyOf(p[2], p[0], p[1]));
}
std::array<int32_t, 9> UnorientedKey(std::array<IntPosition, 3> p) {
  std::sort(p.begin(), p.end());
  return KeyOf(p[0], p[1], p[2]);
}

struct FloatBitsHash {
  size_t operator()(const std::array<uint32_t, 3> &k) const {
    uint64_t h = 1469598103934665603ull;
    for (const uint32_t x : k) h = (h ^ x) * 1099511628211ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};
std::array<uint32_t, 3> BitsOf(const Position &p) {
  std::array<uint32_t, 3> bits;
  std::memcpy(bits.data(), p.data(), sizeof(bits));
  return bits;
}

draco::StatusOr<std::vector<Position>> PositionValues(const draco::Mesh &mesh, const char *side) {
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(GA::POSITION);
  if (pos == nullptr || pos->size() == 0) return Error(std::string("the ") + side + " mesh has no positions");
  std::vector<Position> values(pos->size());
  for (uint32_t v = 0; v < pos->size(); ++v) {
    if (!pos->ConvertValue<float, 3>(draco::AttributeValueIndex(v), values[v].data())) {
      return Error(std::string("the ") + side + " mesh's positions are not 3 numbers");
    }
  }
  return values;
}

// The faces of `mesh` on the grid, given each position value's grid point; faces with a repeated
// position value (which Draco's encoder drops) left out when `drop_repeated`.
std::vector<GridFace> GridFaces(const draco::Mesh &mesh, const std::vector<IntPosition> &grid_points,
                                bool drop_repeated) {
  const draco::PointAttribute &pos = *mesh.GetNamedAttribute(GA::POSITION);
  std::vector<GridFace> faces;
  faces.reserve(mesh.num_faces());
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
    uint32_t v[3];
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      const draco::PointIndex p = mesh.face(f)[k];
      valid = valid && (pos.is_mapping_identity() || p.value() < pos.indices_map_size());
      v[k] = valid ? pos.mapped_index(p).value() : 0;
      valid = valid && v[k] < grid_points.size();
    }
    if (!valid || (drop_repeated && (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]))) continue;
    GridFace g;
    g.points = {grid_points[v[0]], grid_points[v[1]], grid_points[v[2]]};
    g.key = OrientedKey(g.points);
    g.face = f.value();
    faces.push_back(g);
  }
  return faces;
}

struct Pair {
  uint32_t input_face, decoded_face;
  Permutation corners;
};

class Matcher {
 public:
  Matcher(const draco::Mesh &input, const draco::Mesh &decoded, const std::vector<Values> &in,
          const std::vector<Values> &out)
      : input_(input), decoded_(decoded), in_(in), out_(out) {
    // Each attribute's differences scaled by the range of its input values, so that none dominates.
    for (const Values &v : in_) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const double x : v.values) lo = std::min(lo, x), hi = std::max(hi, x);
      const double range = hi > lo ? hi - lo : 1.0;
      inverse_scale_.push_back(1.0 / (range * range));
    }
  }

  // The attribute difference of input face a and decoded face b, input corner k taken with decoded
  // corner p[k].
  double Cost(const GridFace &a, const GridFace &b, const Permutation &p) const {
    double cost = 0;
    for (int k = 0; k < 3; ++k) {
      const draco::PointIndex pa = input_.face(draco::FaceIndex(a.face))[k];
      const draco::PointIndex pb = decoded_.face(draco::FaceIndex(b.face))[p[k]];
      for (size_t i = 0; i < in_.size(); ++i) {
        const double *x = in_[i].At(pa), *y = out_[i].At(pb);
        if (x == nullptr || y == nullptr) continue;
        const int n = std::min(in_[i].components, out_[i].components);
        for (int c = 0; c < n; ++c) cost += (x[c] - y[c]) * (x[c] - y[c]) * inverse_scale_[i];
      }
    }
    return cost;
  }

  // The least cost over the permutations allowed that map the grid points onto each other, and which;
  // infinity when none does.
  double Best(const GridFace &a, const GridFace &b, bool any_orientation, Permutation *best) const {
    double least = std::numeric_limits<double>::infinity();
    bool found = false;
    const int count = any_orientation ? 6 : 3;
    for (int i = 0; i < count; ++i) {
      const Permutation &p = any_orientation ? kPermutations[i] : kRotations[i];
      if (a.points[0] != b.points[p[0]] || a.points[1] != b.points[p[1]] || a.points[2] != b.points[p[2]]) continue;
      double cost = Cost(a, b, p);
      if (std::isnan(cost)) cost = std::numeric_limits<double>::max();  // NaN values: any match will do
      if (!found || cost < least) least = cost, *best = p, found = true;
    }
    return least;
  }

  // Pairs the faces with equal keys (both sorted by key); the faces left over go to *input_left and
  // *decoded_left.
  void Match(std::vector<GridFace> *input, std::vector<GridFace> *decoded, bool any_orientation,
             std::vector<GridFace> *input_left, std::vector<GridFace> *decoded_left, std::vector<Pair> *pairs,
             uint64_t *ambiguous) const {
    const auto by_key = [](const GridFace &x, const GridFace &y) {
      return x.key != y.key ? x.key < y.key : x.face < y.face;
    };
    std::sort(input->begin(), input->end(), by_key);
    std::sort(decoded->begin(), decoded->end(), by_key);
    size_t i = 0, j = 0;
    while (i < input->size() || j < decoded->size()) {
      if (j == decoded->size() || (i < input->size() && (*input)[i].key < (*decoded)[j].key)) {
        input_left->push_back((*input)[i++]);
        continue;
      }
      if (i == input->size() || (*decoded)[j].key < (*input)[i].key) {
        decoded_left->push_back((*decoded)[j++]);
        continue;
      }
      size_t i_end = i, j_end = j;
      while (i_end < input->size() && (*input)[i_end].key == (*input)[i].key) ++i_end;
      while (j_end < decoded->size() && (*decoded)[j_end].key == (*input)[i].key) ++j_end;
      const bool several = i_end - i > 1 || j_end - j > 1;
      // Greedy: each decoded face takes the unused input face of least cost (in face order when the group
      // is too large to search).
      const bool search = (i_end - i) * (j_end - j) <= (1u << 16);
      std::vector<bool> used(i_end - i, false);
      for (size_t d = j; d < j_end; ++d) {
        size_t pick = SIZE_MAX;
        Permutation pick_corners{};
        double least = std::numeric_limits<double>::infinity();
        for (size_t a = i; a < i_end; ++a) {
          if (used[a - i]) continue;
          Permutation p{};
          const double cost = Best((*input)[a], (*decoded)[d], any_orientation, &p);
          if (pick == SIZE_MAX || cost < least) pick = a, pick_corners = p, least = cost;
          if (!search) break;
        }
        if (pick == SIZE_MAX || least == std::numeric_limits<double>::infinity()) {
          decoded_left->push_back((*decoded)[d]);
          continue;
        }
        used[pick - i] = true;
        pairs->push_back({(*input)[pick].face, (*decoded)[d].face, pick_corners});
        if (several) ++*ambiguous;
      }
      for (size_t a = i; a < i_end; ++a) {
        if (!used[a - i]) input_left->push_back((*input)[a]);
      }
      i = i_end;
      j = j_end;
    }
  }

 private:
  const draco::Mesh &input_, &decoded_;
  const std::vector<Values> &in_, &out_;
  std::vector<double> inverse_scale_;
};

AttributeErrorUnit UnitOf(const draco::PointAttribute &a) {
  if (a.attribute_type() == GA::NORMAL && a.num_components() >= 3) return AttributeErrorUnit::kDegrees;
  if (a.attribute_type() == GA::TEX_COORD && (a.data_type() == draco::DT_FLOAT32 || a.data_type() == draco::DT_FLOAT64))
    return AttributeErrorUnit::kTexels;
  return AttributeErrorUnit::kAbsolute;
}

}  // namespace

const char *AttributeErrorUnitName(AttributeErrorUnit unit) {
  switch (unit) {
    case AttributeErrorUnit::kDegrees:
      return "degrees";
    case AttributeErrorUnit::kTexels:
      return "texels";
    default:
      return "absolute";
  }
}

draco::StatusOr<AttributeErrors> MeasureAttributeErrors(const draco::Mesh &input, const draco::Mesh &decoded,
                                                        const QuantizationParams &grid,
                                                        const std::vector<int> &attribute_ids,
                                                        const AttributeErrorOptions &options) {
  // The attributes on both sides.
  std::vector<Values> in, out;
  for (const int id : attribute_ids) {
    const draco::PointAttribute *a = id >= 0 && id < input.num_attributes() ? input.attribute(id) : nullptr;
    if (a == nullptr || a->attribute_type() == GA::POSITION) {
      return Error("input attribute " + std::to_string(id) + " is not an attribute besides the positions");
    }
    const draco::PointAttribute *b = decoded.GetAttributeByUniqueId(a->unique_id());
    if (b == nullptr || b->attribute_type() != a->attribute_type()) {
      int place = 0;
      while (input.GetNamedAttributeId(a->attribute_type(), place) != id) ++place;
      b = decoded.GetNamedAttribute(a->attribute_type(), place);
    }
    if (b == nullptr) return Error("the decoded mesh has no attribute " + std::to_string(id));
    in.push_back(ReadValues(*a));
    out.push_back(ReadValues(*b));
  }

  // Both sides' positions on the grid.
  DRACO_ASSIGN_OR_RETURN(const std::vector<Position> input_values, PositionValues(input, "input"));
  DRACO_ASSIGN_OR_RETURN(const std::vector<Position> decoded_values, PositionValues(decoded, "decoded"));
  DRACO_ASSIGN_OR_RETURN(const std::vector<IntPosition> input_points, Quantize(grid, input_values));
  DRACO_ASSIGN_OR_RETURN(const std::vector<Position> dequantized, Dequantize(grid, input_points));
  std::unordered_map<std::array<uint32_t, 3>, IntPosition, FloatBitsHash> point_of;
  point_of.reserve(dequantized.size());
  for (size_t v = 0; v < dequantized.size(); ++v) point_of.emplace(BitsOf(dequantized[v]), input_points[v]);
  std::vector<IntPosition> decoded_points(decoded_values.size());
  for (size_t v = 0; v < decoded_values.size(); ++v) {
    const auto it = point_of.find(BitsOf(decoded_values[v]));
    if (it != point_of.end()) {
      decoded_points[v] = it->second;
    } else {  // not a value the input quantizes to: its nearest grid point
      DRACO_ASSIGN_OR_RETURN(const std::vector<IntPosition> q, Quantize(grid, {decoded_values[v]}));
      decoded_points[v] = q[0];
    }
  }

  // The faces matched: first with their orientation, then the rest with either.
  AttributeErrors result;
  std::vector<GridFace> input_faces = GridFaces(input, input_points, true);
  std::vector<GridFace> decoded_faces = GridFaces(decoded, decoded_points, false);
  result.faces.input_faces = input_faces.size();
  result.faces.decoded_faces = decoded.num_faces();
  const Matcher matcher(input, decoded, in, out);
  std::vector<Pair> pairs;
  std::vector<GridFace> input_left, decoded_left, input_unmatched, decoded_unmatched;
  matcher.Match(&input_faces, &decoded_faces, false, &input_left, &decoded_left, &pairs, &result.faces.ambiguous_faces);
  const size_t oriented = pairs.size();
  for (GridFace &g : input_left) g.key = UnorientedKey(g.points);
  for (GridFace &g : decoded_left) g.key = UnorientedKey(g.points);
  matcher.Match(&input_left, &decoded_left, true, &input_unmatched, &decoded_unmatched, &pairs,
                &result.faces.ambiguous_faces);
  result.faces.matched_faces = pairs.size();
  result.faces.flipped_faces = pairs.size() - oriented;
  result.faces.unmatched_input_faces = input_unmatched.size();
  result.faces.unmatched_decoded_faces = result.faces.decoded_faces - pairs.size();

  // The errors over the matched corners.
  constexpr double kDegreesPerRadian = 57.29577951308232;
  for (size_t i = 0; i < in.size(); ++i) {
    AttributeError e;
    e.unit = UnitOf(*in[i].attribute);
    const int n = std::min(in[i].components, out[i].components);
    e.max_per_component.assign(n, 0.0);
    double sum = 0;
    for (const Pair &pair : pairs) {
      for (int k = 0; k < 3; ++k) {
        const double *x = in[i].At(input.face(draco::FaceIndex(pair.input_face))[k]);
        const double *y = out[i].At(decoded.face(draco::FaceIndex(pair.decoded_face))[pair.corners[k]]);
        if (x == nullptr || y == nullptr) {
          ++e.skipped_corners;
          continue;
        }
        double d2 = 0, corner_max = 0;
        for (int c = 0; c < n; ++c) {
          const double d = std::abs(x[c] - y[c]);
          e.max_per_component[c] = std::max(e.max_per_component[c], d);
          corner_max = std::max(corner_max, d);
          d2 += d * d;
          if (e.unit == AttributeErrorUnit::kAbsolute) sum += d;
        }
        double value = corner_max;
        if (e.unit == AttributeErrorUnit::kDegrees) {
          const double lx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
          const double ly = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
          if (!(lx > 0) || !(ly > 0)) {
            ++e.skipped_corners;
            continue;
          }
          const double cx = x[1] * y[2] - x[2] * y[1], cy = x[2] * y[0] - x[0] * y[2], cz = x[0] * y[1] - x[1] * y[0];
          value = kDegreesPerRadian *
                  std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
          sum += value;
        } else if (e.unit == AttributeErrorUnit::kTexels) {
          value = options.texture_size * std::sqrt(d2);
          sum += value;
        }
        e.max = std::max(e.max, value);
        ++e.corners;
      }
    }
    const double count =
        static_cast<double>(e.corners) * (e.unit == AttributeErrorUnit::kAbsolute ? std::max(n, 1) : 1);
    e.mean = e.corners > 0 ? sum / count : 0;
    result.errors.push_back(std::move(e));
  }
  return result;
}

}  // namespace draco_iwavelet
