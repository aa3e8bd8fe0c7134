#include "docksight/identification/flash_codes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace docksight::core {

namespace {

// The designer's search stops after this many pair checks (a few seconds of work at most) and
// then says it could not prove its set the best; counted, not timed, so the result never
// depends on the machine's speed.
constexpr std::uint64_t kSearchBudgetPairChecks = 60'000'000;
constexpr std::size_t kMaxColouredCandidates = 2000;

Status checkCode(const std::string& code, const char* what) {
  if (code.empty()) return Status::error(std::string(what) + " is empty");
  for (char bit : code)
    if (bit != '0' && bit != '1') return Status::error(std::string(what) + " '" + code + "' may hold only 0 and 1");
  return Status::ok();
}

Status checkCodes(const std::vector<std::string>& codes, std::size_t min_count) {
  if (codes.size() < min_count)
    return Status::error("give at least " + std::to_string(min_count) + " flash code" + (min_count == 1 ? "" : "s"));
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const std::string what = "flash code " + std::to_string(i);
    if (Status s = checkCode(codes[i], what.c_str()); !s.isOk()) return s;
    if (codes[i].size() != codes[0].size())
      return Status::error("flash codes must be of one length: code " + std::to_string(i) + " has " +
                           std::to_string(codes[i].size()) + " bits, code 0 has " + std::to_string(codes[0].size()));
  }
  return Status::ok();
}

// Hamming distance between `a` and `b` shifted by `shift`: b's bit (k + shift) mod L against a's bit k.
std::size_t shiftedDistance(const std::string& a, const std::string& b, std::size_t shift) {
  const std::size_t length = a.size();
  std::size_t distance = 0;
  for (std::size_t k = 0; k < length; ++k) distance += a[k] != b[(k + shift) % length];
  return distance;
}

std::size_t selfDistance(const std::string& code) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (std::size_t shift = 1; shift < code.size(); ++shift) best = std::min(best, shiftedDistance(code, code, shift));
  return best;
}

// ---- The designer's search, on codes packed into integers (bit k = code character k). ----

using Packed = std::uint32_t;

Packed rotate(Packed code, std::size_t shift, std::size_t bits) {
  if (shift == 0) return code;
  const Packed mask = bits == 32 ? ~Packed{0} : (Packed{1} << bits) - 1;
  return ((code >> shift) | (code << (bits - shift))) & mask;
}

std::string unpack(Packed code, std::size_t bits) {
  std::string text(bits, '0');
  for (std::size_t k = 0; k < bits; ++k)
    if ((code >> k) & 1u) text[k] = '1';
  return text;
}

