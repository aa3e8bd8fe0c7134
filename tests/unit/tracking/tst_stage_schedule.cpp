// Stage schedule: parsing (good and bad JSON, errors naming the field), stage lookup by
// separation and by range, blending across boundaries, typing against the owners' schemas, and
// the schedule the default configuration ships.
#include <QtTest>

#include <QJsonDocument>

#include "docksight/detection/fusion.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/tracking/stage_schedule.hpp"
#include "docksight/tracking/tracker.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

namespace {

QJsonObject parse(const char* text) {
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray(text), &error);
  if (error.error != QJsonParseError::NoError || !document.isObject()) qFatal("bad test JSON: %s", text);
  return document.object();
}

const char* kSeparation = R"({
  "by": "separation_px",
  "stages": [
    {"until": 40, "parameters": {"threshold.percentile": 99.0, "fusion.separation_px": 4, "tracker.min_certainty": 0.2}},
    {"until": 100, "parameters": {"threshold.percentile": 99.9, "fusion.separation_px": 6, "gradient.enabled": true}},
    {"parameters": {"threshold.percentile": 99.99, "fusion.separation_px": 10, "gradient.mode": "edges"}}
  ]
})";

const char* kRange = R"({
  "by": "range_m", "blend": 1.0,
  "stages": [
    {"until": 8, "parameters": {"threshold.percentile": 99.0, "threshold.erode_px": 1}},
    {"until": 4, "parameters": {"threshold.percentile": 99.9, "threshold.erode_px": 3}},
    {"parameters": {"threshold.percentile": 99.99}}
  ]
})";

double number(const std::map<std::string, ParameterSet>& overrides, const std::string& owner, const std::string& name) {
  const auto it = overrides.find(owner);
  if (it == overrides.end()) return std::nan("");
  return it->second.getDouble(name, std::nan(""));
}

}  // namespace

