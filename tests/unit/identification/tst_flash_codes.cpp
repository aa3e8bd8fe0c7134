// Flash codes: distances worked by hand, aperiodicity, designed sets checked against a brute-force
// recomputation of every constraint and figure (and, for small sets, of the best distance), and
// the decoder on windows the simulator's LED would show.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "docksight/identification/flash_codes.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/uuv_model.hpp"

using namespace docksight::core;

namespace {

std::string rotated(const std::string& code, std::size_t shift) {
  return code.substr(shift) + code.substr(0, shift);
}

std::size_t hamming(const std::string& a, const std::string& b) {
  std::size_t d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d += a[k] != b[k];
  return d;
}

std::size_t bruteCyclicDistance(const std::string& a, const std::string& b) {
  std::size_t best = a.size();
  for (std::size_t s = 0; s < b.size(); ++s) best = std::min(best, hamming(a, rotated(b, s)));
  return best;
}

std::size_t bruteSelfDistance(const std::string& code) {
  std::size_t best = code.size();
  for (std::size_t s = 1; s < code.size(); ++s) best = std::min(best, hamming(code, rotated(code, s)));
  return best;
}

std::size_t bruteOffRun(const std::string& code) {
  const std::string twice = code + code;
  std::size_t longest = 0;
  std::size_t run = 0;
  for (char bit : twice) {
    run = bit == '0' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

// What the simulator's LED shows in frames first..first+length-1, oldest first.
std::vector<int> shownFrames(const std::string& code, long long first, std::size_t length) {
  Led led;
  led.flash_code = code;
  std::vector<int> frames;
  for (std::size_t k = 0; k < length; ++k) frames.push_back(led.isOnInFrame(first + static_cast<long long>(k)) ? 1 : 0);
  return frames;
}

// The window of `length` frames ending at code bit `phase`, as a string, oldest first.
std::string windowOf(const std::string& code, std::size_t phase, std::size_t length) {
  const std::size_t bits = code.size();
  std::string window;
  for (std::size_t k = 0; k < length; ++k) window += code[(phase + bits * length - (length - 1 - k)) % bits];
  return window;
}

std::optional<std::size_t> bruteFramesToLockWithErasure(const std::vector<std::string>& codes) {
  const std::size_t bits = codes[0].size();
  for (std::size_t w = bits; w <= 3 * bits; ++w) {
    std::vector<std::string> windows;
    for (const auto& code : codes)
      for (std::size_t phase = 0; phase < bits; ++phase) windows.push_back(windowOf(code, phase, w));
    bool all_apart = true;
    for (std::size_t i = 0; i < windows.size() && all_apart; ++i)
      for (std::size_t j = i + 1; j < windows.size() && all_apart; ++j) all_apart = hamming(windows[i], windows[j]) >= 2;
    if (all_apart) return w;
  }
  return std::nullopt;
}

// Every admissible necklace by brute force: the smallest rotation of each aperiodic code.
std::vector<std::string> bruteNecklaces(const CodeSetOptions& o) {
  std::vector<std::string> found;
  for (unsigned x = 0; x < (1u << o.bits); ++x) {
    std::string code;
    for (std::size_t k = 0; k < o.bits; ++k) code += ((x >> k) & 1u) ? '1' : '0';
    std::string smallest = code;
    bool periodic = false;
    for (std::size_t s = 1; s < o.bits; ++s) {
      smallest = std::min(smallest, rotated(code, s));
      periodic = periodic || rotated(code, s) == code;
    }
    const auto lit = static_cast<double>(std::count(code.begin(), code.end(), '1'));
    if (periodic || smallest != code || lit + 1e-9 < o.min_on_fraction * static_cast<double>(o.bits) ||
        bruteOffRun(code) > o.max_off_run)
      continue;
    found.push_back(code);
  }
  return found;
}

// The best min distance of any `need` of the necklaces and, among the sets that reach it, the best
// min self-distance, trying every combination.
std::pair<std::size_t, std::size_t> bruteBest(const std::vector<std::string>& necklaces, std::size_t need) {
  const std::size_t n = necklaces.size();
  std::vector<std::size_t> distance(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) distance[i * n + j] = bruteCyclicDistance(necklaces[i], necklaces[j]);
  std::vector<std::size_t> self_distance;
  for (const auto& necklace : necklaces) self_distance.push_back(bruteSelfDistance(necklace));
  std::pair<std::size_t, std::size_t> best{0, 0};
  std::vector<bool> pick(n, false);
  std::fill(pick.begin(), pick.begin() + static_cast<long>(need), true);
  do {
    std::vector<std::size_t> set;
    for (std::size_t i = 0; i < n; ++i)
      if (pick[i]) set.push_back(i);
    std::size_t d = necklaces[0].size();
    std::size_t self = necklaces[0].size();
    for (std::size_t i = 0; i < set.size(); ++i) {
      self = std::min(self, self_distance[set[i]]);
      for (std::size_t j = i + 1; j < set.size(); ++j) d = std::min(d, distance[set[i] * n + set[j]]);
    }
    best = std::max(best, std::pair{d, self});
  } while (std::prev_permutation(pick.begin(), pick.end()));
  return best;
}

CodeSetOptions options(std::size_t leds, std::size_t bits, double min_on, std::size_t max_off) {
  CodeSetOptions o;
  o.leds = leds;
  o.bits = bits;
  o.min_on_fraction = min_on;
  o.max_off_run = max_off;
  return o;
}

}  // namespace

class TestFlashCodes final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void cyclicDistanceWorkedByHand_data() {
    QTest::addColumn<QString>("a");
    QTest::addColumn<QString>("b");
    QTest::addColumn<int>("distance");
    QTest::newRow("itself") << "10110010" << "10110010" << 0;
    QTest::newRow("a shift of itself") << "10110010" << "01011001" << 0;
    QTest::newRow("one bit more") << "1100" << "1000" << 1;
    QTest::newRow("two bits more") << "1110" << "1000" << 2;
    QTest::newRow("complement") << "1111" << "0000" << 4;
    QTest::newRow("alternating, shifted") << "1010" << "0101" << 0;
    QTest::newRow("no shift better than 2") << "1100" << "1010" << 2;
    // 11100 shifted: 11100 2, 11001 2, 10011 2, 00111 4, 01110 2 against 11010.
    QTest::newRow("five bits") << "11010" << "11100" << 2;
  }
  void cyclicDistanceWorkedByHand() {
    QFETCH(QString, a);
    QFETCH(QString, b);
    QFETCH(int, distance);
    auto d = cyclicDistance(a.toStdString(), b.toStdString());
    QVERIFY2(d.isOk(), d.error().c_str());
    QCOMPARE(d.value(), static_cast<std::size_t>(distance));
    auto reverse = cyclicDistance(b.toStdString(), a.toStdString());
    QVERIFY(reverse.isOk());
    QCOMPARE(reverse.value(), static_cast<std::size_t>(distance));
  }

  void cyclicDistanceRefusesMalformedCodes_data() {
    QTest::addColumn<QString>("a");
    QTest::addColumn<QString>("b");
    QTest::addColumn<QString>("message");
    QTest::newRow("lengths") << "1010" << "101" << "different lengths";
    QTest::newRow("empty") << "" << "" << "empty";
    QTest::newRow("letter") << "10x0" << "1000" << "only 0 and 1";
  }
  void cyclicDistanceRefusesMalformedCodes() {
    QFETCH(QString, a);
    QFETCH(QString, b);
    QFETCH(QString, message);
    auto d = cyclicDistance(a.toStdString(), b.toStdString());
    QVERIFY(!d.isOk());
    QVERIFY2(QString::fromStdString(d.error()).contains(message), d.error().c_str());
  }

  void aperiodicity_data() {
    QTest::addColumn<QString>("code");
    QTest::addColumn<bool>("aperiodic");
    QTest::newRow("iver2 nose") << "10110010" << true;
    QTest::newRow("alternating") << "0101" << false;
    QTest::newRow("always on") << "1111" << false;
    QTest::newRow("period three") << "100100" << false;
    QTest::newRow("one bit") << "1" << true;
    QTest::newRow("three bits") << "110" << true;
    QTest::newRow("empty") << "" << false;
  }
  void aperiodicity() {
    QFETCH(QString, code);
    QFETCH(bool, aperiodic);
    QCOMPARE(isAperiodic(code.toStdString()), aperiodic);
  }

  void designedSetMeetsEveryConstraint_data() {
    QTest::addColumn<int>("leds");
    QTest::addColumn<int>("bits");
    QTest::addColumn<double>("min_on");
    QTest::addColumn<int>("max_off");
    QTest::newRow("5 of 8") << 5 << 8 << 0.5 << 2;
    QTest::newRow("5 of 10") << 5 << 10 << 0.5 << 2;
    QTest::newRow("5 of 12") << 5 << 12 << 0.5 << 2;
    QTest::newRow("6 of 12") << 6 << 12 << 0.5 << 2;
    QTest::newRow("3 of 7, never dark twice") << 3 << 7 << 0.5 << 1;
    QTest::newRow("4 of 10, loose") << 4 << 10 << 0.3 << 4;
    QTest::newRow("2 of 4") << 2 << 4 << 0.25 << 3;
    QTest::newRow("6 of 16") << 6 << 16 << 0.5 << 2;
  }
  void designedSetMeetsEveryConstraint() {
    QFETCH(int, leds);
    QFETCH(int, bits);
    QFETCH(double, min_on);
    QFETCH(int, max_off);
    const CodeSetOptions o = options(leds, bits, min_on, max_off);
    auto set = designCodeSet(o);
    QVERIFY2(set.isOk(), set.error().c_str());
    const auto& codes = set->codes;
    QCOMPARE(codes.size(), static_cast<std::size_t>(leds));
    std::size_t cross = static_cast<std::size_t>(bits);
    std::size_t self = static_cast<std::size_t>(bits);
    for (std::size_t i = 0; i < codes.size(); ++i) {
      QCOMPARE(codes[i].size(), static_cast<std::size_t>(bits));
      QVERIFY(codes[i].find_first_not_of("01") == std::string::npos);
      QVERIFY2(isAperiodic(codes[i]), codes[i].c_str());
      const auto lit = static_cast<double>(std::count(codes[i].begin(), codes[i].end(), '1'));
      QVERIFY2(lit + 1e-9 >= min_on * bits, codes[i].c_str());
      QVERIFY2(bruteOffRun(codes[i]) <= static_cast<std::size_t>(max_off), codes[i].c_str());
      self = std::min(self, bruteSelfDistance(codes[i]));
      for (std::size_t j = i + 1; j < codes.size(); ++j) {
        const std::size_t d = bruteCyclicDistance(codes[i], codes[j]);
        QVERIFY2(d > 0, "two codes are shifts of each other");
        cross = std::min(cross, d);
      }
    }
    QCOMPARE(set->min_distance, cross);
    QCOMPARE(set->min_self_distance, self);
    QCOMPARE(set->frames_to_lock, static_cast<std::size_t>(bits));
    QCOMPARE(set->correctable_errors, (std::min(cross, self) - 1) / 2);
    QCOMPARE(set->frames_to_lock_with_erasure, bruteFramesToLockWithErasure(codes));

    // Deterministic: the same options give the same codes.
    auto again = designCodeSet(o);
    QVERIFY(again.isOk());
    QVERIFY(again->codes == codes);
  }

  void smallDesignsAreTheBestPossible_data() {
    QTest::addColumn<int>("leds");
    QTest::addColumn<int>("bits");
    QTest::addColumn<double>("min_on");
    QTest::addColumn<int>("max_off");
    QTest::newRow("5 of 8") << 5 << 8 << 0.5 << 2;
    QTest::newRow("4 of 9") << 4 << 9 << 0.4 << 3;
    QTest::newRow("3 of 10") << 3 << 10 << 0.5 << 2;
    QTest::newRow("6 of 10") << 6 << 10 << 0.5 << 2;
  }
  void smallDesignsAreTheBestPossible() {
    QFETCH(int, leds);
    QFETCH(int, bits);
    QFETCH(double, min_on);
    QFETCH(int, max_off);
    const CodeSetOptions o = options(leds, bits, min_on, max_off);
    auto set = designCodeSet(o);
    QVERIFY2(set.isOk(), set.error().c_str());
    QVERIFY(set->proven_optimal);
    const auto [distance, self_distance] = bruteBest(bruteNecklaces(o), o.leds);
    QCOMPARE(set->min_distance, distance);
    QCOMPARE(set->min_self_distance, self_distance);
  }

  void designRefusesBadOptions_data() {
    QTest::addColumn<int>("leds");
    QTest::addColumn<int>("bits");
    QTest::addColumn<double>("min_on");
    QTest::addColumn<int>("max_off");
    QTest::addColumn<QString>("message");
    QTest::newRow("one LED") << 1 << 8 << 0.5 << 2 << "at least 2 LEDs";
    QTest::newRow("too many LEDs") << 65 << 16 << 0.5 << 2 << "at most 64 LEDs";
    QTest::newRow("one bit") << 5 << 1 << 0.5 << 2 << "2 to 24 bits";
    QTest::newRow("too long") << 5 << 25 << 0.5 << 2 << "2 to 24 bits";
    QTest::newRow("fraction above 1") << 5 << 8 << 1.5 << 2 << "from 0 to 1";
    QTest::newRow("fraction NaN") << 5 << 8 << std::nan("") << 2 << "from 0 to 1";
    QTest::newRow("more LEDs than necklaces") << 40 << 8 << 0.5 << 2 << "too few for 40 LEDs";
    QTest::newRow("never dark") << 2 << 8 << 0.5 << 0 << "too few for 2 LEDs";
  }
  void designRefusesBadOptions() {
    QFETCH(int, leds);
    QFETCH(int, bits);
    QFETCH(double, min_on);
    QFETCH(int, max_off);
    QFETCH(QString, message);
    auto set = designCodeSet(options(leds, bits, min_on, max_off));
    QVERIFY(!set.isOk());
    QVERIFY2(QString::fromStdString(set.error()).contains(message), set.error().c_str());
  }

  void erasureWindowOfHandMadeSets() {
    // A periodic code repeats its phases: no window tells them apart.
    auto periodic = framesToLockWithErasure({"0101", "0011"});
    QVERIFY(periodic.isOk());
    QVERIFY(!periodic.value().has_value());
    // 0001 and 0011 differ in one bit per period: one missed frame needs a longer window.
    const std::vector<std::string> close{"0001", "0011"};
    auto longer = framesToLockWithErasure(close);
    QVERIFY(longer.isOk());
    QVERIFY(longer->has_value());
    QVERIFY(*longer.value() > 4);
    QCOMPARE(longer.value(), bruteFramesToLockWithErasure(close));
    auto bad = framesToLockWithErasure({"0001", "01"});
    QVERIFY(!bad.isOk());
  }

  void matchFindsLedAndPhaseAtEveryPhase() {
    auto set = designCodeSet(options(5, 12, 0.5, 2));
    QVERIFY(set.isOk());
    const std::size_t bits = 12;
    for (std::size_t led = 0; led < set->codes.size(); ++led)
      for (long long newest = 100; newest < 100 + static_cast<long long>(bits); ++newest) {
        const auto window = shownFrames(set->codes[led], newest - static_cast<long long>(bits) + 1, bits);
        auto match = matchCode(window, set->codes, 0);
        QVERIFY2(match.isOk(), match.error().c_str());
        QVERIFY(match->has_value());
        QCOMPARE(match.value()->led, led);
        QCOMPARE(match.value()->phase, static_cast<std::size_t>(newest % static_cast<long long>(bits)));
        QCOMPARE(match.value()->distance, std::size_t{0});
        QVERIFY(!match.value()->ambiguous);
      }
  }

  void matchSurvivesOneMissedFrame() {
    auto set = designCodeSet(options(5, 10, 0.5, 2));
    QVERIFY(set.isOk());
    QVERIFY(set->frames_to_lock_with_erasure.has_value());
    const std::size_t bits = 10;
    // matchCode wants a period of known frames, so the window is at least one frame longer.
    const std::size_t length = std::max(*set->frames_to_lock_with_erasure, bits + 1);
    for (std::size_t led = 0; led < set->codes.size(); ++led)
      for (long long newest = 50; newest < 50 + static_cast<long long>(bits); ++newest)
        for (std::size_t missed = 0; missed < length; ++missed) {
          auto window = shownFrames(set->codes[led], newest - static_cast<long long>(length) + 1, length);
          window[missed] = -1;
          auto match = matchCode(window, set->codes, 0);
          QVERIFY(match.isOk());
          QVERIFY(match->has_value());
          QCOMPARE(match.value()->led, led);
          QCOMPARE(match.value()->phase, static_cast<std::size_t>(newest % static_cast<long long>(bits)));
          QVERIFY(!match.value()->ambiguous);
        }
  }

  void matchCorrectsOneMisreadFrame() {
    auto set = designCodeSet(options(5, 12, 0.5, 2));
    QVERIFY(set.isOk());
    QVERIFY(set->correctable_errors >= 1);
    const std::size_t bits = 12;
    for (std::size_t led = 0; led < set->codes.size(); ++led)
      for (long long newest = 7; newest < 7 + static_cast<long long>(bits); ++newest)
        for (std::size_t flipped = 0; flipped < bits; ++flipped) {
          auto window = shownFrames(set->codes[led], newest - static_cast<long long>(bits) + 1, bits);
          window[flipped] = 1 - window[flipped];
          auto match = matchCode(window, set->codes, set->correctable_errors);
          QVERIFY(match.isOk());
          QVERIFY(match->has_value());
          QCOMPARE(match.value()->led, led);
          QCOMPARE(match.value()->phase, static_cast<std::size_t>(newest % static_cast<long long>(bits)));
          QCOMPARE(match.value()->distance, std::size_t{1});
          QVERIFY(!match.value()->ambiguous);
        }
  }

  void matchReportsAmbiguityAndNothing() {
    const std::vector<std::string> codes{"0001", "0111"};
    // 0011 is one bit from a shift of either code.
    auto tie = matchCode({0, 0, 1, 1}, codes, 1);
    QVERIFY(tie.isOk());
    QVERIFY(tie->has_value());
    QVERIFY(tie.value()->ambiguous);
    QCOMPARE(tie.value()->distance, std::size_t{1});
    QCOMPARE(tie.value()->led, std::size_t{0});
    // Nothing that close when no bit may disagree.
    auto strict = matchCode({0, 0, 1, 1}, codes, 0);
    QVERIFY(strict.isOk());
    QVERIFY(!strict->has_value());
    // Fewer known frames than a period: no decision.
    auto short_window = matchCode({0, -1, 1, 1}, codes, 4);
    QVERIFY(short_window.isOk());
    QVERIFY(!short_window->has_value());
    auto too_few = matchCode({1, 1, 1}, codes, 4);
    QVERIFY(too_few.isOk());
    QVERIFY(!too_few->has_value());
    // A longer window with the unknown frame still decides.
    auto with_gap = matchCode({1, 0, -1, 0, 1}, codes, 0);
    QVERIFY(with_gap.isOk());
    QVERIFY(with_gap->has_value());
    QCOMPARE(with_gap.value()->led, std::size_t{0});
    QCOMPARE(with_gap.value()->phase, std::size_t{3});
    QVERIFY(!with_gap.value()->ambiguous);
  }

  void flashingVehicleCarriesTheDesignedCodes() {
    auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led-flashing.json");
    QVERIFY2(uuv.isOk(), uuv.error().c_str());
    auto set = designCodeSet(options(5, 12, 0.5, 2));
    QVERIFY(set.isOk());
    QCOMPARE(uuv->leds.size(), set->codes.size());
    for (std::size_t i = 0; i < set->codes.size(); ++i) QCOMPARE(uuv->leds[i].flash_code, set->codes[i]);
  }

  void matchRefusesMalformedInput() {
    QVERIFY(!matchCode({1, 0, 2, 0}, {"0001", "0111"}, 1).isOk());
    QVERIFY(!matchCode({1, 0, 1, 0}, {"0001", "011"}, 1).isOk());
    QVERIFY(!matchCode({1, 0, 1, 0}, {}, 1).isOk());
    QVERIFY(!matchCode({1, 0, 1, 0}, {"00a1"}, 1).isOk());
  }
};

QTEST_GUILESS_MAIN(TestFlashCodes)
#include "tst_flash_codes.moc"