// The longest run of dark frames as the code repeats (a code never lit is dark for ever).
std::size_t cyclicOffRun(Packed code, std::size_t bits) {
  if (code == 0) return std::numeric_limits<std::size_t>::max();
  std::size_t longest = 0;
  std::size_t run = 0;
  for (std::size_t k = 0; k < 2 * bits; ++k) {
    run = ((code >> (k % bits)) & 1u) ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  return longest;
}

// Every admissible necklace, as its Lyndon word (the smallest rotation of an aperiodic code),
// with all of its rotations for the distance checks.
struct Necklaces final {
  std::size_t bits = 0;
  std::vector<Packed> words;
  std::vector<Packed> rotations;  // bits per word
  std::vector<std::size_t> self_distance;
};

bool admissible(Packed code, const CodeSetOptions& options) {
  const auto lit = static_cast<double>(std::popcount(code));
  // A small allowance so that 0.5 of 8 bits accepts 4 lit ones whatever the rounding.
  if (lit + 1e-9 < options.min_on_fraction * static_cast<double>(options.bits)) return false;
  return cyclicOffRun(code, options.bits) <= options.max_off_run;
}

// Duval's generation of the Lyndon words over {0, 1}, lexicographic: exactly the aperiodic
// necklaces, each once. Word position 0 is code bit 0.
Necklaces admissibleNecklaces(const CodeSetOptions& options) {
  Necklaces result;
  const std::size_t n = options.bits;
  result.bits = n;
  std::vector<int> word{-1};
  while (!word.empty()) {
    ++word.back();
    const std::size_t period = word.size();
    if (period == n) {
      Packed code = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (word[k] == 1) code |= Packed{1} << k;
      if (admissible(code, options)) {
        result.words.push_back(code);
        std::size_t self = std::numeric_limits<std::size_t>::max();
        for (std::size_t shift = 0; shift < n; ++shift) {
          const Packed rotated = rotate(code, shift, n);
          result.rotations.push_back(rotated);
          if (shift > 0) self = std::min<std::size_t>(self, static_cast<std::size_t>(std::popcount(code ^ rotated)));
        }
        result.self_distance.push_back(self);
      }
    }
    while (word.size() < n) word.push_back(word[word.size() - period]);
    while (!word.empty() && word.back() == 1) word.pop_back();
  }
  return result;
}

// Necklaces a and b differ in at least min_distance bits at every shift of b.
bool farApart(const Necklaces& necklaces, std::size_t a, std::size_t b, std::size_t min_distance) {
  const Packed word = necklaces.words[a];
  const Packed* rotations = &necklaces.rotations[b * necklaces.bits];
  for (std::size_t shift = 0; shift < necklaces.bits; ++shift)
    if (static_cast<std::size_t>(std::popcount(word ^ rotations[shift])) < min_distance) return false;
  return true;
}

enum class SearchOutcome { Found = 1, None, OutOfBudget };

// Finds `need` necklaces pairwise at least `min_distance` apart (a clique in the graph of pairs
// that far apart), depth first in necklace order, pruned by a greedy colouring: a clique has at
// most as many members as there are colours.
class CliqueSearch final {
 public:
  CliqueSearch(const Necklaces& necklaces, std::size_t need, std::size_t min_distance, std::uint64_t& budget)
      : n_(necklaces), need_(need), min_distance_(min_distance), budget_(budget) {}

  SearchOutcome run(const std::vector<std::size_t>& candidates, std::vector<std::size_t>& found) {
    chosen_.clear();
    const SearchOutcome outcome = extend(candidates);
    if (outcome == SearchOutcome::Found) found = chosen_;
    return outcome;
  }

 private:
  bool apart(std::size_t a, std::size_t b) {
    if (budget_ > 0) --budget_;
    return farApart(n_, a, b, min_distance_);
  }

  // How many colour classes (sets of mutually close necklaces) the candidates need; stops
  // counting when the budget runs out.
  std::size_t colours(const std::vector<std::size_t>& candidates) {
    std::vector<std::vector<std::size_t>> classes;
    for (std::size_t v : candidates) {
      if (budget_ == 0) return candidates.size();
      bool placed = false;
      for (auto& members : classes) {
        bool close_to_all = true;
        for (std::size_t u : members)
          if (apart(u, v)) {
            close_to_all = false;
            break;
          }
        if (close_to_all) {
          members.push_back(v);
          placed = true;
          break;
        }
      }
      if (!placed) classes.push_back({v});
    }
    return classes.size();
  }

  SearchOutcome extend(const std::vector<std::size_t>& candidates) {
    if (chosen_.size() == need_) return SearchOutcome::Found;
    const std::size_t missing = need_ - chosen_.size();
    if (candidates.size() < missing) return SearchOutcome::None;
    if (budget_ == 0) return SearchOutcome::OutOfBudget;
    // Colouring costs up to the square of the candidates: worth it below the top levels only.
    if (missing >= 3 && candidates.size() <= kMaxColouredCandidates && colours(candidates) < missing)
      return SearchOutcome::None;
    bool out_of_budget = false;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (candidates.size() - i < missing) break;
      if (budget_ == 0) return SearchOutcome::OutOfBudget;
      const std::size_t v = candidates[i];
      std::vector<std::size_t> next;
      for (std::size_t j = i + 1; j < candidates.size(); ++j)
        if (apart(v, candidates[j])) next.push_back(candidates[j]);
      chosen_.push_back(v);
      const SearchOutcome outcome = extend(next);
      if (outcome == SearchOutcome::Found) return outcome;
      chosen_.pop_back();
      if (outcome == SearchOutcome::OutOfBudget) out_of_budget = true;
    }
    return out_of_budget ? SearchOutcome::OutOfBudget : SearchOutcome::None;
  }

  const Necklaces& n_;
  std::size_t need_;
  std::size_t min_distance_;
  std::uint64_t& budget_;
  std::vector<std::size_t> chosen_;
};

// First fit in necklace order: a set quickly, whose distance the exact search then improves on.
std::optional<std::vector<std::size_t>> greedySet(const Necklaces& necklaces, std::size_t need,
                                                  std::size_t min_distance) {
  std::vector<std::size_t> chosen;
  for (std::size_t v = 0; v < necklaces.words.size() && chosen.size() < need; ++v)
    if (std::all_of(chosen.begin(), chosen.end(),
                    [&](std::size_t u) { return farApart(necklaces, u, v, min_distance); }))
      chosen.push_back(v);
  if (chosen.size() < need) return std::nullopt;
  return chosen;
}

