// The driver the fuzz targets are linked with in the normal (GCC) build, so that ctest keeps them
// alive without clang: it runs every seed file through LLVMFuzzerTestOneInput, then mutated
// copies of them (bit flips, byte changes, insertions, deletions, repeated chunks, splices of two
// seeds, and tokens that broke readers before: huge and odd numbers, big counts, control bytes)
// until `--runs` inputs or `--seconds` have gone. The mutations come from a fixed random seed
// (`--seed`), so the inputs are the same on every run. A crash, a sanitizer report or an exception
// other than InputError (which the targets catch) ends the process: the test fails.
//
//   fuzz_NAME [--seconds S] [--runs N] [--seed K] SEED_FILE_OR_FOLDER...
//
// It prints "fuzz_NAME: R runs (S seeds) without a finding". The real fuzzers (libFuzzer, with
// AddressSanitizer and UndefinedBehaviorSanitizer) are built with -DHANDRIG_FUZZ=ON: README.
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* const kTokens[] = {"1e308",       "-1e308",   "1e400",       "4.9e-324", "nan",      "-inf",  "0x1p3",  "1e13",
                               "-0",          "2147483648", "4294967295", "9223372036854775808", "-1",   "0",     "255",    "\xff\xfe",
                               "\x01",        "\x7f",     "\"",          "[",        "]",        "{",     "}",      ",",
                               "null",        "true",     "\n",          " ",        "end_header", "solid", "facet", "vertex",
                               "element vertex 2147483647\n", "property list uint int vertex_indices\n", "\"id\": 1", "1e12"};

class Mutator {
 public:
  Mutator(const std::vector<std::string>& seeds, unsigned seed) : seeds_(seeds), random_(seed) {}

  std::string next() {
    std::string s = seeds_[pick(seeds_.size())];
    const int steps = 1 + static_cast<int>(pick(4));
    for (int k = 0; k < steps; ++k) mutate(s);
    if (s.size() > kMaxSize) s.resize(kMaxSize);
    return s;
  }

 private:
  static constexpr std::size_t kMaxSize = 1 << 20;

  std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_); }

  void mutate(std::string& s) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(8)) {
      case 0:
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
        break;
      case 1:
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(pick(256));
        break;
      case 2: s.insert(at, 1, static_cast<char>(pick(256))); break;
      case 3:
        if (!s.empty()) s.erase(pick(s.size()), 1 + pick(std::min<std::size_t>(s.size(), 64)));
        break;
      case 4:
        if (!s.empty()) {
          const std::size_t from = pick(s.size());
          s.insert(at, s.substr(from, 1 + pick(64)));
        }
        break;
      case 5: s.insert(at, kTokens[pick(std::size(kTokens))]); break;
      case 6: {  // replace the number-like run at a place by a token
        std::size_t b = pick(s.size() + 1), e = b;
        while (e < s.size() && (std::isdigit(static_cast<unsigned char>(s[e])) || s[e] == '.' || s[e] == '-' || s[e] == 'e')) ++e;
        s.replace(b, e - b, kTokens[pick(std::size(kTokens))]);
        break;
      }
      default: {  // splice: this one's start, another seed's end
        const std::string& other = seeds_[pick(seeds_.size())];
        s = s.substr(0, at) + other.substr(std::min(other.size(), pick(other.size() + 1)));
        break;
      }
    }
  }

  const std::vector<std::string>& seeds_;
  std::mt19937_64 random_;
};

void run(const std::string& input) { LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size()); }

}  // namespace

int main(int argc, char** argv) {
  double seconds = 5;
  long long runs = 100000;
  unsigned seed = 17;
  std::vector<std::string> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seconds" && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
    } else if (arg == "--runs" && i + 1 < argc) {
      runs = std::atoll(argv[++i]);
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = static_cast<unsigned>(std::atol(argv[++i]));
    } else if (fs::is_directory(arg)) {
      for (const auto& entry : fs::directory_iterator(arg))
        if (entry.is_regular_file()) seeds.push_back(read_file(entry.path()));
    } else if (fs::is_regular_file(arg)) {
      seeds.push_back(read_file(arg));
    } else {
      std::fprintf(stderr, "%s: no seed file or folder %s\n", argv[0], arg.c_str());
      return 2;
    }
  }
  if (seeds.empty()) seeds.emplace_back();
  long long done = 0;
  for (const std::string& s : seeds) run(s), ++done;
  Mutator mutator(seeds, seed);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (done < runs && std::chrono::steady_clock::now() < end) run(mutator.next()), ++done;
  std::printf("%s: %lld runs (%zu seeds) without a finding\n", fs::path(argv[0]).filename().c_str(), done, seeds.size());
  return 0;
}