class TestStageSchedule final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void parsesGoodJson() {
    const auto schedule = stageScheduleFromJson(parse(kSeparation), "test");
    QVERIFY2(schedule.isOk(), schedule.error().c_str());
    QVERIFY((schedule->by) == ScheduleVariable::SeparationPx);
    QCOMPARE(schedule->stages.size(), std::size_t{3});
    QCOMPARE(*schedule->stages[0].until, 40.0);
    QVERIFY(!schedule->stages[2].until.has_value());
    const auto& far = schedule->stages[0].parameters;
    QCOMPARE(far.at("threshold").getDouble("percentile", 0.0), 99.0);
    QCOMPARE(far.at("fusion").getInt("separation_px", 0), std::int64_t{4});
    QCOMPARE(far.at("tracker").getDouble("min_certainty", 0.0), 0.2);
    QCOMPARE(schedule->stages[1].parameters.at("gradient").getBool("enabled", false), true);
    QCOMPARE(schedule->stages[2].parameters.at("gradient").getString("mode", ""), std::string("edges"));
  }

  void roundTripsThroughJson() {
    const auto schedule = stageScheduleFromJson(parse(kRange), "test");
    QVERIFY2(schedule.isOk(), schedule.error().c_str());
    const auto again = stageScheduleFromJson(stageScheduleToJson(schedule.value()), "again");
    QVERIFY2(again.isOk(), again.error().c_str());
    QVERIFY((again->by) == schedule->by);
    QCOMPARE(again->blend, schedule->blend);
    QCOMPARE(again->stages.size(), schedule->stages.size());
    for (std::size_t i = 0; i < again->stages.size(); ++i) {
      QCOMPARE(again->stages[i].until, schedule->stages[i].until);
      QCOMPARE(again->stages[i].parameters.size(), schedule->stages[i].parameters.size());
      for (const auto& [owner, set] : schedule->stages[i].parameters) {
        QVERIFY(again->stages[i].parameters.at(owner).values() == set.values());
      }
    }
  }

  // The default schedule is the default configuration's; in the format itself an empty object
  // is no schedule.
  void emptyMeansNone() {
    const auto schedule = stageScheduleFromJson(QJsonObject{}, "test");
    QVERIFY(schedule.isOk());
    QVERIFY(schedule->empty());
    const auto none = stageScheduleFromJson(parse(R"({"stages": []})"), "test");
    QVERIFY(none.isOk());
    QVERIFY(none->empty());
    QVERIFY(none->evaluate(50.0).empty());
  }

  void rejectsBadJson_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("field");  // the message must name it
    QTest::newRow("unknown top field") << R"({"by": "range_m", "stages": [], "colour": 1})" << "colour";
    QTest::newRow("no stages") << R"({"by": "range_m"})" << "stages";
    QTest::newRow("stages not array") << R"({"by": "range_m", "stages": {}})" << "stages";
    QTest::newRow("no by") << R"({"stages": [{"parameters": {}}]})" << "by";
    QTest::newRow("bad by") << R"({"by": "speed", "stages": [{"parameters": {}}]})" << "by";
    QTest::newRow("negative blend") << R"({"by": "range_m", "blend": -1, "stages": [{"parameters": {}}]})"
                                    << "blend";
    QTest::newRow("stage not object") << R"({"by": "range_m", "stages": [3]})" << "stages[0]";
    QTest::newRow("until not number")
        << R"({"by": "range_m", "stages": [{"until": "far", "parameters": {}}, {"parameters": {}}]})"
        << "stages[0].until";
    QTest::newRow("missing until")
        << R"({"by": "range_m", "stages": [{"parameters": {}}, {"parameters": {}}]})" << "stages[0].until";
    QTest::newRow("until on last")
        << R"({"by": "range_m", "stages": [{"until": 5, "parameters": {}}]})" << "stages[0].until";
    QTest::newRow("range untils increasing")
        << R"({"by": "range_m", "stages": [{"until": 4, "parameters": {}}, {"until": 8, "parameters": {}}, {"parameters": {}}]})"
        << "stages[1].until";
    QTest::newRow("separation untils decreasing")
        << R"({"by": "separation_px", "stages": [{"until": 80, "parameters": {}}, {"until": 40, "parameters": {}}, {"parameters": {}}]})"
        << "stages[1].until";
    QTest::newRow("unknown stage field")
        << R"({"by": "range_m", "stages": [{"parameters": {}, "when": 3}]})" << "stages[0].when";
    QTest::newRow("missing parameters") << R"({"by": "range_m", "stages": [{}]})" << "stages[0].parameters";
    QTest::newRow("parameters not object")
        << R"({"by": "range_m", "stages": [{"parameters": [1]}]})" << "stages[0].parameters";
    QTest::newRow("key without owner")
        << R"({"by": "range_m", "stages": [{"parameters": {"percentile": 99}}]})" << "stages[0].parameters.percentile";
    QTest::newRow("key empty name")
        << R"({"by": "range_m", "stages": [{"parameters": {"threshold.": 99}}]})" << "stages[0].parameters.threshold.";
    QTest::newRow("array value")
        << R"({"by": "range_m", "stages": [{"parameters": {"threshold.percentile": [99]}}]})"
        << "stages[0].parameters.threshold.percentile";
    QTest::newRow("null value")
        << R"({"by": "range_m", "stages": [{"parameters": {"threshold.percentile": null}}]})"
        << "stages[0].parameters.threshold.percentile";
    QTest::newRow("blend wider than gap")
        << R"({"by": "separation_px", "blend": 50, "stages": [{"until": 40, "parameters": {}}, {"until": 60, "parameters": {}}, {"parameters": {}}]})"
        << "blend";
  }
  void rejectsBadJson() {
    QFETCH(QString, json);
    QFETCH(QString, field);
    const auto schedule = stageScheduleFromJson(parse(json.toUtf8().constData()), "config.json: schedule");
    QVERIFY(!schedule.isOk());
    QVERIFY2(schedule.error().find("config.json: schedule") == 0, schedule.error().c_str());
    QVERIFY2(schedule.error().find(field.toStdString()) != std::string::npos, schedule.error().c_str());
  }

  void stageBySeparation_data() {
    QTest::addColumn<double>("separation_px");
    QTest::addColumn<int>("stage");
    QTest::newRow("far") << 10.0 << 0;
    QTest::newRow("just under first") << 39.9 << 0;
    QTest::newRow("at first boundary") << 40.0 << 1;
    QTest::newRow("middle") << 70.0 << 1;
    QTest::newRow("at second boundary") << 100.0 << 2;
    QTest::newRow("near") << 400.0 << 2;
  }
  void stageBySeparation() {
    QFETCH(double, separation_px);
    QFETCH(int, stage);
    const auto schedule = stageScheduleFromJson(parse(kSeparation), "test");
    QVERIFY(schedule.isOk());
    QCOMPARE(static_cast<int>(schedule->stageIndexAt(separation_px)), stage);
    const auto overrides = schedule->evaluate(separation_px);
    const double expected = schedule->stages[static_cast<std::size_t>(stage)].parameters.at("threshold").getDouble(
        "percentile", 0.0);
    QCOMPARE(number(overrides, "threshold", "percentile"), expected);
  }

  void stageByRange_data() {
    QTest::addColumn<double>("range_m");
    QTest::addColumn<int>("stage");
    QTest::newRow("13 m") << 13.0 << 0;
    QTest::newRow("8.1 m") << 8.1 << 0;
    QTest::newRow("8 m") << 8.0 << 1;
    QTest::newRow("5 m") << 5.0 << 1;
    QTest::newRow("4 m") << 4.0 << 2;
    QTest::newRow("2 m") << 2.0 << 2;
  }
  void stageByRange() {
    QFETCH(double, range_m);
    QFETCH(int, stage);
    const auto schedule = stageScheduleFromJson(parse(kRange), "test");
    QVERIFY(schedule.isOk());
    QCOMPARE(static_cast<int>(schedule->stageIndexAt(range_m)), stage);
  }

  // Within blend/2 of a boundary numbers move linearly from one stage's value to the next.
  void blendsAcrossBoundaries_data() {
    QTest::addColumn<double>("range_m");
    QTest::addColumn<double>("weight");  // 0: stage before the boundary, 1: after
    QTest::addColumn<int>("before");
    QTest::newRow("outside the zone") << 9.0 << 0.0 << 0;
    QTest::newRow("zone start") << 8.5 << 0.0 << 0;
    QTest::newRow("quarter") << 8.25 << 0.25 << 0;
    QTest::newRow("boundary") << 8.0 << 0.5 << 0;
    QTest::newRow("three quarters") << 7.75 << 0.75 << 0;
    QTest::newRow("zone end") << 7.5 << 1.0 << 0;
    QTest::newRow("second boundary, before") << 4.25 << 0.25 << 1;
    QTest::newRow("second boundary, after") << 3.75 << 0.75 << 1;
  }
  void blendsAcrossBoundaries() {
    QFETCH(double, range_m);
    QFETCH(double, weight);
    QFETCH(int, before);
    const auto schedule = stageScheduleFromJson(parse(kRange), "test");
    QVERIFY(schedule.isOk());
    const auto& stages = schedule->stages;
    const double from = stages[static_cast<std::size_t>(before)].parameters.at("threshold").getDouble("percentile", 0);
    const double to = stages[static_cast<std::size_t>(before) + 1].parameters.at("threshold").getDouble("percentile", 0);
    const double value = number(schedule->evaluate(range_m), "threshold", "percentile");
    QVERIFY2(std::abs(value - (from + (to - from) * weight)) < 1e-9, qPrintable(QString::number(value, 'g', 10)));
  }

  void blendKeepsIntegersWhole() {
    const auto schedule = stageScheduleFromJson(parse(kRange), "test");
    QVERIFY(schedule.isOk());
    const auto overrides = schedule->evaluate(8.1);  // between erode 1 and erode 3, nearer 1/3 of the way
    const auto& values = overrides.at("threshold").values();
    QVERIFY(std::holds_alternative<std::int64_t>(values.at("erode_px")));
    // Only named in one of the last two stages: switches at the boundary.
    QVERIFY(schedule->evaluate(3.9).at("threshold").values().count("erode_px") == 0);
  }

  void defaultScheduleFollowsTheReport() {
    const StageSchedule schedule = docksight::fixtures::shippedSchedule();
    QVERIFY(!schedule.validate().has_value());
    QVERIFY(schedule.stages.size() >= 2);
    const auto& far = schedule.stages.front().parameters;
    const auto& near = schedule.stages.back().parameters;
    // Far: lower percentiles, size, certainty, erosion; gradient weighted up. Near: the reverse,
    // and a larger merge separation.
    QVERIFY(far.at("threshold").getDouble("percentile", 0) < near.at("threshold").getDouble("percentile", 0));
    QVERIFY(far.at("threshold").getInt("min_area_px", 0) < near.at("threshold").getInt("min_area_px", 0));
    QVERIFY(far.at("threshold").getInt("erode_px", 0) < near.at("threshold").getInt("erode_px", 0));
    QVERIFY(far.at("tracker").getDouble("min_certainty", 0) < near.at("tracker").getDouble("min_certainty", 0));
    QVERIFY(far.at("gradient").getDouble("weight", 0) > near.at("gradient").getDouble("weight", 0));
    QVERIFY(far.at("fusion").getDouble("separation_px", 0) < near.at("fusion").getDouble("separation_px", 0));
  }

  // Every name the default schedule sets exists in its owner's schema with a valid value: the
  // detector plugins' metadata, fusion's and the tracker's own.
  void defaultScheduleMatchesTheSchemas() {
    std::map<std::string, ParameterSchema> schemas;
    for (const char* id : {"threshold", "gradient"}) {
      const std::string path = std::string(DOCKSIGHT_RESOURCE_DIR) + "/../plugins/detectors/" + id + "/metadata.json";
      const auto metadata = readJsonObject(path);
      QVERIFY2(metadata.isOk(), metadata.isOk() ? "" : metadata.error().c_str());
      auto schema = schemaFromJson(metadata->value(QStringLiteral("parameters")));
      QVERIFY2(schema.isOk(), schema.error().c_str());
      schemas[id] = schema.value();
    }
    schemas["fusion"] = fusionParameterBinder().schema();
    schemas["tracker"] = Tracker::schema();
    const auto lookup = [&](const std::string& owner) -> const ParameterSchema* {
      const auto it = schemas.find(owner);
      return it != schemas.end() ? &it->second : nullptr;
    };
    const auto typed = typedScheduleFor(docksight::fixtures::shippedSchedule(), lookup, "default schedule");
    QVERIFY2(typed.isOk(), typed.isOk() ? "" : typed.error().c_str());
  }

  void validatesAgainstSchemas() {
    const ParameterSchema threshold{ParameterSpec{.name = "percentile", .type = ParameterType::Double,
                                                  .default_value = 99.9, .min = 90.0, .max = 100.0, .unit = "",
                                                  .help = "", .choices = {}}};
    const auto lookup = [&](const std::string& owner) -> const ParameterSchema* {
      return owner == "threshold" ? &threshold : nullptr;
    };
    const auto good = stageScheduleFromJson(
        parse(R"({"by": "range_m", "stages": [{"until": 5, "parameters": {"threshold.percentile": 99}}, {"parameters": {"threshold.percentile": 99.9}}]})"),
        "test");
    QVERIFY(good.isOk());
    QVERIFY(typedScheduleFor(good.value(), lookup, "test").isOk());
    const auto out_of_range = stageScheduleFromJson(
        parse(R"({"by": "range_m", "stages": [{"parameters": {"threshold.percentile": 80}}]})"), "test");
    QVERIFY(out_of_range.isOk());
    const auto range_status = typedScheduleFor(out_of_range.value(), lookup, "test");
    QVERIFY(!range_status.isOk());
    QVERIFY(range_status.error().find("threshold.percentile") != std::string::npos);
    const auto unknown = stageScheduleFromJson(
        parse(R"({"by": "range_m", "stages": [{"parameters": {"threshold.nope": 1, "other.x": 2}}]})"), "test");
    QVERIFY(unknown.isOk());
    QVERIFY(!typedScheduleFor(unknown.value(), lookup, "test").isOk());
  }

  // A whole number written for a double parameter becomes a double, so that it blends
  // continuously across a boundary instead of in whole steps.
  void typingFollowsTheParameterType() {
    const ParameterSchema fusion = fusionParameterBinder().schema();
    const ParameterSchema threshold{ParameterSpec{.name = "erode_px", .type = ParameterType::Int, .default_value = std::int64_t{3},
                                                  .min = 1.0, .max = 15.0, .unit = "px", .help = "", .choices = {}}};
    const auto lookup = [&](const std::string& owner) -> const ParameterSchema* {
      if (owner == "fusion") return &fusion;
      return owner == "threshold" ? &threshold : nullptr;
    };
    const auto schedule = stageScheduleFromJson(parse(R"({"by": "separation_px", "blend": 10, "stages": [
        {"until": 40, "parameters": {"fusion.separation_px": 4, "threshold.erode_px": 1}},
        {"parameters": {"fusion.separation_px": 6, "threshold.erode_px": 2}}]})"), "test");
    QVERIFY(schedule.isOk());
    const auto typed = typedScheduleFor(schedule.value(), lookup, "test");
    QVERIFY2(typed.isOk(), typed.isOk() ? "" : typed.error().c_str());
    const auto at = typed->evaluate(41.0);  // 60 % of the way across the blend
    QVERIFY(std::holds_alternative<double>(at.at("fusion").values().at("separation_px")));
    QCOMPARE(at.at("fusion").getDouble("separation_px", 0.0), 5.2);
    QVERIFY(std::holds_alternative<std::int64_t>(at.at("threshold").values().at("erode_px")));
    QCOMPARE(at.at("threshold").getInt("erode_px", 0), std::int64_t{2});
  }

  // A shipped schedule may name a component the pipeline left out; a user's may not.
  void unknownOwnersDroppedOnlyWhenAsked() {
    const ParameterSchema fusion = fusionParameterBinder().schema();
    const auto lookup = [&](const std::string& owner) -> const ParameterSchema* {
      return owner == "fusion" ? &fusion : nullptr;
    };
    const auto schedule = stageScheduleFromJson(parse(R"({"by": "separation_px", "stages": [
        {"parameters": {"fusion.separation_px": 4, "absent.percentile": 99}}]})"), "test");
    QVERIFY(schedule.isOk());
    const auto strict = typedScheduleFor(schedule.value(), lookup, "test");
    QVERIFY(!strict.isOk());
    QVERIFY(strict.error().find("absent") != std::string::npos);
    const auto lenient = typedScheduleFor(schedule.value(), lookup, "test", true);
    QVERIFY(lenient.isOk());
    QCOMPARE(lenient->stages[0].parameters.size(), std::size_t{1});
    QVERIFY(lenient->stages[0].parameters.count("fusion") == 1);
  }
};

QTEST_GUILESS_MAIN(TestStageSchedule)
#include "tst_stage_schedule.moc"