std::size_t smallestSelfDistance(const Necklaces& necklaces, const std::vector<std::size_t>& set) {
  std::size_t smallest = std::numeric_limits<std::size_t>::max();
  for (std::size_t v : set) smallest = std::min(smallest, necklaces.self_distance[v]);
  return smallest;
}

Status checkOptions(const CodeSetOptions& options) {
  if (options.leds < 2) return Status::error("a flash code set tells LEDs apart: give at least 2 LEDs");
  if (options.leds > kMaxFlashCodeLeds)
    return Status::error("at most " + std::to_string(kMaxFlashCodeLeds) + " LEDs (asked for " +
                         std::to_string(options.leds) + ")");
  if (options.bits < 2 || options.bits > kMaxFlashCodeBits)
    return Status::error("flash codes must have 2 to " + std::to_string(kMaxFlashCodeBits) + " bits (asked for " +
                         std::to_string(options.bits) + ")");
  if (!(options.min_on_fraction >= 0.0 && options.min_on_fraction <= 1.0))
    return Status::error("the minimum on fraction must be from 0 to 1 (asked for " +
                         shortNumber(options.min_on_fraction) + ")");
  return Status::ok();
}

}  // namespace

Result<std::size_t> cyclicDistance(const std::string& a, const std::string& b) {
  if (Status s = checkCode(a, "the first code"); !s.isOk()) return s;
  if (Status s = checkCode(b, "the second code"); !s.isOk()) return s;
  if (a.size() != b.size())
    return Status::error("codes of different lengths (" + std::to_string(a.size()) + " and " +
                         std::to_string(b.size()) + " bits) have no cyclic distance");
  std::size_t best = a.size();
  for (std::size_t shift = 0; shift < a.size(); ++shift) best = std::min(best, shiftedDistance(a, b, shift));
  return best;
}

bool isAperiodic(const std::string& code) {
  if (code.empty()) return false;
  for (std::size_t shift = 1; shift < code.size(); ++shift)
    if (shiftedDistance(code, code, shift) == 0) return false;
  return true;
}

Result<std::optional<std::size_t>> framesToLockWithErasure(const std::vector<std::string>& codes) {
  if (Status s = checkCodes(codes, 1); !s.isOk()) return s;
  const std::size_t length = codes[0].size();
  const std::size_t longest = 3 * length;
  // Pair (code, phase) number c * L + p; the window's frame k back from the newest shows code
  // bit (p - k) mod L. For every two pairs, the window length at which they first differ twice.
  const std::size_t pairs = codes.size() * length;
  std::size_t needed = length;
  for (std::size_t x = 0; x < pairs; ++x) {
    const std::string& code_x = codes[x / length];
    const std::size_t phase_x = x % length;
    for (std::size_t y = x + 1; y < pairs; ++y) {
      const std::string& code_y = codes[y / length];
      const std::size_t phase_y = y % length;
      std::size_t differences = 0;
      std::size_t window = 0;
      while (differences < 2 && window < longest) {
        const std::size_t back = window % length;
        differences += code_x[(phase_x + length - back) % length] != code_y[(phase_y + length - back) % length];
        ++window;
      }
      if (differences < 2) return std::optional<std::size_t>{};
      needed = std::max(needed, window);
    }
  }
  return std::optional<std::size_t>{needed};
}

Result<CodeSet> describeCodeSet(const std::vector<std::string>& codes) {
  if (Status s = checkCodes(codes, 2); !s.isOk()) return s;
  CodeSet set;
  set.codes = codes;
  const std::size_t length = codes[0].size();
  set.min_distance = length;
  set.min_self_distance = length;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    set.min_self_distance = std::min(set.min_self_distance, selfDistance(codes[i]));
    for (std::size_t j = i + 1; j < codes.size(); ++j)
      set.min_distance = std::min(set.min_distance, cyclicDistance(codes[i], codes[j]).value());
  }
  set.frames_to_lock = length;
  const std::size_t separation = std::min(set.min_distance, set.min_self_distance);
  set.correctable_errors = separation == 0 ? 0 : (separation - 1) / 2;
  auto erasure = framesToLockWithErasure(codes);
  if (!erasure) return erasure.status();
  set.frames_to_lock_with_erasure = erasure.value();
  return set;
}

