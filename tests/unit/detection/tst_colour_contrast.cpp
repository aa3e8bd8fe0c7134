// The colour-contrast channel equals its per-pixel definition, pixel for pixel and region for
// region: C - max(O1, O2) clipped at 0; 8-connected colourless regions (C clipped and less
// contrast than the core's), numbered by their first pixel in raster order; each region's ring
// the other 8-neighbours of its pixels (counted once per colourless pixel they border); a
// region of at least 4 pixels is a core (full scale) when its ring mean reaches the core's
// contrast, or at least half its ring does, or the area where C clipped around it is mostly
// coloured, else it takes its ring's
// contrast; a clipped area holding one or two cores and at most ten times their area becomes at
// least full scale less one across each of its rows. The reference below is that definition written plainly with OpenCV; the channel
// computes it by runs, and must not differ in a single pixel or ring mean.
#include <QtTest>

#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

#include "colour_scene.hpp"
#include "docksight/detection/colour_contrast.hpp"

using namespace docksight::core;
using namespace docksight::testing;

Q_DECLARE_METATYPE(cv::Mat)

namespace {

struct Reference {
  cv::Mat contrast;
  std::vector<ColourContrast::ClippedRegion> regions;
};

Reference referenceContrast(const cv::Mat& bgr, int colour_index, double full_scale, double min_ring_fraction) {
  std::vector<cv::Mat> planes;
  cv::split(bgr, planes);
  const cv::Mat& led = planes[static_cast<std::size_t>(colour_index)];
  const cv::Mat others = cv::max(planes[static_cast<std::size_t>((colour_index + 1) % 3)],
                                 planes[static_cast<std::size_t>((colour_index + 2) % 3)]);
  Reference reference;
  cv::subtract(led, others, reference.contrast);  // saturates at 0
  const int clip_level = static_cast<int>(std::floor(full_scale * (1.0 - 2.0 / 255.0)));
  const double min_ring = min_ring_fraction * full_scale;
  const int known_contrast = static_cast<int>(std::ceil(min_ring));
  cv::Mat led_int, contrast_int;
  led.convertTo(led_int, CV_32S);
  reference.contrast.convertTo(contrast_int, CV_32S);
  const cv::Mat clipped = led_int >= clip_level;
  // Clipped pixels that still show the core's contrast keep it; the colourless rest is filled.
  const cv::Mat colourless = clipped & (contrast_int < known_contrast);
  cv::Mat labels, clip_labels;
  const int count = cv::connectedComponents(colourless, labels, 8, CV_32S);
  const int clip_count = cv::connectedComponents(clipped, clip_labels, 8, CV_32S);
  // Per OpenCV label: first pixel (raster index), area, ring sums, clipped area it lies in.
  std::vector<long long> first(static_cast<std::size_t>(count), -1), sum(static_cast<std::size_t>(count), 0);
  std::vector<int> area(static_cast<std::size_t>(count), 0), ring(static_cast<std::size_t>(count), 0);
  std::vector<int> ring_coloured(static_cast<std::size_t>(count), 0);
  std::vector<int> clip_of(static_cast<std::size_t>(count), 0);
  std::vector<int> clip_area(static_cast<std::size_t>(clip_count), 0), colourless_in_clip(static_cast<std::size_t>(clip_count), 0);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const int clip_label = clip_labels.at<int>(y, x);
      if (clip_label != 0) ++clip_area[static_cast<std::size_t>(clip_label)];
      const int label = labels.at<int>(y, x);
      if (label == 0) continue;
      const std::size_t l = static_cast<std::size_t>(label);
      if (first[l] < 0) first[l] = static_cast<long long>(y) * bgr.cols + x;
      ++area[l];
      clip_of[l] = clip_label;
      ++colourless_in_clip[static_cast<std::size_t>(clip_label)];
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= bgr.cols || ny >= bgr.rows) continue;
          if (colourless.at<std::uint8_t>(ny, nx) != 0) continue;
          sum[l] += contrast_int.at<int>(ny, nx);
          ++ring[l];
          ring_coloured[l] += contrast_int.at<int>(ny, nx) >= known_contrast;
        }
      }
    }
  }
  std::map<long long, int> by_first;
  for (int label = 1; label < count; ++label) by_first[first[static_cast<std::size_t>(label)]] = label;
  std::vector<double> fill(static_cast<std::size_t>(count), 0.0);
  std::vector<int> core_area_in_clip(static_cast<std::size_t>(clip_count), 0), cores_in_clip(static_cast<std::size_t>(clip_count), 0);
  for (const auto& [pixel, label] : by_first) {
    const std::size_t l = static_cast<std::size_t>(label);
    const std::size_t c = static_cast<std::size_t>(clip_of[l]);
    ColourContrast::ClippedRegion region;
    region.area_px = area[l];
    region.ring_contrast = ring[l] > 0 ? static_cast<double>(sum[l]) / ring[l] : 0.0;
    region.clip_area_px = clip_area[c];
    region.colourless_in_clip_px = colourless_in_clip[c];
    const bool ringed_by_colour = region.ring_contrast >= min_ring || 2 * ring_coloured[l] >= ring[l];
    const bool mostly_coloured_clip = clip_area[c] - colourless_in_clip[c] >= colourless_in_clip[c];
    region.led_core = ring[l] > 0 && area[l] >= 4 && (ringed_by_colour || mostly_coloured_clip);
    if (region.led_core) {
      core_area_in_clip[c] += area[l];
      ++cores_in_clip[c];
    }
    fill[l] = region.led_core ? full_scale : std::lround(region.ring_contrast);
    reference.regions.push_back(region);
  }
  const auto set = [&](int y, int x, double value) {
    if (reference.contrast.depth() == CV_16U) {
      reference.contrast.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(value);
    } else {
      reference.contrast.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(value);
    }
  };
  const auto get = [&](int y, int x) -> double {
    return reference.contrast.depth() == CV_16U ? reference.contrast.at<std::uint16_t>(y, x)
                                                : reference.contrast.at<std::uint8_t>(y, x);
  };
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const int label = labels.at<int>(y, x);
      if (label != 0) set(y, x, fill[static_cast<std::size_t>(label)]);
    }
  }
  // A clipped area holding one or two cores and at most ten times their area is their LED's
  // disc: full scale less one, wherever lower, across each of its rows from its first pixel to
  // its last.
  for (int y = 0; y < bgr.rows; ++y) {
    std::map<int, std::pair<int, int>> span;  // clipped label -> first and last column in the row
    for (int x = 0; x < bgr.cols; ++x) {
      const int c = clip_labels.at<int>(y, x);
      if (c == 0) continue;
      const std::size_t k = static_cast<std::size_t>(c);
      if (cores_in_clip[k] == 0 || cores_in_clip[k] > 2 || clip_area[k] > 10 * core_area_in_clip[k]) continue;
      auto [it, fresh] = span.try_emplace(c, x, x);
      if (!fresh) it->second.second = x;
    }
    for (const auto& [c, columns] : span) {
      for (int x = columns.first; x <= columns.second; ++x) set(y, x, std::max(get(y, x), full_scale - 1.0));
    }
  }
  return reference;
}

