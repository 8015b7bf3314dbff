// main() for the fuzz_replay_* executables: runs LLVMFuzzerTestOneInput (a fuzz target compiled with the
// normal compiler, no libFuzzer) once on every file given and on every regular file of every directory
// given (sorted, not recursive; names starting with '.' skipped), so that the seed corpora and the saved
// findings run as ordinary tests (ctest fuzz_replay_decode, fuzz_replay_round_trip). A directory that does
// not exist is noted and skipped (the findings directories exist only once something was found). A
// property violation aborts, as under libFuzzer; an input that runs longer than libFuzzer's -timeout of
// tools/fuzz.sh (1 s; a finding saved as timeout-* is one such) fails the replay, so that a fixed hang
// stays fixed. The exit status is 0 after all inputs ran in time.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

namespace {

// libFuzzer's -timeout in tools/fuzz.sh; the replay build has no sanitizers, so it is a generous bound.
constexpr double kTimeoutSeconds = 1.0;

bool ReadFile(const std::filesystem::path &path, std::vector<uint8_t> *bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

}  // namespace

int main(int argc, char **argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry &entry : fs::directory_iterator(arg)) {
        const std::string name = entry.path().filename().string();
        if (!name.empty() && name[0] != '.' && entry.is_regular_file()) files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      inputs.insert(inputs.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(arg, ec)) {
      inputs.push_back(arg);
    } else {
      std::printf("replay: %s does not exist, skipped\n", argv[i]);
    }
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<uint8_t> bytes;
  bool failed = false;
  for (const fs::path &path : inputs) {
    if (!ReadFile(path, &bytes)) {
      std::fprintf(stderr, "replay: cannot read %s\n", path.string().c_str());
      return 1;
    }
    std::printf("replay: %s (%zu bytes)\n", path.string().c_str(), bytes.size());
    std::fflush(stdout);
    // A copy of exactly the file's size, so that a read past the end is past the allocation too (and, as
    // under libFuzzer, a pointer that is not null for an empty input).
    static const uint8_t kEmpty = 0;
    std::vector<uint8_t> exact(bytes);
    const auto input_start = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(exact.empty() ? &kEmpty : exact.data(), exact.size());
    const double input_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - input_start).count();
    if (input_seconds > kTimeoutSeconds) {
      std::fprintf(stderr, "replay: %s took %.2f s, more than the fuzzers' timeout of %.0f s\n", path.string().c_str(),
                   input_seconds, kTimeoutSeconds);
      failed = true;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("replay: %zu inputs, %.2f s\n", inputs.size(), seconds);
  return failed ? 1 : 0;
}
