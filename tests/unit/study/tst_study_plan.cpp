// Study plans: what a plan expands to, and every refusal naming the file and the field.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>
#include <set>

#include "docksight/study/study_plan.hpp"
#include "docksight/study/study_trial.hpp"

using namespace docksight::core;

namespace {

QJsonObject parse(const char* text) { return QJsonDocument::fromJson(QByteArray(text)).object(); }

const char* kGrid = R"({"name": "g", "design": "grid", "seeds": [4, 9],
  "factors": {"start_range_m": [8, 12], "depth_m": [3, 20], "error_budget": ["none", "careful"]}})";

}  // namespace

class TestStudyPlan : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void gridIsEveryCombinationTimesSeeds() {
    auto plan = studyPlanFromJson(parse(kGrid), "g.json", "/plans");
    QVERIFY2(plan, plan ? "" : plan.error().c_str());
    QCOMPARE(plan->trials.size(), std::size_t(16));
    std::set<std::string> combinations, ids;
    for (const StudyTrial& trial : plan->trials) {
      combinations.insert(QJsonDocument(trial.settings).toJson(QJsonDocument::Compact).toStdString() +
                          std::to_string(trial.seed));
      ids.insert(trial.id);
      QCOMPARE(trial.index, static_cast<int>(&trial - plan->trials.data()));
    }
    QCOMPARE(combinations.size(), std::size_t(16));
    QCOMPARE(ids.size(), std::size_t(16));
    // First factor slowest, seeds fastest.
    QCOMPARE(plan->trials[0].seed, std::int64_t(4));
    QCOMPARE(plan->trials[1].seed, std::int64_t(9));
    QCOMPARE(plan->trials[0].settings.value("start_range_m").toDouble(), 8.0);
    QCOMPARE(plan->trials[15].settings.value("start_range_m").toDouble(), 12.0);
    QCOMPARE(plan->condition_factors, (std::vector<std::string>{"depth_m", "error_budget"}));
    QVERIFY(!plan->trials[0].condition().contains("start_range_m"));
    QCOMPARE(plan->range_bin_m, 2.0);
    QCOMPARE(plan->frame_limit, 0);
  }

  void idsAndHashAreStable() {
    auto a = studyPlanFromJson(parse(kGrid), "g.json", "/plans");
    auto b = studyPlanFromJson(parse(kGrid), "elsewhere.json", "/plans");
    QVERIFY(a && b);
    QCOMPARE(a->hash, b->hash);
    for (std::size_t i = 0; i < a->trials.size(); ++i) QCOMPARE(a->trials[i].id, b->trials[i].id);
    QVERIFY(QString::fromStdString(a->trials[3].id).startsWith("t0003-"));
    QCOMPARE(a->findTrial("3"), &a->trials[3]);
    QCOMPARE(a->findTrial(a->trials[5].id), &a->trials[5]);
    QCOMPARE(a->findTrial("nope"), nullptr);
  }

  void budgetFilesBecomeAbsolute() {
    auto plan = studyPlanFromJson(
        parse(R"({"name": "b", "design": "grid", "seeds": 1, "factors": {"error_budget": ["none", "mine/b.json"]}})"),
        "b.json", "/plans");
    QVERIFY(plan);
    QCOMPARE(plan->trials[1].settings.value("error_budget").toString(), QString("/plans/mine/b.json"));
    QCOMPARE(plan->normalized.value("factors").toObject().value("error_budget").toArray().at(1).toString(),
             QString("/plans/mine/b.json"));
  }

  void strayLightsReachTheSimulator() {
    auto plan = studyPlanFromJson(parse(R"({"name": "s", "design": "grid", "seeds": 1,
      "factors": {"stray_lights": [0, 2], "distractors": [1]}})"), "s.json", "/");
    QVERIFY2(plan, plan ? "" : plan.error().c_str());
    QCOMPARE(plan->trials.size(), std::size_t(2));
    auto configuration = studyTrialConfiguration(plan->trials[1]);
    QVERIFY2(configuration, configuration ? "" : configuration.error().c_str());
    const QJsonObject simulator = configuration->parameters.at(configuration->source);
    QCOMPARE(simulator.value("stray_lights").toInteger(), qint64(2));
    QCOMPARE(simulator.value("distractors").toInteger(), qint64(1));
  }

  void randomPlanDrawsReproducibly() {
    const char* text = R"({"name": "r", "design": "random", "samples": 30, "sample_seed": 7, "seeds": 2,
      "factors": {"start_range_m": {"min": 4, "max": 12}, "distractors": {"min": 0, "max": 3},
                  "filter": ["none", "kalman"]}})";
    auto a = studyPlanFromJson(parse(text), "r.json", "/");
    auto b = studyPlanFromJson(parse(text), "r.json", "/");
    QVERIFY2(a, a ? "" : a.error().c_str());
    QCOMPARE(a->trials.size(), std::size_t(60));
    std::set<qint64> distractors;
    for (std::size_t i = 0; i < a->trials.size(); ++i) {
      QCOMPARE(a->trials[i].settings, b->trials[i].settings);
      const double range = a->trials[i].settings.value("start_range_m").toDouble();
      QVERIFY(range >= 4.0 && range <= 12.0);
      distractors.insert(a->trials[i].settings.value("distractors").toInteger());
    }
    QCOMPARE(distractors, (std::set<qint64>{0, 1, 2, 3}));
    // Both seeds of one sample share its settings.
    QCOMPARE(a->trials[0].settings, a->trials[1].settings);
    QVERIFY(a->trials[0].settings != a->trials[2].settings);
  }

  void refusals_data() {
    QTest::addColumn<QString>("plan");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown top-level key") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {}, "extra": 1})"
                                           << "p.json: unknown key 'extra'";
    QTest::newRow("no name") << R"({"design": "grid", "seeds": 1, "factors": {}})" << "p.json: 'name' is missing";
    QTest::newRow("bad design") << R"({"name": "x", "design": "sweep", "seeds": 1, "factors": {}})"
                                << "p.json: 'design' must be grid or random";
    QTest::newRow("no seeds") << R"({"name": "x", "design": "grid", "factors": {}})" << "p.json: seeds is missing";
    QTest::newRow("seed twice") << R"({"name": "x", "design": "grid", "seeds": [1, 1], "factors": {}})"
                                << "p.json: seeds lists 1 twice";
    QTest::newRow("seed count zero") << R"({"name": "x", "design": "grid", "seeds": 0, "factors": {}})"
                                     << "p.json: seeds = 0 must be a whole number of seeds";
    QTest::newRow("unknown factor") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"speed": [1]}})"
                                    << "p.json: factors: unknown factor 'speed'";
    QTest::newRow("value out of range")
        << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"depth_m": [3, 2000]}})"
        << "p.json: factors.depth_m[1] = 2000 is outside [0, 1000]";
    QTest::newRow("text where number") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"depth_m": ["3"]}})"
                                       << "p.json: factors.depth_m[0] must be a number";
    QTest::newRow("empty list") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"depth_m": []}})"
                                << "p.json: factors.depth_m is an empty list";
    QTest::newRow("duplicate value") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"depth_m": [3, 3]}})"
                                     << "p.json: factors.depth_m lists [3] twice";
    QTest::newRow("range in a grid")
        << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"depth_m": {"min": 1, "max": 2}}})"
        << "p.json: factors.depth_m: a grid takes a list of values, not a range";
    QTest::newRow("range upside down")
        << R"({"name": "x", "design": "random", "samples": 2, "sample_seed": 1, "seeds": 1, "factors": {"depth_m": {"min": 5, "max": 2}}})"
        << "p.json: factors.depth_m: 'max' must be greater than 'min'";
    QTest::newRow("range unknown key")
        << R"({"name": "x", "design": "random", "samples": 2, "sample_seed": 1, "seeds": 1, "factors": {"depth_m": {"min": 1, "max": 2, "step": 1}}})"
        << "p.json: factors.depth_m: unknown key 'step'";
    QTest::newRow("random without samples")
        << R"({"name": "x", "design": "random", "sample_seed": 1, "seeds": 1, "factors": {}})" << "p.json: 'samples' is missing";
    QTest::newRow("samples in a grid") << R"({"name": "x", "design": "grid", "samples": 3, "seeds": 1, "factors": {}})"
                                       << "p.json: 'samples' belongs to a random plan, not a grid";
    QTest::newRow("scenario without approach")
        << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"scenario": ["barge"]}})"
        << "p.json: factors.scenario[0] 'barge' is not a scenario a study runs";
    QTest::newRow("bad filter id") << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"filter": ["Kalman!"]}})"
                                   << "p.json: factors.filter[0] 'Kalman!' is not a plugin id";
    QTest::newRow("fractional distractors")
        << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"distractors": [1.5]}})"
        << "p.json: factors.distractors[0] = 1.5 must be a whole number";
    QTest::newRow("51 stray lights")
        << R"({"name": "x", "design": "grid", "seeds": 1, "factors": {"stray_lights": [0, 51]}})"
        << "p.json: factors.stray_lights[1] = 51 is outside [0, 50]";
    QTest::newRow("bad bin") << R"({"name": "x", "design": "grid", "seeds": 1, "range_bin_m": 0, "factors": {}})"
                             << "p.json: 'range_bin_m' = 0 is outside";
    QTest::newRow("fractional frames") << R"({"name": "x", "design": "grid", "seeds": 1, "frames": 2.5, "factors": {}})"
                                       << "p.json: 'frames' must be a whole number";
    QTest::newRow("keep_frames not bool")
        << R"({"name": "x", "design": "grid", "seeds": 1, "keep_frames": 1, "factors": {}})"
        << "p.json: 'keep_frames' must be true or false";
  }

  void refusals() {
    QFETCH(QString, plan);
    QFETCH(QString, message);
    const QJsonObject json = QJsonDocument::fromJson(plan.toUtf8()).object();
    QVERIFY2(!json.isEmpty(), "the test's plan must be valid JSON");
    auto result = studyPlanFromJson(json, "p.json", "/");
    QVERIFY(!result);
    QVERIFY2(QString::fromStdString(result.error()).startsWith(message), result.error().c_str());
  }

  void missingFileIsNamed() {
    auto plan = loadStudyPlan("/nonexistent/plan.json");
    QVERIFY(!plan);
    QVERIFY2(plan.error().find("/nonexistent/plan.json") != std::string::npos, plan.error().c_str());
  }

  void shards_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("good");
    QTest::newRow("0/1") << "0/1" << true;
    QTest::newRow("19/20") << "19/20" << true;
    QTest::newRow("20/20") << "20/20" << false;
    QTest::newRow("-1/2") << "-1/2" << false;
    QTest::newRow("no slash") << "3" << false;
    QTest::newRow("zero shards") << "0/0" << false;
    QTest::newRow("words") << "a/b" << false;
  }

  void shards() {
    QFETCH(QString, text);
    QFETCH(bool, good);
    auto shard = parseStudyShard(text.toStdString());
    QCOMPARE(static_cast<bool>(shard), good);
    if (!good) QVERIFY(shard.error().find("--shard") != std::string::npos);
  }

  void shardsPartitionTheTrials() {
    auto plan = studyPlanFromJson(parse(kGrid), "g.json", "/plans");
    QVERIFY(plan);
    for (int count : {1, 3, 5, 16, 40}) {
      std::vector<int> owners(plan->trials.size(), 0);
      for (int index = 0; index < count; ++index) {
        auto shard = parseStudyShard(std::to_string(index) + "/" + std::to_string(count));
        QVERIFY(shard);
        for (const StudyTrial& trial : plan->trials) owners[trial.index] += shard->holds(trial.index);
      }
      for (int owned : owners) QCOMPARE(owned, 1);
    }
  }
};

QTEST_GUILESS_MAIN(TestStudyPlan)
#include "tst_study_plan.moc"
