#include "draco_iwavelet/mesh/input_check.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "draco/attributes/point_attribute.h"
#include "draco/core/decoder_buffer.h"
#include "draco/core/draco_types.h"
#include "draco/io/file_utils.h"
#include "draco/io/mesh_io.h"
#include "draco/io/parser_utils.h"

namespace draco_iwavelet {
namespace {

namespace parser = draco::parser;

draco::Status Error(const std::string &message) { return draco::Status(draco::Status::DRACO_ERROR, message); }
draco::Status IoError(const std::string &message) { return draco::Status(draco::Status::IO_ERROR, message); }

std::string Quoted(const std::string &path) { return "'" + path + "'"; }

std::string FloatText(double v) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", v);
  return text;
}

std::string AxisName(int component) {
  return component < 3 ? std::string(1, "xyz"[component]) : "component " + std::to_string(component);
}

std::string DataTypeName(draco::DataType type) {
  switch (type) {
    case draco::DT_INT8:
      return "int8";
    case draco::DT_UINT8:
      return "uint8";
    case draco::DT_INT16:
      return "int16";
    case draco::DT_UINT16:
      return "uint16";
    case draco::DT_INT32:
      return "int32";
    case draco::DT_UINT32:
      return "uint32";
    case draco::DT_INT64:
      return "int64";
    case draco::DT_UINT64:
      return "uint64";
    case draco::DT_FLOAT64:
      return "64-bit floats";
    case draco::DT_BOOL:
      return "bool";
    default:
      return "Draco data type " + std::to_string(type);
  }
}

// A point index as the file may have meant it: 4294967295 is -1 read as unsigned.
std::string PointIndexText(uint32_t p) {
  std::string text = std::to_string(p);
  if (p > kMaxInputPoints) {
    text += " (" + std::to_string(static_cast<int64_t>(p) - (int64_t{1} << 32)) + " as a signed int)";
  }
  return text;
}

// The whole of a regular file.
template <class Byte>
draco::Status ReadWholeFile(const std::string &path, std::vector<Byte> *data) {
  std::error_code error;
  const uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return IoError("cannot read the file: " + error.message());
  try {
    data->resize(static_cast<size_t>(size));
  } catch (const std::exception &) {
    return IoError("the file (" + std::to_string(size) + " bytes) does not fit in memory");
  }
  FILE *file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return IoError(std::string("cannot read the file: ") + std::strerror(errno));
  const size_t read = data->empty() ? 0 : std::fread(data->data(), 1, data->size(), file);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed || read != data->size()) return IoError("cannot read the file (it changed, or a read failed)");
  return draco::OkStatus();
}

// Line numbers (1-based) of offsets into a buffer, for offsets that only grow; a line ends at '\n'.
class LineCounter {
 public:
  explicit LineCounter(const std::vector<char> &data) : data_(data) {}
  int64_t LineAt(int64_t offset) {
    line_ += std::count(data_.begin() + offset_, data_.begin() + offset, '\n');
    offset_ = offset;
    return line_;
  }

 private:
  const std::vector<char> &data_;
  int64_t offset_ = 0, line_ = 1;
};

// ---------------------------------------------------------------------------------------------------------
// PLY, as draco/io/ply_reader.cc and ply_decoder.cc (1.5.5) read it, with Draco's own parser functions.

struct PlyProperty {
  std::string name, type_name;
  draco::DataType type = draco::DT_INVALID, list_type = draco::DT_INVALID;
  bool is_list() const { return list_type != draco::DT_INVALID; }
};

struct PlyElement {
  std::string name;
  int64_t count = 0;
  std::vector<PlyProperty> properties;
  // PlyElement::GetPropertyByName: the last property of that name.
  int PropertyIndex(const std::string &property_name) const {
    for (int i = static_cast<int>(properties.size()) - 1; i >= 0; --i) {
      if (properties[i].name == property_name) return i;
    }
    return -1;
  }
  const PlyProperty *Property(const std::string &property_name) const {
    const int i = PropertyIndex(property_name);
    return i < 0 ? nullptr : &properties[i];
  }
};

// PlyReader::SplitWords.
std::vector<std::string> SplitWords(const std::string &line) {
  std::vector<std::string> words;
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::string::size_type start = 0, end = 0;
  while ((end = line.find_first_of(" \t\n\v\f\r", start)) != std::string::npos) {
    const std::string word = line.substr(start, end - start);
    if (!std::all_of(word.begin(), word.end(), is_space)) words.push_back(word);
    start = end + 1;
  }
  const std::string last = line.substr(start);
  if (!std::all_of(last.begin(), last.end(), is_space)) words.push_back(last);
  return words;
}

