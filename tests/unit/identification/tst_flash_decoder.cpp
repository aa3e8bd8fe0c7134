// The flash-code decoder and the "flashing" identifier on tracks that show a code frame by frame,
// as on/off (the '0' frames missed) or bright/dim (the '0' frames dimmer): a code is named once
// its window is full, survives a dropped frame, a frame delivered twice and one misread frame,
// re-locks after a long gap, and a track moved onto another LED is not renamed at once. The
// identifier names the LEDs of a ring, which geometry alone can only report ambiguous.
#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

#include "docksight/io/model_files.hpp"
#include "flash_decoder.hpp"
#include "flashing_identifier.hpp"

using namespace docksight;
using docksight::plugins::flashing::FlashDecoder;
using docksight::plugins::flashing::FlashDecoderSettings;
using docksight::plugins::flashing::FlashingIdentifier;

namespace {

const std::vector<std::string> kCodes = {"001001001111", "001010101011", "001011010011", "001110011111",
                                         "010110111011"};
constexpr double kInterval_s = 0.1;

enum class Keying { OnOff, BrightDim };

// One frame of tracks: track k (id 10 + k) shows code `leds[k]` at frame `frame + offsets[k]`.
struct Scene final {
  std::vector<core::Track> tracks;
  std::vector<core::Detection> detections;
};

Scene sceneAt(long long frame, const std::vector<std::size_t>& leds, Keying keying, double flux_scale = 1.0,
              const std::vector<std::string>& codes = kCodes) {
  Scene scene;
  for (std::size_t k = 0; k < leds.size(); ++k) {
    const std::string& code = codes[leds[k]];
    const bool on = code[static_cast<std::size_t>(frame % static_cast<long long>(code.size()))] == '1';
    core::Track track;
    track.id = 10 + static_cast<int>(k);
    track.confirmed = true;
    if (on || keying == Keying::BrightDim) {
      core::Detection detection;
      detection.centroid_px = cv::Point2d(100.0 + 40.0 * static_cast<double>(k), 200.0);
      detection.area_px = on ? 40.0 : 20.0;
      detection.mean_intensity = (on ? 200.0 : 120.0) * flux_scale;
      track.detection_index = static_cast<int>(scene.detections.size());
      scene.detections.push_back(detection);
    } else {
      track.detection_index = -1;
    }
    scene.tracks.push_back(track);
  }
  return scene;
}

FlashDecoder decoderFor(const std::vector<std::string>& codes = kCodes) {
  FlashDecoder decoder;
  const core::Status configured = decoder.configure(codes, FlashDecoderSettings{});
  if (!configured.isOk()) qFatal("%s", configured.message().c_str());
  return decoder;
}

void observeFrame(FlashDecoder& decoder, long long frame, double time_s, const std::vector<std::size_t>& leds,
                  Keying keying, double flux_scale = 1.0) {
  const Scene scene = sceneAt(frame, leds, keying, flux_scale);
  decoder.observe(time_s, 1000.0, scene.tracks, scene.detections);
}

std::vector<std::size_t> allLeds() { return {0, 1, 2, 3, 4}; }

// The identifier's input for one frame of `scene` at `frame` (0.1 s apart): every track
// confirmed, followed and a candidate.
core::IdentifierInput inputFor(Scene& scene, long long frame, core::Frame& frame_data, const core::UuvModel& uuv) {
  frame_data.timestamp_ns = frame * 100'000'000;
  frame_data.exposure_us = 1000.0;
  core::IdentifierInput input;
  input.frame = &frame_data;
  input.detections = &scene.detections;
  input.tracks = &scene.tracks;
  input.followed_tracks = &scene.tracks;
  input.uuv = &uuv;
  for (const auto& track : scene.tracks) input.candidates.push_back(static_cast<std::size_t>(track.detection_index));
  return input;
}

}  // namespace