// Noise with the LED's channel clipped at `clipped_fraction` of the pixels: many small regions
// touching diagonally, along rows and at the frame's edges.
cv::Mat speckled(cv::Size size, int depth, double full_scale, int colour_index, double clipped_fraction,
                 std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat image(size, CV_MAKETYPE(depth, 3));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        double value = rng.uniform(0.0, full_scale);
        if (c == colour_index && rng.uniform(0.0, 1.0) < clipped_fraction) value = full_scale;
        if (depth == CV_16U) {
          image.at<cv::Vec3w>(y, x)[c] = static_cast<std::uint16_t>(value);
        } else {
          image.at<cv::Vec3b>(y, x)[c] = static_cast<std::uint8_t>(value);
        }
      }
    }
  }
  return image;
}

cv::Mat poolScene(cv::Size size, int depth, double full_scale) {
  ColourScene scene;
  scene.size = size;
  scene.full_scale = full_scale;
  const double s = size.width / 720.0;
  scene.leds = ledRing(size, 8, s);
  scene.surfaces = {{cv::Rect(static_cast<int>(size.width / 2 - 60 * s), static_cast<int>(size.height / 2 - 40 * s),
                              static_cast<int>(120 * s), static_cast<int>(80 * s)), 320.0},
                    {cv::Rect(0, 0, static_cast<int>(40 * s), size.height), 300.0}};  // along the left edge
  scene.discs = {{cv::Point2d(size.width - 30 * s, size.height - 30 * s), 50.0 * s, 300.0}};  // off the corner
  return renderColour(scene, depth);
}

}  // namespace