// PlyReader::GetDataTypeFromString.
draco::DataType PlyDataType(const std::string &name) {
  if (name == "char" || name == "int8") return draco::DT_INT8;
  if (name == "uchar" || name == "uint8") return draco::DT_UINT8;
  if (name == "short" || name == "int16") return draco::DT_INT16;
  if (name == "ushort" || name == "uint16") return draco::DT_UINT16;
  if (name == "int" || name == "int32") return draco::DT_INT32;
  if (name == "uint" || name == "uint32") return draco::DT_UINT32;
  if (name == "float" || name == "float32") return draco::DT_FLOAT32;
  if (name == "double" || name == "float64") return draco::DT_FLOAT64;
  return draco::DT_INVALID;
}

bool IsFloatType(draco::DataType type) { return type == draco::DT_FLOAT32 || type == draco::DT_FLOAT64; }

// The range of an integer PLY type.
void IntegerTypeRange(draco::DataType type, double *lo, double *hi) {
  switch (type) {
    case draco::DT_INT8:
      *lo = -128, *hi = 127;
      return;
    case draco::DT_UINT8:
      *lo = 0, *hi = 255;
      return;
    case draco::DT_INT16:
      *lo = -32768, *hi = 32767;
      return;
    case draco::DT_UINT16:
      *lo = 0, *hi = 65535;
      return;
    case draco::DT_INT32:
      *lo = -2147483648.0, *hi = 2147483647.0;
      return;
    default:
      *lo = 0, *hi = 4294967295.0;
      return;
  }
}

// A value of a binary PLY property of `type` at `data`, as a double (exact for every PLY type).
double BinaryValue(draco::DataType type, const char *data) {
  switch (type) {
    case draco::DT_INT8: {
      int8_t v;
      std::memcpy(&v, data, 1);
      return v;
    }
    case draco::DT_UINT8: {
      uint8_t v;
      std::memcpy(&v, data, 1);
      return v;
    }
    case draco::DT_INT16: {
      int16_t v;
      std::memcpy(&v, data, 2);
      return v;
    }
    case draco::DT_UINT16: {
      uint16_t v;
      std::memcpy(&v, data, 2);
      return v;
    }
    case draco::DT_INT32: {
      int32_t v;
      std::memcpy(&v, data, 4);
      return v;
    }
    case draco::DT_UINT32: {
      uint32_t v;
      std::memcpy(&v, data, 4);
      return v;
    }
    case draco::DT_FLOAT32: {
      float v;
      std::memcpy(&v, data, 4);
      return v;
    }
    default: {
      double v;
      std::memcpy(&v, data, 8);
      return v;
    }
  }
}

// The face element's vertex index list, checked as PlyDecoder::DecodeFaceData reads it (polygons of 3 or
// more indices, each converted to uint32 from the property's type).
class PlyFaceIndexCheck {
 public:
  PlyFaceIndexCheck(const PlyProperty &property, int64_t num_vertices)
      : property_(property), num_vertices_(num_vertices) {}

  // A list of `size` values starts at `entry`.
  draco::Status BeginList(int64_t entry, int64_t size) {
    entry_ = entry, size_ = size, corner_ = 0;
    if (size < 3) return draco::OkStatus();  // skipped by Draco
    // Draco reads the values at int offsets (static_cast<int>(list offset + k)).
    if (num_values_ + size - 1 > kMaxInputPoints) return Error("the faces hold more than 2^31 vertex indices");
    num_faces_ += size - 2;
    if (num_faces_ > kMaxInputFaces) {
      return Error("the faces make more than " + std::to_string(kMaxInputFaces) + " triangles");
    }
    return draco::OkStatus();
  }
  // The next value of the list: as parsed (ASCII: an int32, or a float for float types; binary: the raw
  // value of the property's type).
  draco::Status Value(double value, bool parsed_as_int) {
    const int64_t corner = corner_++;
    ++num_values_;
    if (size_ < 3) return draco::OkStatus();
    const bool whole = std::isfinite(value) && value == std::floor(value);
    const auto where = [&] {
      return "face " + std::to_string(entry_) + " of the PLY has vertex index " +
             (whole && std::fabs(value) < 1e18 ? std::to_string(static_cast<int64_t>(value)) : FloatText(value)) +
             " at corner " + std::to_string(corner);
    };
    if (!whole) return Error(where() + ", which is no whole number");
    if (parsed_as_int && !IsFloatType(property_.type)) {
      // Draco converts the parsed int to the property's type (undefined outside its range).
      double lo, hi;
      IntegerTypeRange(property_.type, &lo, &hi);
      if (value < lo || value > hi) return Error(where() + ", which does not fit its type " + property_.type_name);
    }
    if (value < 0 || value >= static_cast<double>(num_vertices_)) {
      return Error(where() + ", but the file has " + std::to_string(num_vertices_) + " vertices");
    }
    return draco::OkStatus();
  }

