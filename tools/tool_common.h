// Small helpers shared by the command-line tools: argument values, timing, whole-file I/O that never
// leaves a partial output behind.
#ifndef DRACO_IWAVELET_TOOLS_TOOL_COMMON_H_
#define DRACO_IWAVELET_TOOLS_TOOL_COMMON_H_

#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "draco/io/obj_encoder.h"
#include "draco/io/ply_encoder.h"
#include "draco/mesh/mesh.h"
#include "draco_iwavelet/mesh/input_check.h"

namespace draco_iwavelet {
namespace tools {

// Prints "tool: message" to stderr and returns the exit status of a failure.
inline int Fail(const char *tool, const std::string &message) {
  std::fprintf(stderr, "%s: %s\n", tool, message.c_str());
  return 1;
}

// How the tools set up the C library's allocator, first thing in main. For a process that exits after one
// mesh; a program embedding the library keeps its own allocator settings.
//
// Huge pages: the codec's per-level arrays are read at scattered places (a vertex's neighbours, the faces
// about it), and every first touch of a 4 KiB page is a page fault. Linux backs memory with 2 MiB pages
// only where asked (transparent_hugepage "madvise", Debian's default), and glibc asks for its heap only
// with the tunable glibc.malloc.hugetlb=1, read at start-up; so the tool runs itself again once with it
// set. Measured here (README, "Large meshes"): page faults encoding dragon_vrip 81,718 -> 710, encoding
// 10 to 29 % faster, decoding 17 to 36 %, peak memory +1 to +4 MiB. A GLIBC_TUNABLES that already names
// glibc.malloc.hugetlb (=0 turns it off) is left as it is, so is a run under valgrind, and a failed exec
// just goes on without.
//
// Freed memory kept: the codec allocates per-level arrays of up to tens of MiB and frees them level after
// level. glibc hands such blocks back to the kernel at once (mmap'd blocks, and the trimmed top of the
// heap), so every level page-faults its memory anew. Keeping freed memory in the heap (blocks up to
// glibc's 32 MiB limit from the heap, no trimming) cut dragon_vrip's page faults from 109,500 to 68,600
// (4 KiB pages): encoding 8 to 13 % faster (bunny_closed too), decoding dragon_vrip 17 %, the same peak.
//
// One arena: glibc gives every thread that allocates an arena of its own, fresh memory that the codec's
// worker threads (the predictors' codings, the parts of large levels) fault in anew although the main
// heap holds freed blocks enough. With all threads in the main heap (they allocate per level and per
// part, not per face, so its lock is seldom taken) peak memory encoding fell by 5 MiB (bunny_closed) to
// 36 MiB (gyroid2m), and HeapPrefault's memory serves the worker threads too.
inline void TuneMemory(char **argv) {
#if defined(__GLIBC__) && defined(__linux__)
  const char *tunables = std::getenv("GLIBC_TUNABLES");
  const char *preload = std::getenv("LD_PRELOAD");
  // Not under valgrind (its preload): there the program is valgrind's, and an exec would leave it.
  const bool under_valgrind = preload != nullptr && std::strstr(preload, "vgpreload") != nullptr;
  if (!under_valgrind && (tunables == nullptr || std::strstr(tunables, "glibc.malloc.hugetlb") == nullptr)) {
    char self[4096];
    const ssize_t length = readlink("/proc/self/exe", self, sizeof(self) - 1);
    const std::string value = tunables != nullptr && *tunables != '\0'
                                  ? std::string(tunables) + ":glibc.malloc.hugetlb=1"
                                  : "glibc.malloc.hugetlb=1";
    if (length > 0 && setenv("GLIBC_TUNABLES", value.c_str(), 1) == 0) {
      self[length] = '\0';
      execv(self, argv);  // returns only when it failed
      if (tunables != nullptr) {
        setenv("GLIBC_TUNABLES", tunables, 1);
      } else {
        unsetenv("GLIBC_TUNABLES");
      }
    }
  }
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  mallopt(M_ARENA_MAX, 1);
#else
  (void)argv;
#endif
}

// Faults in about `bytes` of fresh heap on a thread of its own, so that the work after it finds its memory
// mapped already. The first touch of a page costs the kernel a fault and a zeroed page (with huge pages
// 2 MiB at once), and on a virtual machine the host's own fault behind it: encoding dragon_vrip, the
// encoder's thread spent 7 to 14 % of its time in the kernel's page clearing; with this, 0.1 to 2 %, the
// clearing done by madvise(MADV_POPULATE_WRITE) in 2 MiB steps on the other core while Draco's clean-up
// runs on one. The heap is grown by blocks malloc carves from it (each under the mmap threshold TuneMemory
// sets, so they are heap, not mappings of their own) and frees at once: the memory stays in the heap
// (TuneMemory's trim threshold) for the work to reuse, and populating never changes what memory holds,
// so it may run while the work allocates and writes. At most half of the memory available now is
// faulted in; the destructor stops the thread and waits for it. Where MADV_POPULATE_WRITE is unknown at
// build time this does nothing; a kernel before 5.14 fails the call, which is harmless.
class HeapPrefault {
 public:
  explicit HeapPrefault(size_t bytes) {
#if defined(__GLIBC__) && defined(__linux__) && defined(MADV_POPULATE_WRITE)
    const long page = sysconf(_SC_PAGESIZE), available = sysconf(_SC_AVPHYS_PAGES);
    if (page <= 0 || available <= 0) return;
    bytes = std::min(bytes, static_cast<size_t>(available) / 2 * static_cast<size_t>(page));
    constexpr size_t kBlock = 30u << 20;  // under the mmap threshold of 32 MiB
    std::vector<std::pair<char *, size_t>> blocks;
    for (size_t left = bytes; left >= size_t{1} << 20;) {
      const size_t size = std::min(left, kBlock);
      void *block = std::malloc(size);
      if (block == nullptr) break;
      blocks.emplace_back(static_cast<char *>(block), size);
      left -= size;
    }
    for (const auto &block : blocks) std::free(block.first);
    if (blocks.empty()) return;
    try {
      thread_ = std::thread([this, blocks, page] {
        constexpr size_t kStep = 2u << 20;
        for (const auto &block : blocks) {
          // Whole pages inside the block (the pages at its ends hold malloc's headers, touched already).
          const uintptr_t mask = static_cast<uintptr_t>(page) - 1;
          const uintptr_t begin = (reinterpret_cast<uintptr_t>(block.first) + mask) & ~mask;
          const uintptr_t end = (reinterpret_cast<uintptr_t>(block.first) + block.second) & ~mask;
          for (uintptr_t at = begin; at < end && !stop_; at += kStep) {
            madvise(reinterpret_cast<void *>(at), std::min<uintptr_t>(kStep, end - at), MADV_POPULATE_WRITE);
          }
        }
      });
    } catch (const std::system_error &) {
      // No thread: the memory is faulted in where it is used, as without this.
    }
#else
    (void)bytes;
#endif
  }
  HeapPrefault(const HeapPrefault &) = delete;
  HeapPrefault &operator=(const HeapPrefault &) = delete;
  ~HeapPrefault() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The largest resident set of this process so far, in bytes (Linux reports kibibytes).
inline uint64_t PeakMemoryBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024;
}

inline double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Parses an integer in [lo, hi]; false (and no change) otherwise.
inline bool ParseInt(const char *text, int lo, int hi, int *out) {
  char *end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

// One of a fixed set of named values, e.g. ParseChoice(v, {{"all", A}, {"auto", B}}, &out); false (and no
// change) for any other text.
template <class T>
bool ParseChoice(const std::string &text, std::initializer_list<std::pair<const char *, T>> choices, T *out) {
  for (const auto &choice : choices) {
    if (text == choice.first) {
      *out = choice.second;
      return true;
    }
  }
  return false;
}

// --update-weights uniform|faces (iwavelet_encoder's and iwavelet_compare's): *weighted true for faces.
inline bool ParseUpdateWeights(const std::string &text, bool *weighted) {
  int faces = 0;
  if (!ParseChoice(text, {{"uniform", 0}, {"faces", 1}}, &faces)) return false;
  *weighted = faces == 1;
  return true;
}

// The help lines of the attribute flags (ParseAttributeFlag), their descriptions starting at column
// `indent`.
inline std::string AttributeFlagsHelp(int indent) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  const auto line = [&](const std::string &flag, const std::string &text) {
    return "  " + flag +
           std::string(static_cast<size_t>(std::max(1, indent - 2 - static_cast<int>(flag.size()))), ' ') + text + "\n";
  };
  return line("-qt N", "texture coordinate quantization bits (default 10)") +
         line("-qn N", "normal quantization bits, octahedral as Draco's, 2 to 30 (default 8)") +
         line("-qc N", "colour quantization bits (default 8)") +
         line("-qg N", "generic attribute quantization bits (default 8)") +
         line("-qtg N", "tangent quantization bits (default 8)") +
         line("-qw N", "joint weight quantization bits (default 8)") + pad +
         "for all of these: 0 keeps the floats exactly, a negative value drops the\n" + pad +
         "attributes of the type; integer attributes are always kept exactly\n" +
         line("--skip T", "drop the attributes of type T (NORMAL, TEX_COORD, COLOR, GENERIC,") + pad +
         "TANGENT, WEIGHTS, JOINTS, MATERIAL); may be repeated\n";
}

// draco_encoder's and draco_transcoder's attribute flags, for the tools that take them: -qt -qn -qc -qg
// -qtg -qw N (-1 to 30: 0 exact, negative dropped) and --skip TYPE (dropped). When argv[*i] is one with
// its value after it, sets (*bits)[type], steps *i past the value and returns true, with *error set when
// the value is bad; false (and no change) for any other argument.
inline bool ParseAttributeFlag(int argc, char **argv, int *i,
                               std::array<int, draco::GeometryAttribute::NAMED_ATTRIBUTES_COUNT> *bits,
                               std::string *error) {
  using T = draco::GeometryAttribute;
  if (*i + 1 >= argc) return false;
  const std::string arg = argv[*i];
  if (arg == "--skip") {
    T::Type type;
    if (!ParseChoice(argv[++*i],
                     {{"NORMAL", T::NORMAL},
                      {"TEX_COORD", T::TEX_COORD},
                      {"COLOR", T::COLOR},
                      {"GENERIC", T::GENERIC},
                      {"TANGENT", T::TANGENT},
                      {"WEIGHTS", T::WEIGHTS},
                      {"JOINTS", T::JOINTS},
                      {"MATERIAL", T::MATERIAL}},
                     &type)) {
      *error = "--skip takes NORMAL, TEX_COORD, COLOR, GENERIC, TANGENT, WEIGHTS, JOINTS or MATERIAL";
      return true;
    }
    (*bits)[type] = -1;
    return true;
  }
  T::Type type;
  if (!ParseChoice(arg,
                   {{"-qt", T::TEX_COORD},
                    {"-qn", T::NORMAL},
                    {"-qc", T::COLOR},
                    {"-qg", T::GENERIC},
                    {"-qtg", T::TANGENT},
                    {"-qw", T::WEIGHTS}},
                   &type)) {
    return false;
  }
  if (!ParseInt(argv[++*i], -1, 30, &(*bits)[type])) *error = arg + " must be -1 to 30 (0: exact, negative: dropped)";
  return true;
}

// Reads a whole file (mesh/input_check.h's ReadRegularFile: a directory, a FIFO or a missing file is
// refused by name); "" on success, else the message. Never throws.
inline std::string ReadFile(const std::string &path, std::vector<uint8_t> *bytes) {
  const draco::Status read = ReadRegularFile(path, bytes);
  return read.ok() ? std::string() : read.error_msg_string();
}

// Writes to path.partial and renames it over path only when complete.
inline bool WriteFileAtomically(const std::string &path, const char *data, size_t size) {
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(data, static_cast<std::streamsize>(size));
    if (!out) {
      out.close();
      std::remove(temp.c_str());
      return false;
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return false;
  }
  return true;
}
inline bool WriteFileAtomically(const std::string &path, const std::vector<uint8_t> &bytes) {
  return WriteFileAtomically(path, reinterpret_cast<const char *>(bytes.data()), bytes.size());
}
inline bool WriteFileAtomically(const std::string &path, const std::string &text) {
  return WriteFileAtomically(path, text.data(), text.size());
}

inline bool EndsWith(const std::string &s, const std::string &suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes a mesh as PLY or OBJ (by the extension) through Draco's writers, atomically; "" on success, else
// a message naming the file.
inline std::string WriteMeshFile(const std::string &path, const draco::Mesh &mesh) {
  draco::EncoderBuffer buffer;
  bool ok = false;
  if (EndsWith(path, ".ply")) {
    ok = draco::PlyEncoder().EncodeToBuffer(mesh, &buffer);
  } else if (EndsWith(path, ".obj")) {
    ok = draco::ObjEncoder().EncodeToBuffer(mesh, &buffer);
  } else {
    return "cannot write '" + path + "': the extension must be .ply or .obj";
  }
  if (!ok || !WriteFileAtomically(path, buffer.data(), buffer.size())) return "cannot write '" + path + "'";
  return "";
}

}  // namespace tools
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_TOOL_COMMON_H_
