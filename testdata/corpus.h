// Where the shared corpus is (../shared/corpus beside the checkout, or IWAVELET_CORPUS_DIR), and which of
// its meshes are closed single-component surfaces. Tests skip what is not there.
#ifndef DRACO_IWAVELET_TESTDATA_CORPUS_H_
#define DRACO_IWAVELET_TESTDATA_CORPUS_H_

#include <cstdlib>
#include <string>

namespace draco_iwavelet {
namespace testdata {

inline std::string CorpusDir() {
  const char *env = std::getenv("IWAVELET_CORPUS_DIR");
  return env ? env : IWAVELET_CORPUS_DIR;
}

// The closed single-component corpus meshes (all PLY).
constexpr const char *kClosedCorpusMeshes[] = {"bunny_closed", "armadillo", "camel",  "elephant", "fandisk",
                                               "cow",          "homer",     "man",    "femur",    "blobby",
                                               "knot1",        "rotor",     "anchor", "cheese"};

}  // namespace testdata
}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TESTDATA_CORPUS_H_