class TestColourContrast final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void matchesThePerPixelDefinition_data() {
    QTest::addColumn<cv::Mat>("image");
    QTest::addColumn<int>("colour_index");
    QTest::addColumn<double>("full_scale");
    QTest::newRow("pool scene, 8-bit, blue") << poolScene({720, 576}, CV_8U, 255.0) << 0 << 255.0;
    QTest::newRow("pool scene, 12-bit, blue") << poolScene({720, 576}, CV_16U, 4095.0) << 0 << 4095.0;
    QTest::newRow("pool scene, 8-bit, red") << poolScene({720, 576}, CV_8U, 255.0) << 2 << 255.0;
    QTest::newRow("speckle 30 %, 8-bit, odd size") << speckled({37, 23}, CV_8U, 255.0, 0, 0.3, 1) << 0 << 255.0;
    QTest::newRow("speckle 55 %, 8-bit, green") << speckled({131, 67}, CV_8U, 255.0, 1, 0.55, 2) << 1 << 255.0;
    QTest::newRow("speckle 45 %, 16-bit, red") << speckled({70, 41}, CV_16U, 1023.0, 2, 0.45, 3) << 2 << 1023.0;
    QTest::newRow("one column") << speckled({1, 40}, CV_8U, 255.0, 0, 0.5, 4) << 0 << 255.0;
    QTest::newRow("one row") << speckled({50, 1}, CV_8U, 255.0, 0, 0.5, 5) << 0 << 255.0;
    QTest::newRow("all clipped: no ring")
        << cv::Mat(cv::Size(33, 17), CV_8UC3, cv::Scalar(255, 255, 255)) << 0 << 255.0;
  }
  void matchesThePerPixelDefinition() {
    QFETCH(cv::Mat, image);
    QFETCH(int, colour_index);
    QFETCH(double, full_scale);
    const Reference reference = referenceContrast(image, colour_index, full_scale, 0.2);
    ColourContrast contrast;
    cv::Mat out;
    // Twice on one object: buffers kept from a frame must not leak into the next.
    for (int pass = 0; pass < 2; ++pass) {
      contrast.compute(image, colour_index, full_scale, 0.2, out);
      QCOMPARE(out.type(), reference.contrast.type());
      QCOMPARE(cv::countNonZero(out != reference.contrast), 0);
      const auto& regions = contrast.lastClippedRegions();
      QCOMPARE(regions.size(), reference.regions.size());
      for (std::size_t i = 0; i < regions.size(); ++i) {
        QCOMPARE(regions[i].area_px, reference.regions[i].area_px);
        // Exactly (QCOMPARE on doubles is fuzzy): the same integer sums over the same counts.
        QVERIFY2(regions[i].ring_contrast == reference.regions[i].ring_contrast,
                 qPrintable(QString("region %1: ring %2, reference %3").arg(i).arg(regions[i].ring_contrast, 0, 'g', 17)
                                .arg(reference.regions[i].ring_contrast, 0, 'g', 17)));
        QCOMPARE(regions[i].clip_area_px, reference.regions[i].clip_area_px);
        QCOMPARE(regions[i].colourless_in_clip_px, reference.regions[i].colourless_in_clip_px);
        QCOMPARE(regions[i].led_core, reference.regions[i].led_core);
      }
    }
  }

  // A frame with clipped regions, then one without: nothing of the first stays.
  void noRegionsAfterAFrameWithRegions() {
    ColourContrast contrast;
    cv::Mat out;
    contrast.compute(poolScene({360, 288}, CV_8U, 255.0), 0, 255.0, 0.2, out);
    QVERIFY(!contrast.lastClippedRegions().empty());
    const cv::Mat water(cv::Size(360, 288), CV_8UC3, cv::Scalar(55, 85, 70));
    contrast.compute(water, 0, 255.0, 0.2, out);
    QVERIFY(contrast.lastClippedRegions().empty());
    QCOMPARE(cv::countNonZero(out), 0);
  }
};

QTEST_GUILESS_MAIN(TestColourContrast)
#include "tst_colour_contrast.moc"
