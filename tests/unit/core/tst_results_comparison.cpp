// compareResults: frames matched by number; what differs is found and measured, what agrees is
// not reported; bad input is refused with the file's name.
#include <QtTest>

#include "docksight/io/results_comparison.hpp"

using namespace docksight::core;

namespace {

const char* const kHeader = "frame,state,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,latency_us\n";

CsvTable table(const std::string& rows) {
  auto parsed = parseCsv(std::string(kHeader) + rows, "test.csv");
  return parsed ? parsed.value() : CsvTable{};
}

const std::string kBase =
    "0,Initializing,nan,nan,nan,nan,nan,nan,10\n"
    "1,Tracking,0.1,0.2,8.0,1.0,2.0,179.5,11\n"
    "2,Tracking,0.1,0.2,7.9,1.0,2.0,179.5,12\n";

}  // namespace

class TestResultsComparison final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void findsWhatDiffers_data() {
    QTest::addColumn<QString>("other");
    QTest::addColumn<double>("tolerance");
    QTest::addColumn<bool>("identical");
    QTest::addColumn<int>("differing_columns");
    QTest::addColumn<int>("state_disagreements");
    QTest::addColumn<int>("only_in_a");
    QTest::addColumn<int>("only_in_b");
    QTest::addColumn<double>("max_position_m");
    QTest::addColumn<double>("max_attitude_deg");
    // latency_us always differs between runs and is left out by default.
    QTest::newRow("same but for latency")
        << "0,Initializing,nan,nan,nan,nan,nan,nan,99\n1,Tracking,0.1,0.2,8.0,1.0,2.0,179.5,98\n"
           "2,Tracking,0.1,0.2,7.9,1.0,2.0,179.5,97\n"
        << 0.0 << true << 0 << 0 << 0 << 0 << 0.0 << 0.0;
    QTest::newRow("a position 3-4-5 cm off, yaw across 180")
        << "0,Initializing,nan,nan,nan,nan,nan,nan,10\n1,Tracking,0.13,0.24,8.0,1.0,2.0,-179.5,11\n"
           "2,Tracking,0.1,0.2,7.9,1.0,2.0,179.5,12\n"
        << 0.0 << false << 3 << 0 << 0 << 0 << 0.05 << 1.0;
    QTest::newRow("within tolerance")
        << "0,Initializing,nan,nan,nan,nan,nan,nan,10\n1,Tracking,0.1001,0.2,8.0,1.0,2.0,179.5,11\n"
           "2,Tracking,0.1,0.2,7.9,1.0,2.0,179.5,12\n"
        << 0.001 << true << 0 << 0 << 0 << 0 << 0.0001 << 0.0;
    QTest::newRow("state and pose lost in B")
        << "0,Initializing,nan,nan,nan,nan,nan,nan,10\n1,Tracking,0.1,0.2,8.0,1.0,2.0,179.5,11\n"
           "2,Lost,nan,nan,nan,nan,nan,nan,12\n"
        << 0.0 << false << 7 << 1 << 0 << 0 << 0.0 << 0.0;
    QTest::newRow("frames only in one")
        << "1,Tracking,0.1,0.2,8.0,1.0,2.0,179.5,11\n2,Tracking,0.1,0.2,7.9,1.0,2.0,179.5,12\n"
           "3,Tracking,0.1,0.2,7.8,1.0,2.0,179.5,12\n"
        << 0.0 << false << 0 << 0 << 1 << 1 << 0.0 << 0.0;
  }
  void findsWhatDiffers() {
    QFETCH(QString, other);
    QFETCH(double, tolerance);
    QFETCH(bool, identical);
    QFETCH(int, differing_columns);
    QFETCH(int, state_disagreements);
    QFETCH(int, only_in_a);
    QFETCH(int, only_in_b);
    QFETCH(double, max_position_m);
    QFETCH(double, max_attitude_deg);
    ComparisonOptions options;
    options.tolerance = tolerance;
    const auto comparison = compareResults(table(kBase), table(other.toStdString()), options, "a.csv", "b.csv");
    QVERIFY2(comparison, comparison.isOk() ? "" : comparison.error().c_str());
    QCOMPARE(comparison->identical(), identical);
    QCOMPARE(static_cast<int>(comparison->differing_columns.size()), differing_columns);
    QCOMPARE(static_cast<int>(comparison->state_disagreements.size()), state_disagreements);
    QCOMPARE(static_cast<int>(comparison->frames_only_in_a.size()), only_in_a);
    QCOMPARE(static_cast<int>(comparison->frames_only_in_b.size()), only_in_b);
    QVERIFY(comparison->pose);
    QVERIFY(std::abs(comparison->pose->max_position_m - max_position_m) < 1e-9);
    QVERIFY(std::abs(comparison->pose->max_attitude_deg - max_attitude_deg) < 1e-9);
  }

  void countsPoseValidityAndMeasuresColumns() {
    const auto comparison = compareResults(table(kBase),
                                           table("0,Initializing,nan,nan,nan,nan,nan,nan,10\n"
                                                 "1,Tracking,0.1,0.2,8.5,1.0,2.0,179.5,11\n"
                                                 "2,Lost,nan,nan,nan,nan,nan,nan,12\n"),
                                           {}, "a.csv", "b.csv");
    QVERIFY(comparison);
    QCOMPARE(comparison->pose->frames_both_valid, std::size_t{1});
    QCOMPARE(comparison->pose->frames_valid_only_in_a, std::size_t{1});
    QCOMPARE(comparison->pose->frames_valid_only_in_b, std::size_t{0});
    QCOMPARE(comparison->state_disagreements.front().frame, std::uint64_t{2});
    QCOMPARE(comparison->state_disagreements.front().state_b, std::string("Lost"));
    const auto z = std::find_if(comparison->differing_columns.begin(), comparison->differing_columns.end(),
                                [](const ColumnDifference& d) { return d.column == "z_m"; });
    QVERIFY(z != comparison->differing_columns.end());
    QCOMPARE(z->rows_differing, std::size_t{2});  // 0.5 m apart, then a number against nan
    QCOMPARE(z->first_frame, std::uint64_t{1});
    QVERIFY(std::abs(*z->max_abs_difference - 0.5) < 1e-12);
  }

  void columnsOnlyInOneAreDifferences() {
    auto wider = parseCsv("frame,state,extra\n0,Tracking,1\n", "b.csv");
    auto narrow = parseCsv("frame,state\n0,Tracking\n", "a.csv");
    QVERIFY(wider && narrow);
    const auto comparison = compareResults(narrow.value(), wider.value(), {}, "a.csv", "b.csv");
    QVERIFY(comparison);
    QVERIFY(!comparison->identical());
    QCOMPARE(comparison->columns_only_in_b, std::vector<std::string>{"extra"});
    QVERIFY(!comparison->pose);  // no pose columns to compare
  }

  void refusesWhatIsNotAResultsFile_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("reason");
    QTest::newRow("no frame column") << "state,x_m\nTracking,1\n" << "b.csv: no 'frame' column";
    QTest::newRow("a frame twice") << "frame,state\n1,Tracking\n1,Lost\n" << "b.csv: frame 1 has two rows";
    QTest::newRow("a frame that is no number") << "frame,state\nfirst,Tracking\n" << "b.csv: row 1";
  }
  void refusesWhatIsNotAResultsFile() {
    QFETCH(QString, text);
    QFETCH(QString, reason);
    auto other = parseCsv(text.toStdString(), "b.csv");
    QVERIFY(other);
    const auto comparison = compareResults(table(kBase), other.value(), {}, "a.csv", "b.csv");
    QVERIFY(!comparison);
    QVERIFY2(QString::fromStdString(comparison.error()).contains(reason), comparison.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TestResultsComparison)
#include "tst_results_comparison.moc"