 private:
  const PlyProperty &property_;
  const int64_t num_vertices_;
  int64_t entry_ = 0, size_ = 0, corner_ = 0;
  int64_t num_values_ = 0, num_faces_ = 0;
};

draco::Status PrescanPly(const std::vector<char> &data) {
  draco::DecoderBuffer buffer;
  buffer.Init(data.data(), data.size());
  // PlyReader::Read: "ply", the format line, the header.
  std::string value;
  if (!parser::ParseString(&buffer, &value) || value != "ply") return Error("not a PLY file (no 'ply' first)");
  parser::SkipLine(&buffer);
  parser::ParseLine(&buffer, &value);
  const std::vector<std::string> format_words = SplitWords(value);
  if (format_words.size() < 3 || format_words[0] != "format") return Error("the PLY has no valid format line");
  if (format_words[2] != "1.0") return Error("PLY version " + format_words[2] + " is not supported");
  if (format_words[1] == "binary_big_endian") return Error("big-endian binary PLY is not supported");
  const bool ascii = format_words[1] == "ascii";  // Draco reads any other format as little endian

  std::vector<PlyElement> elements;
  while (true) {
    // ParseEndHeader, then ParseElement and ParseProperty on the same line (else SkipLine): each takes the
    // line as ParseLine does.
    parser::SkipWhitespace(&buffer);
    std::array<char, 10> end;
    if (!buffer.Peek(&end)) return Error("the PLY header has no end_header");
    if (std::memcmp(end.data(), "end_header", 10) == 0) {
      parser::SkipLine(&buffer);
      break;
    }
    std::string line;
    parser::ParseLine(&buffer, &line);
    const std::vector<std::string> words = SplitWords(line);
    if (words.size() >= 3 && words[0] == "element") {
      PlyElement element;
      element.name = words[1];
      element.count = std::strtoll(words[2].c_str(), nullptr, 10);
      elements.push_back(element);
      continue;
    }
    if (elements.empty() || words.size() < 3 || words[0] != "property") continue;
    PlyProperty property;
    if (words[1] != "list") {
      property.type_name = words[1];
      property.name = words[2];
    } else if (words.size() >= 5) {
      property.type_name = words[3];
      property.name = words[4];
      property.list_type = PlyDataType(words[2]);
      if (property.list_type == draco::DT_INVALID) return Error("unknown PLY list type '" + words[2] + "'");
    } else {
      continue;
    }
    property.type = PlyDataType(property.type_name);
    if (property.type == draco::DT_INVALID) return Error("unknown PLY property type '" + property.type_name + "'");
    elements.back().properties.push_back(property);
  }

  // Counts Draco takes as int and reserves memory for (count * size bytes a scalar property, as int).
  for (const PlyElement &element : elements) {
    if (element.properties.empty()) continue;
    if (element.count < 0 || element.count > kMaxInputPoints) {
      return Error("PLY element '" + element.name + "' declares " + std::to_string(element.count) + " entries");
    }
    for (const PlyProperty &property : element.properties) {
      if (!property.is_list() && draco::DataTypeLength(property.type) * element.count > kMaxInputPoints) {
        return Error("PLY element '" + element.name + "' has too many entries for Draco's reader (" +
                     std::to_string(element.count) + ")");
      }
    }
  }
  // PlyReader::GetElementByName: the last element of that name.
  const PlyElement *vertex = nullptr;
  const PlyElement *face = nullptr;
  for (const PlyElement &element : elements) {
    if (element.name == "vertex") vertex = &element;
    if (element.name == "face") face = &element;
  }
  // PlyDecoder::DecodeVertexData reads these as one value per vertex (positions when x, y and z are there,
  // normals when nx, ny and nz are floats, each colour); a list there would be read out of its bounds.
  if (vertex != nullptr) {
    const auto all_there = [&](std::initializer_list<const char *> names, bool floats_only) {
      for (const char *name : names) {
        const PlyProperty *p = vertex->Property(name);
        if (p == nullptr || (floats_only && p->type != draco::DT_FLOAT32)) return false;
      }
      return true;
    };
    std::vector<const char *> read;
    if (all_there({"x", "y", "z"}, false)) read.insert(read.end(), {"x", "y", "z"});
    if (all_there({"nx", "ny", "nz"}, true)) read.insert(read.end(), {"nx", "ny", "nz"});
    for (const char *name : {"red", "green", "blue", "alpha"}) read.push_back(name);
    for (const char *name : read) {
      const PlyProperty *p = vertex->Property(name);
      if (p != nullptr && p->is_list()) return Error("PLY vertex property '" + std::string(name) + "' is a list");
    }
  }
  // The face indices (PlyDecoder::DecodeFaceData: "vertex_indices", else "vertex_index"; not a list: no faces).
  int index_property = -1;
  if (face != nullptr) {
    index_property = face->PropertyIndex("vertex_indices");
    if (index_property < 0) index_property = face->PropertyIndex("vertex_index");
    if (index_property >= 0 && !face->properties[index_property].is_list()) index_property = -1;
  }
  // Without a vertex element Draco's reader fails by itself, before it uses the faces.
  if (vertex == nullptr) index_property = -1;

  // PlyReader::ParseElementDataAscii / ParseElementData, element by element, entry by entry.
  for (const PlyElement &element : elements) {
    if (element.properties.empty()) continue;
    const bool is_face = &element == face && index_property >= 0;
    std::unique_ptr<PlyFaceIndexCheck> check;
    if (is_face) check = std::make_unique<PlyFaceIndexCheck>(element.properties[index_property], vertex->count);
    const std::string in = "PLY element '" + element.name + "'";
    if (!ascii) {
      // Fixed-size entries (no list): one bounds check for the whole element.
      int64_t entry_bytes = 0;
      bool has_list = false;
      for (const PlyProperty &p : element.properties) {
        has_list = has_list || p.is_list();
        entry_bytes += draco::DataTypeLength(p.type);
      }
      if (!has_list) {
        if (element.count > buffer.remaining_size() / std::max<int64_t>(entry_bytes, 1)) {
          return Error("the binary PLY data ends inside " + in + " (" + std::to_string(element.count) + " entries of " +
                       std::to_string(entry_bytes) + " bytes)");
        }
        buffer.Advance(element.count * entry_bytes);
        continue;
      }
    }
    for (int64_t entry = 0; entry < element.count; ++entry) {
      for (int i = 0; i < static_cast<int>(element.properties.size()); ++i) {
        const PlyProperty &p = element.properties[i];
        const bool checked = is_face && i == index_property;
        const auto where = [&] { return in + ", entry " + std::to_string(entry) + ", property '" + p.name + "'"; };
        if (ascii) {
          int32_t num_values = 1;
          if (p.is_list()) {
            parser::SkipWhitespace(&buffer);
            if (!parser::ParseSignedInt(&buffer, &num_values)) return Error("no list length in " + where());
            if (checked) DRACO_RETURN_IF_ERROR(check->BeginList(entry, num_values));
          }
          for (int32_t v = 0; v < num_values; ++v) {
            parser::SkipWhitespace(&buffer);
            if (IsFloatType(p.type)) {
              float x;
              if (!parser::ParseFloat(&buffer, &x)) {
                return Error("the ASCII PLY data ends or has no number in " + where());
              }
              if (checked) DRACO_RETURN_IF_ERROR(check->Value(x, false));
            } else {
              int32_t x;
              if (!parser::ParseSignedInt(&buffer, &x)) {
                return Error("the ASCII PLY data ends or has no integer in " + where());
              }
              if (checked) DRACO_RETURN_IF_ERROR(check->Value(x, true));
            }
          }
          continue;
        }
        const int64_t size = draco::DataTypeLength(p.type);
        int64_t num_values = 1;
        if (p.is_list()) {
          // Draco decodes the length's bytes into an int64 (whatever the list type).
          const int64_t length_bytes = draco::DataTypeLength(p.list_type);
          num_values = 0;
          if (!buffer.Decode(&num_values, length_bytes)) return Error("the binary PLY data ends in " + where());
          if (num_values < 0) return Error("a list of " + std::to_string(num_values) + " values in " + where());
        }
        if (num_values > buffer.remaining_size() / size) return Error("the binary PLY data ends in " + where());
        if (checked) DRACO_RETURN_IF_ERROR(check->BeginList(entry, num_values));
        if (checked) {
          for (int64_t v = 0; v < num_values; ++v) {
            DRACO_RETURN_IF_ERROR(check->Value(BinaryValue(p.type, buffer.data_head() + v * size), false));
          }
        }
        buffer.Advance(num_values * size);
      }
    }
  }
  return draco::OkStatus();
}

