// Fusion: merge candidates closer than the separation, keep the best, sort by certainty,
// record every detector that found the LED.
#include <QtTest>

#include "docksight/detection/fusion.hpp"

using namespace docksight::core;

namespace {
Detection candidate(double x, double y, double certainty, const std::string& detector, double area = 10.0) {
  Detection d;
  d.centroid_px = {x, y};
  d.certainty = certainty;
  d.area_px = area;
  d.detectors = {detector};
  return d;
}
}  // namespace

class TestFusion final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // A candidate inside the glow around a more certain LED's saturated core is that LED (the
  // gradient detector's ring of hits around a halo), however far beyond the separation.
  void mergesInsideAHalo_data() {
    QTest::addColumn<double>("distance");
    QTest::addColumn<double>("halo_radius");
    QTest::addColumn<double>("factor");
    QTest::addColumn<double>("scale");
    QTest::addColumn<int>("expected_count");
    QTest::newRow("ring hit inside the halo") << 12.0 << 10.0 << 1.5 << 1.0 << 1;
    QTest::newRow("beyond the halo") << 16.0 << 10.0 << 1.5 << 1.0 << 2;
    QTest::newRow("no halo measured: separation alone") << 12.0 << 0.0 << 1.5 << 1.0 << 2;
    QTest::newRow("factor 0: separation alone") << 12.0 << 10.0 << 0.0 << 1.0 << 2;
    QTest::newRow("separation scaled by the camera") << 9.0 << 0.0 << 0.0 << 2.0 << 1;
    QTest::newRow("separation at the reference camera") << 9.0 << 0.0 << 0.0 << 1.0 << 2;
  }
  void mergesInsideAHalo() {
    QFETCH(double, distance);
    QFETCH(double, halo_radius);
    QFETCH(double, factor);
    QFETCH(double, scale);
    QFETCH(int, expected_count);
    FusionParameters parameters;
    parameters.separation_px = 6.0;
    parameters.halo_merge_factor = factor;
    Detection core = candidate(100.0, 100.0, 1.0, "threshold", 60.0);
    core.halo_radius_px = halo_radius;
    const auto fused = fuseDetections({core, candidate(100.0 + distance, 100.0, 0.3, "gradient")}, parameters, scale);
    QCOMPARE(static_cast<int>(fused.size()), expected_count);
    QCOMPARE(fused.front().centroid_px, core.centroid_px);
    if (expected_count == 1) QCOMPARE(fused.front().detectors, (std::vector<std::string>{"threshold", "gradient"}));
  }
  void mergesCloserThanSeparation_data() {
    QTest::addColumn<double>("distance");
    QTest::addColumn<double>("separation");
    QTest::addColumn<int>("expected_count");
    QTest::newRow("same spot") << 0.0 << 5.0 << 1;
    QTest::newRow("inside") << 4.9 << 5.0 << 1;
    QTest::newRow("at the separation is apart") << 5.0 << 5.0 << 2;
    QTest::newRow("far") << 50.0 << 5.0 << 2;
    QTest::newRow("zero separation never merges") << 0.0 << 0.0 << 2;
    QTest::newRow("large separation") << 30.0 << 40.0 << 1;
  }
  void mergesCloserThanSeparation() {
    QFETCH(double, distance);
    QFETCH(double, separation);
    QFETCH(int, expected_count);
    FusionParameters parameters;
    parameters.separation_px = separation;
    const auto fused = fuseDetections({candidate(100.0, 100.0, 0.9, "threshold"),
                                       candidate(100.0 + distance * 0.6, 100.0 + distance * 0.8, 0.4, "gradient")},
                                      parameters);
    QCOMPARE(static_cast<int>(fused.size()), expected_count);
  }

  void keepsTheBestAndRecordsAllDetectors() {
    FusionParameters parameters;
    parameters.separation_px = 8.0;
    // The gradient detector hit the rim (less certain), the threshold detector the centre.
    const auto fused = fuseDetections({candidate(103.0, 100.0, 0.3, "gradient"),
                                       candidate(100.0, 100.0, 1.0, "threshold", 80.0)},
                                      parameters);
    QCOMPARE(fused.size(), std::size_t{1});
    QCOMPARE(fused[0].centroid_px, cv::Point2d(100.0, 100.0));
    QCOMPARE(fused[0].certainty, 1.0);
    QCOMPARE(fused[0].area_px, 80.0);
    QCOMPARE(fused[0].detectors, (std::vector<std::string>{"threshold", "gradient"}));
    QVERIFY(fused[0].foundBy("gradient"));
  }

  void sortsByCertainty() {
    FusionParameters parameters;
    const auto fused = fuseDetections({candidate(10.0, 10.0, 0.2, "threshold"),
                                       candidate(50.0, 10.0, 0.9, "threshold"),
                                       candidate(90.0, 10.0, 0.5, "gradient")},
                                      parameters);
    QCOMPARE(fused.size(), std::size_t{3});
    QCOMPARE(fused[0].certainty, 0.9);
    QCOMPARE(fused[1].certainty, 0.5);
    QCOMPARE(fused[2].certainty, 0.2);
  }

  void dropsBelowMinimumCertainty() {
    FusionParameters parameters;
    parameters.min_certainty = 0.5;
    const auto fused = fuseDetections({candidate(10.0, 10.0, 0.49, "gradient"),
                                       candidate(50.0, 10.0, 0.5, "threshold")},
                                      parameters);
    QCOMPARE(fused.size(), std::size_t{1});
    QCOMPARE(fused[0].centroid_px.x, 50.0);
  }

  void dropsNonFiniteCentroids() {
    const auto fused = fuseDetections({candidate(std::nan(""), 10.0, 1.0, "threshold")}, FusionParameters{});
    QVERIFY(fused.empty());
  }

  void detectorIdsAreNotRepeated() {
    FusionParameters parameters;
    parameters.separation_px = 10.0;
    const auto fused = fuseDetections({candidate(10.0, 10.0, 0.9, "threshold"),
                                       candidate(12.0, 10.0, 0.8, "threshold"),
                                       candidate(11.0, 11.0, 0.7, "gradient")},
                                      parameters);
    QCOMPARE(fused.size(), std::size_t{1});
    QCOMPARE(fused[0].detectors, (std::vector<std::string>{"threshold", "gradient"}));
  }

  void schemaAndParameters() {
    const ParameterBinder<FusionParameters>& binder = fusionParameterBinder();
    QVERIFY2(binder.status().isOk(), binder.status().message().c_str());
    const ParameterSchema& schema = binder.schema();
    QVERIFY(findSpec(schema, "separation_px") != nullptr);
    QVERIFY(findSpec(schema, "min_certainty") != nullptr);
    ParameterSet values;
    values.set("separation_px", 12.5);
    auto parsed = binder.apply(values, binder.defaults());
    QVERIFY(parsed.isOk());
    QCOMPARE(parsed->separation_px, 12.5);
    QCOMPARE(parsed->min_certainty, std::get<double>(findSpec(schema, "min_certainty")->default_value));
    ParameterSet bad;
    bad.set("min_certainty", 2.0);
    QVERIFY(!binder.apply(bad, binder.defaults()).isOk());
    ParameterSet unknown;
    unknown.set("separation", 1.0);
    auto rejected = binder.apply(unknown, binder.defaults());
    QVERIFY(!rejected.isOk());
    QVERIFY(!rejected.error().empty());
  }
};

QTEST_GUILESS_MAIN(TestFusion)
#include "tst_fusion.moc"
