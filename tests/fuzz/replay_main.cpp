// A main() for the fuzz harnesses when they are built without libFuzzer (GCC, the sanitizer
// tree): every seed input is run as it is, then a fixed number of mutants of them. The mutations
// are blind (no coverage feedback) but deterministic for a seed, so the CI pass re-runs the
// corpora and thousands of damaged variants under ASan and UBSan without a second, clang-built
// copy of every library (docs/fuzzing.md). A finding aborts, as under libFuzzer.
//
//   fuzz_<target> [--runs N] [--seed S] [--max-len BYTES] DIR_OR_FILE...

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;

// xorshift64*: the same mutants on every machine, unlike std::uniform_int_distribution.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 2685821657736338717ULL;
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

// Byte strings that parsers treat specially: numbers at the edge of their types, JSON/YAML/XML
// structure, msgpack type bytes.
const std::vector<std::string_view> kTokens = {
    "0",
    "-1",
    "1e308",
    "1e400",
    "-1e400",
    "nan",
    "inf",
    "4294967296",
    "-0",
    "9223372036854775807",
    "\"",
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "null",
    "true",
    "\n- ",
    ": ",
    "<",
    "/>",
    "\x00",
    "\xff",
    "\xc4\xff",
    "\xdd\xff\xff\xff\xff",
    "\xcb",
    "\x7f",
    "&amp;",
};

void mutate(Bytes& b, const std::vector<Bytes>& seeds, Random& rng, std::size_t max_len) {
  const std::size_t kinds = 8;
  switch (rng.below(kinds)) {
    case 0:  // flip a bit
      if (!b.empty()) b[rng.below(b.size())] ^= static_cast<std::uint8_t>(1u << rng.below(8));
      break;
    case 1:  // overwrite a byte
      if (!b.empty()) b[rng.below(b.size())] = static_cast<std::uint8_t>(rng.next());
      break;
    case 2: {  // erase a range
      if (b.empty()) break;
      const std::size_t at = rng.below(b.size());
      const std::size_t n = 1 + rng.below(std::min<std::size_t>(b.size() - at, 64));
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
              b.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 3: {  // duplicate a range in place
      if (b.empty()) break;
      const std::size_t at = rng.below(b.size());
      const std::size_t n = 1 + rng.below(std::min<std::size_t>(b.size() - at, 64));
      const Bytes piece(b.begin() + static_cast<std::ptrdiff_t>(at),
                        b.begin() + static_cast<std::ptrdiff_t>(at + n));
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(rng.below(b.size() + 1)), piece.begin(),
               piece.end());
      break;
    }
    case 4: {  // insert a token
      const std::string_view t = kTokens[rng.below(kTokens.size())];
      // The NUL token reads as empty through strlen: it is one byte.
      const std::size_t len = t.empty() ? 1 : t.size();
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(rng.below(b.size() + 1)), t.data(),
               t.data() + len);
      break;
    }
    case 5: {  // replace a run of digits by a token
      std::vector<std::size_t> digits;
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b[i] >= '0' && b[i] <= '9' && (i == 0 || b[i - 1] < '0' || b[i - 1] > '9')) {
          digits.push_back(i);
        }
      }
      if (digits.empty()) break;
      const std::size_t at = digits[rng.below(digits.size())];
      std::size_t end = at;
      while (end < b.size() && ((b[end] >= '0' && b[end] <= '9') || b[end] == '.')) ++end;
      const std::string_view t = kTokens[rng.below(10)];
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
              b.begin() + static_cast<std::ptrdiff_t>(end));
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), t.begin(), t.end());
      break;
    }
    case 6:  // truncate
      if (!b.empty()) b.resize(rng.below(b.size()));
      break;
    default: {  // splice: this input's head, another seed's tail
      const Bytes& other = seeds[rng.below(seeds.size())];
      const std::size_t head = rng.below(b.size() + 1);
      const std::size_t from = rng.below(other.size() + 1);
      b.resize(head);
      b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
      break;
    }
  }
  if (b.size() > max_len) b.resize(max_len);
}

Bytes read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "fuzz replay: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  long long runs = 1000;
  std::uint64_t seed = 1;
  std::size_t max_len = 1 << 20;
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--runs" || arg == "--seed" || arg == "--max-len") && i + 1 < argc) {
      const unsigned long long v = std::strtoull(argv[++i], nullptr, 10);
      if (arg == "--runs") runs = static_cast<long long>(v);
      if (arg == "--seed") seed = v == 0 ? 1 : v;
      if (arg == "--max-len") max_len = static_cast<std::size_t>(v);
    } else {
      inputs.emplace_back(arg);
    }
  }
  std::vector<std::filesystem::path> files;
  for (const auto& p : inputs) {
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());  // directory order is not deterministic
  if (files.empty()) {
    std::fprintf(stderr, "fuzz replay: no seed inputs given\n");
    return 2;
  }
  std::vector<Bytes> seeds;
  for (const auto& f : files) seeds.push_back(read_file(f));
  for (const Bytes& s : seeds) LLVMFuzzerTestOneInput(s.data(), s.size());

  Random rng{seed * 0x9E3779B97F4A7C15ULL};
  for (long long r = 0; r < runs; ++r) {
    Bytes b = seeds[rng.below(seeds.size())];
    const std::size_t rounds = 1 + rng.below(4);
    for (std::size_t k = 0; k < rounds; ++k) mutate(b, seeds, rng, max_len);
    LLVMFuzzerTestOneInput(b.data(), b.size());
  }
  std::printf("fuzz replay: %zu seed inputs and %lld mutants (seed %llu): no finding\n",
              seeds.size(), runs, static_cast<unsigned long long>(seed));
  return 0;
}