// ---------------------------------------------------------------------------------------------------------
// OBJ, as draco/io/obj_decoder.cc (1.5.5) reads it: two passes over the file, the first counting
// definitions (and triangles by the words of each face line), the second reading them into attributes
// sized by the first. Lines both passes must read alike, and indices, are checked here.

struct ObjCounts {
  int64_t positions = 0, tex_coords = 0, normals = 0, faces = 0;
};

// ObjDecoder::ParseVertexIndices.
bool ParseObjVertexIndices(draco::DecoderBuffer *buffer, std::array<int32_t, 3> *out) {
  parser::SkipCharacters(buffer, " \t");
  if (!parser::ParseSignedInt(buffer, &(*out)[0]) || (*out)[0] == 0) return false;
  (*out)[1] = (*out)[2] = 0;
  char c;
  if (!buffer->Peek(&c)) return true;
  if (c != '/') return true;
  buffer->Advance(1);
  if (!buffer->Peek(&c)) return false;
  if (c != '/') {
    if (!parser::ParseSignedInt(buffer, &(*out)[1]) || (*out)[1] == 0) return false;
  }
  if (!buffer->Peek(&c)) return true;
  if (c == '/') {
    buffer->Advance(1);
    if (!parser::ParseSignedInt(buffer, &(*out)[2]) || (*out)[2] == 0) return false;
  }
  return true;
}

