// The mutate-and-parse fuzz loop of the file readers' tests: a valid file, corrupted at
// random again and again, must each time either parse or fail with a std::runtime_error
// that names the file; never crash or throw anything else. Seeded, so a failure repeats.
#pragma once

#include "common/files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <random>
#include <stdexcept>
#include <string>

namespace dancenet::test {

struct Mutations {
  unsigned seed = 1;
  int files = 400;        // mutants tried
  int max_edits = 4;      // each mutant has 1..max_edits edits
  size_t max_erase = 8;   // the longest run of bytes one edit erases
  std::string alphabet;   // half the bytes set or inserted are drawn from it (the format's own
                          // punctuation reaches deeper than noise); the rest, and all when
                          // it is empty, are any byte
  size_t region = std::string::npos;  // edits start in the mutant's first `region` bytes
                                      // (where the parser works, before a checksummed body)
};

struct FuzzOutcome {
  int parsed = 0;    // mutants the parser accepted
  int rejected = 0;  // mutants it refused with a std::runtime_error naming the file
};

// Writes each mutant of `original` (non-empty) to `path` and calls parse(path). An edit sets
// a byte, inserts one, erases a run of bytes or cuts the file short; a mutant is never
// empty. A std::runtime_error that does not name `path`, or any other exception, fails the
// test with the mutant's number.
template <class Parse>
FuzzOutcome fuzz_mutations(const std::string& original, const std::string& path, const Mutations& m, Parse&& parse) {
  std::mt19937 rng(m.seed);
  const auto byte = [&] {
    return !m.alphabet.empty() && rng() % 2 ? m.alphabet[rng() % m.alphabet.size()] : static_cast<char>(rng());
  };
  FuzzOutcome outcome;
  for (int i = 0; i < m.files; ++i) {
    std::string s = original;
    const int edits = 1 + static_cast<int>(rng() % m.max_edits);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % std::min(s.size(), m.region);
      switch (rng() % 4) {
        case 0: s[at] = byte(); break;
        case 1: s.erase(at, 1 + rng() % m.max_erase); break;
        case 2: s.insert(at, 1, byte()); break;
        default: s.resize(at); break;
      }
      if (s.empty()) s.assign(1, original[0]);
    }
    write_bytes(path, s);
    try {
      parse(path);
      ++outcome.parsed;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "mutant " << i << ": " << e.what();
      ++outcome.rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << i << " of " << path << " threw something other than std::runtime_error: "
                    << e.what();
    }
  }
  return outcome;
}

}  // namespace dancenet::test