Result<CodeSet> designCodeSet(const CodeSetOptions& options) {
  if (Status s = checkOptions(options); !s.isOk()) return s;
  const Necklaces necklaces = admissibleNecklaces(options);
  const std::size_t available = necklaces.words.size();
  if (available < options.leds)
    return Status::error("of the aperiodic necklaces of " + std::to_string(options.bits) + " bits only " +
                         std::to_string(available) + (available == 1 ? " is" : " are") + " lit at least " +
                         shortNumber(options.min_on_fraction) + " of the time and dark for at most " +
                         std::to_string(options.max_off_run) + " frames in a row: too few for " +
                         std::to_string(options.leds) + " LEDs (use more bits or looser limits)");

  // The best distance the first fit reaches, then one more at a time until the exact search
  // shows there is no such set: a set at distance d+1 is one at d, so the first failure ends it.
  // Distinct necklaces are at least 1 apart, so the first fit succeeds at 1 at the latest.
  std::optional<std::vector<std::size_t>> best;
  std::size_t best_distance = options.bits + 1;
  while (!best && best_distance > 1) best = greedySet(necklaces, options.leds, --best_distance);
  std::uint64_t budget = kSearchBudgetPairChecks;
  bool proven = true;
  std::vector<std::size_t> everything(available);
  for (std::size_t v = 0; v < available; ++v) everything[v] = v;
  for (std::size_t d = best_distance + 1; d <= options.bits; ++d) {
    std::vector<std::size_t> found;
    const SearchOutcome outcome = CliqueSearch(necklaces, options.leds, d, budget).run(everything, found);
    if (outcome == SearchOutcome::Found) {
      best = found;
      best_distance = d;
      continue;
    }
    proven = outcome == SearchOutcome::None;
    break;
  }
  // At that distance, the sets whose every code fixes its phase best: raise the floor on the
  // self-distance while a set above it exists.
  std::size_t self_floor = smallestSelfDistance(necklaces, *best);
  while (proven) {
    std::size_t next_floor = std::numeric_limits<std::size_t>::max();
    for (std::size_t self : necklaces.self_distance)
      if (self > self_floor) next_floor = std::min(next_floor, self);
    if (next_floor == std::numeric_limits<std::size_t>::max()) break;
    std::vector<std::size_t> candidates;
    for (std::size_t v = 0; v < available; ++v)
      if (necklaces.self_distance[v] >= next_floor) candidates.push_back(v);
    std::vector<std::size_t> found;
    const SearchOutcome outcome =
        CliqueSearch(necklaces, options.leds, best_distance, budget).run(candidates, found);
    if (outcome != SearchOutcome::Found) {
      proven = outcome == SearchOutcome::None;
      break;
    }
    best = found;
    self_floor = smallestSelfDistance(necklaces, *best);
  }

  std::vector<std::string> codes;
  for (std::size_t v : *best) codes.push_back(unpack(necklaces.words[v], options.bits));
  auto set = describeCodeSet(codes);
  if (!set) return set.status();
  set->proven_optimal = proven;
  return set;
}

Result<std::optional<CodeMatch>> matchCode(const std::vector<int>& observed, const std::vector<std::string>& codes,
                                           std::size_t max_distance) {
  if (Status s = checkCodes(codes, 1); !s.isOk()) return s;
  std::size_t known = 0;
  for (std::size_t k = 0; k < observed.size(); ++k) {
    if (observed[k] < -1 || observed[k] > 1)
      return Status::error("observed frame " + std::to_string(k) + " is " + std::to_string(observed[k]) +
                           ": use 1 (lit), 0 (dark) or -1 (unknown)");
    known += observed[k] != -1;
  }
  const std::size_t length = codes[0].size();
  if (known < length) return std::optional<CodeMatch>{};

  // Per LED its best phase; the overall best is the lowest (distance, LED) and it is ambiguous
  // when another LED's best is as close.
  std::optional<CodeMatch> best;
  bool ambiguous = false;
  for (std::size_t led = 0; led < codes.size(); ++led) {
    std::optional<CodeMatch> led_best;
    for (std::size_t phase = 0; phase < length; ++phase) {
      std::size_t distance = 0;
      for (std::size_t back = 0; back < observed.size(); ++back) {
        const int seen = observed[observed.size() - 1 - back];
        if (seen == -1) continue;
        const char bit = codes[led][(phase + length - back % length) % length];
        distance += (bit == '1') != (seen == 1);
      }
      if (!led_best || distance < led_best->distance) led_best = CodeMatch{led, phase, distance, false};
    }
    if (!best || led_best->distance < best->distance) {
      best = led_best;
      ambiguous = false;
    } else if (led_best->distance == best->distance) {
      ambiguous = true;
    }
  }
  if (best->distance > max_distance) return std::optional<CodeMatch>{};
  best->ambiguous = ambiguous;
  return best;
}

}  // namespace docksight::core