// The words of a face line as ObjDecoder::ParseFace counts them in its first pass, from just after the 'f'.
int CountObjFaceWords(draco::DecoderBuffer *buffer) {
  parser::SkipWhitespace(buffer);
  int count = 0;
  bool is_end = false;
  char c;
  while (buffer->Peek(&c) && c != '\n') {
    if (parser::PeekWhitespace(buffer, &is_end)) {
      buffer->Advance(1);
    } else {
      ++count;
      while (!parser::PeekWhitespace(buffer, &is_end) && !is_end) buffer->Advance(1);
    }
  }
  parser::SkipLine(buffer);
  return count;
}

// An index of a face corner (1-based, negative: counted back from the last value defined so far) against
// `so_far` values before the face line and `total` in the file.
draco::Status CheckObjIndex(int32_t index, int64_t so_far, int64_t total, const char *what, int64_t line) {
  const int64_t value = index > 0 ? int64_t{index} - 1 : so_far + index;
  if (value >= 0 && value < total) return draco::OkStatus();
  const std::string head =
      "line " + std::to_string(line) + ": the face refers to " + what + " " + std::to_string(index);
  if (index < 0) return Error(head + ", but only " + std::to_string(so_far) + " come before it");
  return Error(head + ", but the file has " + std::to_string(total));
}