class TestFlashDecoder : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void windowIsWhatTheCodeSetNeeds() {
    auto described = core::describeCodeSet(kCodes);
    QVERIFY(described.isOk());
    QCOMPARE(FlashDecoder::windowFor(described.value()), described->frames_to_lock_with_erasure.value());
    QCOMPARE(decoderFor().window(), std::size_t{12});
  }

  void codeIsNamedOnceTheWindowIsFull_data() {
    QTest::addColumn<int>("keying");
    QTest::addColumn<int>("start_frame");
    QTest::newRow("on/off from phase 0") << static_cast<int>(Keying::OnOff) << 0;
    QTest::newRow("on/off from phase 5") << static_cast<int>(Keying::OnOff) << 5;
    QTest::newRow("bright/dim from phase 0") << static_cast<int>(Keying::BrightDim) << 0;
    QTest::newRow("bright/dim from phase 7") << static_cast<int>(Keying::BrightDim) << 7;
  }
  void codeIsNamedOnceTheWindowIsFull() {
    QFETCH(int, keying);
    QFETCH(int, start_frame);
    FlashDecoder decoder = decoderFor();
    const std::vector<std::size_t> leds = {3, 0, 4, 1, 2};
    // The histories start at each track's first sighting; on/off tracks start seen.
    long long frame = start_frame;
    if (static_cast<Keying>(keying) == Keying::OnOff) {
      while (kCodes[3][static_cast<std::size_t>(frame % 12)] != '1') ++frame;
    }
    std::size_t named_after = 0;
    for (std::size_t n = 1; n <= 30; ++n, ++frame) {
      observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, static_cast<Keying>(keying));
      const auto match = decoder.decode(10);
      if (!match) {
        QVERIFY2(n < 30, "never named");
        continue;
      }
      if (named_after == 0) named_after = n;
      QCOMPARE(match->led, std::size_t{3});
      QCOMPARE(match->phase, static_cast<std::size_t>(frame % 12));
      QVERIFY(!match->ambiguous);
    }
    // Named as soon as the window is full, not before.
    QVERIFY2(named_after >= decoder.window(), qPrintable(QString("named after %1 frames").arg(named_after)));
    QVERIFY2(named_after <= decoder.window() + 12, qPrintable(QString("named after %1 frames").arg(named_after)));
  }

  void everyTrackIsNamedItsOwnLed() {
    FlashDecoder decoder = decoderFor();
    const std::vector<std::size_t> leds = {4, 2, 0, 3, 1};
    for (long long frame = 0; frame < 24; ++frame)
      observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, Keying::BrightDim);
    for (std::size_t k = 0; k < leds.size(); ++k) {
      const auto match = decoder.decode(10 + static_cast<int>(k));
      QVERIFY(match.has_value());
      QCOMPARE(match->led, leds[k]);
    }
  }

  // A dropped frame (its time is two intervals after the last one) is an unknown bit, so the
  // phases stay right; a frame delivered twice is ignored; a misread frame is one bit error.
  void survivesADroppedADoubledAndAMisreadFrame_data() {
    QTest::addColumn<QString>("fault");
    QTest::newRow("dropped") << "dropped";
    QTest::newRow("doubled") << "doubled";
    QTest::newRow("misread") << "misread";
  }
  void survivesADroppedADoubledAndAMisreadFrame() {
    QFETCH(QString, fault);
    FlashDecoder decoder = decoderFor();
    const std::vector<std::size_t> leds = allLeds();
    for (long long frame = 0; frame < 40; ++frame) {
      const double time_s = static_cast<double>(frame) * kInterval_s;
      if (frame == 20 && fault == "dropped") continue;
      if (frame == 20 && fault == "misread") {
        Scene scene = sceneAt(frame, leds, Keying::BrightDim);
        // Track 0's blob read at the other level.
        core::Detection& blob = scene.detections[static_cast<std::size_t>(scene.tracks[0].detection_index)];
        const bool on = kCodes[0][static_cast<std::size_t>(frame % 12)] == '1';
        blob.area_px = on ? 20.0 : 40.0;
        blob.mean_intensity = on ? 120.0 : 200.0;
        decoder.observe(time_s, 1000.0, scene.tracks, scene.detections);
      } else {
        observeFrame(decoder, frame, time_s, leds, Keying::BrightDim);
      }
      if (frame == 20 && fault == "doubled") observeFrame(decoder, frame, time_s, leds, Keying::BrightDim);
      if (frame < 12) continue;
      for (std::size_t k = 0; k < leds.size(); ++k) {
        const auto match = decoder.decode(10 + static_cast<int>(k));
        QVERIFY2(match.has_value(), qPrintable(QString("frame %1, track %2 unnamed").arg(frame).arg(k)));
        QCOMPARE(match->led, leds[k]);
        QCOMPARE(match->phase, static_cast<std::size_t>(frame % 12));
      }
    }
  }

  // Exposure steps and new threshold stages move every level at once: the bits are read against
  // the levels around each frame, so a step costs at most a few unnamed frames (until the frames
  // after it show both levels), never a wrong name, and the window then names every LED again.
  void brightDimSurvivesALevelStep_data() {
    QTest::addColumn<double>("step");
    QTest::newRow("twice as bright") << 2.0;
    QTest::newRow("half as bright") << 0.5;
    QTest::newRow("1.4 times") << 1.4;
  }
  void brightDimSurvivesALevelStep() {
    QFETCH(double, step);
    FlashDecoder decoder = decoderFor();
    const std::vector<std::size_t> leds = allLeds();
    std::vector<int> unnamed(leds.size(), 0);
    for (long long frame = 0; frame < 48; ++frame) {
      const double scale = frame < 18 ? 1.0 : step;
      observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, Keying::BrightDim, scale);
      if (frame < 12) continue;
      for (std::size_t k = 0; k < leds.size(); ++k) {
        const auto match = decoder.decode(10 + static_cast<int>(k));
        if (!match) {
          ++unnamed[k];
          QVERIFY2(frame < 18 + 12, qPrintable(QString("frame %1, track %2 unnamed a window after the step").arg(frame).arg(k)));
          continue;
        }
        QCOMPARE(match->led, leds[k]);
      }
    }
    for (std::size_t k = 0; k < leds.size(); ++k)
      QVERIFY2(unnamed[k] <= 6, qPrintable(QString("track %1 unnamed for %2 frames").arg(k).arg(unnamed[k])));
  }

  void aLongGapRestartsTheHistories() {
    FlashDecoder decoder = decoderFor();
    const std::vector<std::size_t> leds = allLeds();
    long long frame = 0;
    for (; frame < 20; ++frame) observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, Keying::BrightDim);
    QVERIFY(decoder.decode(10).has_value());
    frame += 10;  // ten frames lost
    observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, Keying::BrightDim);
    QVERIFY(!decoder.decode(10).has_value());
    QCOMPARE(decoder.bits(10).size(), std::size_t{1});
    for (std::size_t n = 1; n < decoder.window(); ++n) {
      ++frame;
      observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, leds, Keying::BrightDim);
    }
    const auto match = decoder.decode(10);
    QVERIFY(match.has_value());
    QCOMPARE(match->led, std::size_t{0});
  }

  // The tracker moved a track onto another LED: its window shows the new code within a period,
  // but it is left unnamed until a whole window of frames has shown it.
  void aTrackMovedOntoAnotherLedIsNotRenamedAtOnce() {
    FlashDecoder decoder = decoderFor();
    long long frame = 0;
    for (; frame < 24; ++frame) observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, {1}, Keying::BrightDim);
    QCOMPARE(decoder.decode(10)->led, std::size_t{1});
    std::optional<long long> renamed_at;
    const long long moved_at = frame;
    for (; frame < moved_at + 40; ++frame) {
      observeFrame(decoder, frame, static_cast<double>(frame) * kInterval_s, {3}, Keying::BrightDim);
      const auto match = decoder.decode(10);
      if (match) QVERIFY2(match->led == 1 || match->led == 3, "named an LED it never showed");
      if (match && match->led == 1) QVERIFY2(!renamed_at, "named back");
      if (match && match->led == 3 && !renamed_at) renamed_at = frame;
    }
    QVERIFY(renamed_at.has_value());
    QVERIFY2(*renamed_at - moved_at >= static_cast<long long>(decoder.window()),
             qPrintable(QString("renamed %1 frames after the move").arg(*renamed_at - moved_at)));
  }

  void identifierNamesEveryLedOfARing() {
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/dock-ring-8white-flashing.json");
    QVERIFY2(uuv.isOk(), uuv.isOk() ? "" : uuv.error().c_str());
    std::vector<std::string> codes;
    for (const auto& led : uuv->leds) codes.push_back(led.flash_code);
    // The ring is symmetric: its blobs are told apart by their codes only.
    const std::vector<std::size_t> leds = {5, 2, 7, 0, 4, 1, 6, 3};
    FlashingIdentifier identifier;
    core::Frame frame_data;
    std::vector<core::LedIdentity> identities;
    for (long long frame = 0; frame < 30; ++frame) {
      Scene scene = sceneAt(frame, leds, Keying::BrightDim, 1.0, codes);
      auto result = identifier.identify(inputFor(scene, frame, frame_data, uuv.value()));
      QVERIFY2(result.isOk(), result.isOk() ? "" : result.error().c_str());
      identities = result.value();
      if (frame < 11) QVERIFY(identities.empty());
    }
    QCOMPARE(identities.size(), leds.size());
    for (const auto& identity : identities) {
      QCOMPARE(identity.led_index, leds[identity.detection_index]);
      QCOMPARE(identity.method, std::string("flash code"));
      QVERIFY(!identity.ambiguous);
    }
  }

  void identifierRefusesAModelWithoutCodes() {
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/dock-ring-8white.json");
    QVERIFY(uuv.isOk());
    FlashingIdentifier identifier;
    core::Frame frame_data;
    std::vector<core::Detection> detections;
    std::vector<core::Track> tracks;
    core::IdentifierInput input;
    input.frame = &frame_data;
    input.detections = &detections;
    input.followed_tracks = &tracks;
    input.uuv = &uuv.value();
    auto result = identifier.identify(input);
    QVERIFY(!result.isOk());
    QVERIFY2(result.error().find("has no flash code") != std::string::npos, result.error().c_str());
  }

  // A trial fit (sequence false) names nothing and leaves the histories as they were.
  void aTrialLeavesTheHistories() {
    auto uuv = core::loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led-flashing.json");
    QVERIFY(uuv.isOk());
    FlashingIdentifier identifier;
    core::Frame frame_data;
    for (long long frame = 0; frame < 20; ++frame) {
      Scene scene = sceneAt(frame, allLeds(), Keying::BrightDim);
      core::IdentifierInput input = inputFor(scene, frame, frame_data, uuv.value());
      input.sequence = frame % 2 == 0;  // every other call a trial
      const auto before = identifier.decoder().bits(10);
      QVERIFY(identifier.identify(input).isOk());
      if (!input.sequence) QCOMPARE(identifier.decoder().bits(10), before);
    }
  }
};

QTEST_GUILESS_MAIN(TestFlashDecoder)
#include "tst_flash_decoder.moc"