// One pass of ObjDecoder::DecodeInternal over `data`: `counting` the first (into *counts), else the second
// (with the first's `totals`, checking every face's indices and that it reads the triangles the first
// counted).
draco::Status ScanObjPass(const std::vector<char> &data, const std::string &path, bool counting,
                          const ObjCounts &totals, ObjCounts *counts) {
  draco::DecoderBuffer buffer;
  buffer.Init(data.data(), data.size());
  LineCounter lines(data);
  *counts = ObjCounts();
  while (true) {
    // ObjDecoder::ParseDefinition.
    parser::SkipWhitespace(&buffer);
    char c;
    if (!buffer.Peek(&c)) break;
    const int64_t line = lines.LineAt(buffer.decoded_size());
    std::array<char, 2> c2;
    std::array<char, 6> c6;
    const bool has2 = buffer.Peek(&c2), has6 = buffer.Peek(&c6);
    if (c == '#') {
      parser::SkipLine(&buffer);
    } else if (has2 && c2[0] == 'v' && (c2[1] == ' ' || c2[1] == 'n' || c2[1] == 't')) {
      // Positions, normals, texture coordinates: counted (the second pass parses their numbers, whose
      // errors Draco reports itself).
      ++(c2[1] == ' ' ? counts->positions : c2[1] == 'n' ? counts->normals : counts->tex_coords);
      buffer.Advance(2);
      parser::SkipLine(&buffer);
    } else if (c == 'f') {
      buffer.Advance(1);
      draco::DecoderBuffer words_buffer = buffer;
      const int words = CountObjFaceWords(&words_buffer);
      if (words < 3 || words > 8) {
        return Error("line " + std::to_string(line) + ": a face of " + std::to_string(words) +
                     " words; Draco's reader takes 3 to 8 vertex indices");
      }
      if (counting) {
        counts->faces += words - 2;
        if (counts->faces > kMaxInputFaces) {
          return Error("the faces make more than " + std::to_string(kMaxInputFaces) + " triangles");
        }
        buffer = words_buffer;
        continue;
      }
      std::array<std::array<int32_t, 3>, 8> indices;
      int num_indices = 0;
      while (num_indices < 8 && ParseObjVertexIndices(&buffer, &indices[num_indices])) ++num_indices;
      parser::SkipLine(&buffer);
      if (num_indices < 3) return Error("line " + std::to_string(line) + ": a face without 3 vertex indices");
      if (num_indices != words || buffer.decoded_size() != words_buffer.decoded_size()) {
        // Draco's first pass counted triangles (and points) for every word, its second sets fewer.
        return Error("line " + std::to_string(line) + ": a face line of " + std::to_string(words) + " words of which " +
                     std::to_string(num_indices) +
                     " are vertex indices (text after the indices?): Draco's reader "
                     "would leave corners without a vertex");
      }
      counts->faces += num_indices - 2;
      for (int i = 0; i < num_indices; ++i) {
        DRACO_RETURN_IF_ERROR(CheckObjIndex(indices[i][0], counts->positions, totals.positions, "position", line));
        if (totals.tex_coords > 0 && indices[i][1] != 0) {
          DRACO_RETURN_IF_ERROR(
              CheckObjIndex(indices[i][1], counts->tex_coords, totals.tex_coords, "texture coordinate", line));
        }
        if (totals.normals > 0 && indices[i][2] != 0) {
          DRACO_RETURN_IF_ERROR(CheckObjIndex(indices[i][2], counts->normals, totals.normals, "normal", line));
        }
      }
    } else if (has6 && std::memcmp(c6.data(), "usemtl", 6) == 0) {
      // ObjDecoder::ParseMaterial: a line without a name is taken, then refused, and the line after it is
      // skipped as unknown; in the second pass only when the file has materials.
      buffer.Advance(6);
      draco::DecoderBuffer line_buffer = parser::ParseLineIntoDecoderBuffer(&buffer);
      parser::SkipWhitespace(&line_buffer);
      std::string name;
      parser::ParseLine(&line_buffer, &name);
      if (name.empty()) {
        return Error("line " + std::to_string(line) +
                     ": 'usemtl' without a material name (Draco's reader "
                     "would skip the next line in one of its passes)");
      }
    } else if (has6 && std::memcmp(c6.data(), "mtllib", 6) == 0) {
      // ObjDecoder::ParseMaterialLib reads the file it names (next to the OBJ) with ReadFileToBuffer.
      buffer.Advance(6);
      draco::DecoderBuffer line_buffer = parser::ParseLineIntoDecoderBuffer(&buffer);
      parser::SkipWhitespace(&line_buffer);
      std::string name;
      parser::ParseString(&line_buffer, &name);
      if (counting && !name.empty()) {
        const std::string material_path = draco::GetFullPath(name, path);
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(material_path, error);
        if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
          return Error("line " + std::to_string(line) + ": 'mtllib' names " + Quoted(material_path) +
                       ", which is not a regular file");
        }
      }
    } else if (has2 && c2[0] == 'o' && c2[1] == ' ') {
      buffer.Advance(1);
      parser::ParseLineIntoDecoderBuffer(&buffer);
    } else {
      parser::SkipLine(&buffer);
    }
    if (counts->positions > kMaxInputPoints || counts->tex_coords > kMaxInputPoints ||
        counts->normals > kMaxInputPoints) {
      return Error("the OBJ defines more than 2^31 - 1 values of a kind");
    }
  }
  return draco::OkStatus();
}

draco::Status PrescanObj(const std::vector<char> &data, const std::string &path) {
  // ParseLine ends a line at '\r' while ParseLineIntoDecoderBuffer and the first pass's face words do not:
  // with lone carriage returns the two passes read different lines.
  for (size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '\r' && (i + 1 == data.size() || data[i + 1] != '\n')) {
      return Error("line " + std::to_string(std::count(data.begin(), data.begin() + i, '\n') + 1) +
                   " ends in a lone carriage return (old Mac line ends), which Draco's OBJ reader reads "
                   "differently in its two passes");
    }
  }
  ObjCounts first, second;
  DRACO_RETURN_IF_ERROR(ScanObjPass(data, path, true, ObjCounts(), &first));
  DRACO_RETURN_IF_ERROR(ScanObjPass(data, path, false, first, &second));
  if (first.positions != second.positions || first.tex_coords != second.tex_coords || first.normals != second.normals ||
      first.faces != second.faces) {
    return Error("Draco's OBJ reader would count the file's definitions differently in its two passes");
  }
  return draco::OkStatus();
}

// ---------------------------------------------------------------------------------------------------------
// STL (binary only): StlDecoder reads the triangle count at byte 80 and sizes its mesh by it before it
// reads the 50-byte triangles.

draco::Status PrescanStl(const std::string &path) {
  std::error_code error;
  const uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return IoError("cannot read the file: " + error.message());
  std::array<char, 84> header{};
  FILE *file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return IoError(std::string("cannot read the file: ") + std::strerror(errno));
  const size_t read = std::fread(header.data(), 1, header.size(), file);
  std::fclose(file);
  if (read >= 6 && std::strncmp(header.data(), "solid ", 6) == 0) return draco::OkStatus();  // refused by Draco
  if (size < header.size() || read != header.size()) {
    return Error("a binary STL needs at least 84 bytes; the file has " + std::to_string(size));
  }
  uint32_t num_triangles;
  std::memcpy(&num_triangles, header.data() + 80, 4);
  const uintmax_t holds = (size - header.size()) / 50;
  if (num_triangles > holds) {
    return Error("the STL declares " + std::to_string(num_triangles) + " triangles but holds " + std::to_string(holds));
  }
  if (num_triangles > kMaxInputFaces) {
    return Error("the STL has more than " + std::to_string(kMaxInputFaces) + " triangles");
  }
  return draco::OkStatus();
}

// Draco's reader; an exception it throws (bad_alloc on a file larger than memory) becomes an error.
draco::StatusOr<std::unique_ptr<draco::Mesh>> ReadWithDraco(const std::string &path) {
  try {
    return draco::ReadMeshFromFile(path);
  } catch (const std::exception &e) {
    return Error(std::string("Draco's reader failed (") + e.what() + ")");
  }
}

}  // namespace

draco::Status CheckMeshForEncoding(const draco::Mesh &mesh) {
  const uint32_t num_points = mesh.num_points();
  const uint32_t num_faces = mesh.num_faces();
  if (num_faces == 0) return Error("the mesh has no triangles (a point cloud?)");
  if (num_faces > kMaxInputFaces) {
    return Error("the mesh has " + std::to_string(num_faces) + " faces; Draco takes at most " +
                 std::to_string(kMaxInputFaces));
  }
  if (num_points > kMaxInputPoints) {
    return Error("the mesh has " + std::to_string(num_points) + " points; Draco takes at most " +
                 std::to_string(kMaxInputPoints));
  }
  const draco::PointAttribute *pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (pos == nullptr) return Error("the mesh has no position attribute");
  const int num_components = pos->num_components();
  if (num_components < 3) {
    return Error("the positions have " + std::to_string(num_components) + " components; 3 are needed");
  }
  // The codec quantizes as Draco does float positions: AttributeQuantizationTransform reads any type's bytes
  // as floats (int32 coordinates of a PLY came out as zeros), and GetValue copies a whole stride into
  // num_components floats.
  if (pos->data_type() != draco::DT_FLOAT32) {
    return Error("the positions are not 32-bit floats but " + DataTypeName(pos->data_type()) +
                 "; the encoder quantizes float positions only");
  }
  const int64_t value_bytes = 4 * int64_t{num_components};
  if (pos->byte_stride() != value_bytes || pos->byte_offset() < 0) {
    return Error("the position values are not packed (stride " + std::to_string(pos->byte_stride()) + " bytes, " +
                 std::to_string(value_bytes) + " expected)");
  }
  const size_t num_values = pos->size();
  if (num_values == 0) return Error("the mesh has no positions");
  if (num_values > kMaxInputPoints) {
    return Error("the mesh has " + std::to_string(num_values) + " positions; Draco takes at most " +
                 std::to_string(kMaxInputPoints));
  }
  const uint64_t needed_bytes = static_cast<uint64_t>(pos->byte_offset()) + num_values * value_bytes;
  if (pos->buffer() == nullptr || pos->buffer()->data_size() < needed_bytes) {
    return Error("the position attribute's buffer holds " +
                 std::to_string(pos->buffer() == nullptr ? 0 : pos->buffer()->data_size()) + " bytes; its " +
                 std::to_string(num_values) + " values need " + std::to_string(needed_bytes));
  }
  if (!pos->is_mapping_identity() && pos->indices_map_size() < num_points) {
    return Error("the position attribute maps " + std::to_string(pos->indices_map_size()) + " of the mesh's " +
                 std::to_string(num_points) + " points");
  }

  for (uint32_t f = 0; f < num_faces; ++f) {
    const draco::Mesh::Face &face = mesh.face(draco::FaceIndex(f));
    for (int c = 0; c < 3; ++c) {
      const uint32_t p = face[c].value();
      if (p >= num_points) {
        return Error("face " + std::to_string(f) + " corner " + std::to_string(c) + " has point index " +
                     PointIndexText(p) + ", but the mesh has " + std::to_string(num_points) + " points");
      }
      const uint32_t v = pos->mapped_index(face[c]).value();
      if (v >= num_values) {
        return Error("face " + std::to_string(f) + " corner " + std::to_string(c) + ": point " + std::to_string(p) +
                     " has position value " + PointIndexText(v) + ", but the mesh has " + std::to_string(num_values) +
                     " positions");
      }
    }
  }

  // AttributeQuantizationTransform::ComputeParameters: min and max of every component over all values,
  // then max - min in float.
  std::vector<float> min_values(num_components), max_values(num_components);
  for (size_t i = 0; i < num_values; ++i) {
    const uint8_t *address = pos->GetAddress(draco::AttributeValueIndex(static_cast<uint32_t>(i)));
    for (int c = 0; c < num_components; ++c) {
      float x;
      std::memcpy(&x, address + 4 * c, 4);
      if (!std::isfinite(x)) {
        return Error("position " + std::to_string(i) + " is not a finite number (" + AxisName(c) + " = " +
                     FloatText(x) + ")");
      }
      if (i == 0 || min_values[c] > x) min_values[c] = x;
      if (i == 0 || max_values[c] < x) max_values[c] = x;
    }
  }
  for (int c = 0; c < num_components; ++c) {
    const float range = max_values[c] - min_values[c];
    if (!std::isfinite(range)) {
      return Error("the " + AxisName(c) + " range of the positions, " + FloatText(min_values[c]) + " to " +
                   FloatText(max_values[c]) + ", overflows a float (Draco quantizes by max - min)");
    }
  }
  return draco::OkStatus();
}

draco::Status CheckRegularFile(const std::string &path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) return IoError(Quoted(path) + " does not exist");
  if (error) return IoError("cannot read " + Quoted(path) + ": " + error.message());
  if (std::filesystem::is_directory(status)) return IoError(Quoted(path) + " is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) {
    return IoError(Quoted(path) + " is not a regular file (a FIFO, a socket or a device)");
  }
  FILE *file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return IoError("cannot read " + Quoted(path) + ": " + std::strerror(errno));
  std::fclose(file);
  return draco::OkStatus();
}

draco::Status ReadRegularFile(const std::string &path, std::vector<uint8_t> *bytes) {
  DRACO_RETURN_IF_ERROR(CheckRegularFile(path));
  const draco::Status read = ReadWholeFile(path, bytes);
  if (!read.ok()) return draco::Status(read.code(), Quoted(path) + ": " + read.error_msg_string());
  return draco::OkStatus();
}

draco::Status PrescanMeshFile(const std::string &path) {
  const std::string extension = draco::LowercaseFileExtension(path);
  if (extension == "stl") return PrescanStl(path);
  if (extension != "ply" && extension != "obj") return draco::OkStatus();
  std::vector<char> data;
  DRACO_RETURN_IF_ERROR(ReadWholeFile(path, &data));
  return extension == "ply" ? PrescanPly(data) : PrescanObj(data, path);
}

draco::StatusOr<std::unique_ptr<draco::Mesh>> ReadMeshForEncoding(const std::string &path) {
  DRACO_RETURN_IF_ERROR(CheckRegularFile(path));
  const draco::Status scanned = PrescanMeshFile(path);
  if (!scanned.ok()) return draco::Status(scanned.code(), Quoted(path) + ": " + scanned.error_msg_string());
  auto mesh_or = ReadWithDraco(path);
  if (!mesh_or.ok()) {
    return draco::Status(mesh_or.status().code(),
                         "cannot read " + Quoted(path) + ": " + mesh_or.status().error_msg_string());
  }
  std::unique_ptr<draco::Mesh> mesh = std::move(mesh_or).value();
  if (mesh == nullptr) return Error("cannot read " + Quoted(path) + ": Draco's reader returned no mesh");
  const draco::Status checked = CheckMeshForEncoding(*mesh);
  if (!checked.ok()) return Error(Quoted(path) + ": " + checked.error_msg_string());
  return mesh;
}

}  // namespace draco_iwavelet
