// study_results_equal A B: whether two study directories hold the same results, trial for
// trial. Used by study_slurm.sh to check that a study run as a Slurm job array equals the same
// plan run locally. The same trials must be present in both; each trial's summary.json must be
// equal except its "latency" member (wall-clock timing); the merged error_model.csv must be
// identical byte for byte. Prints every difference found; exit status 0 equal, 1 different,
// 2 unreadable input.
#include <cstdio>
#include <set>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>

namespace {

struct Reading final {
  bool ok = false;
  QByteArray bytes;
  QString error;
};

Reading readAll(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {false, {}, path + ": " + file.errorString()};
  return {true, file.readAll(), {}};
}

std::set<QString> trialIds(const QString& study) {
  std::set<QString> ids;
  const QDir trials(QDir(study).filePath("trials"));
  for (const QString& id : trials.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
    if (QFile::exists(trials.filePath(id + "/summary.json"))) ids.insert(id);
  return ids;
}

// The first member path at which two JSON values differ ("result.range_bins[3].bias_m"), or
// empty when they are equal.
QString firstDifference(const QJsonValue& a, const QJsonValue& b, const QString& path) {
  if (a.type() != b.type()) return path.isEmpty() ? "(top)" : path;
  if (a.isObject()) {
    const QJsonObject oa = a.toObject(), ob = b.toObject();
    QStringList keys = oa.keys();
    for (const QString& key : ob.keys())
      if (!oa.contains(key)) keys << key;
    for (const QString& key : keys) {
      const QString where = path.isEmpty() ? key : path + "." + key;
      if (!oa.contains(key) || !ob.contains(key)) return where;
      if (QString d = firstDifference(oa.value(key), ob.value(key), where); !d.isEmpty()) return d;
    }
    return {};
  }
  if (a.isArray()) {
    const QJsonArray aa = a.toArray(), ab = b.toArray();
    if (aa.size() != ab.size()) return path + " (length)";
    for (qsizetype i = 0; i < aa.size(); ++i)
      if (QString d = firstDifference(aa.at(i), ab.at(i), QString("%1[%2]").arg(path).arg(i)); !d.isEmpty()) return d;
    return {};
  }
  return a == b ? QString() : path;
}

}  // namespace

int main(int argc, char* argv[]) {
  QCoreApplication app(argc, argv);
  const QStringList arguments = QCoreApplication::arguments();
  if (arguments.size() != 3) {
    std::fprintf(stderr, "usage: study_results_equal STUDY_DIR_A STUDY_DIR_B\n");
    return 2;
  }
  const QString a = arguments.at(1), b = arguments.at(2);
  const std::set<QString> ids_a = trialIds(a), ids_b = trialIds(b);
  int differences = 0;
  for (const QString& id : ids_a)
    if (!ids_b.count(id)) {
      std::printf("trial %s: only in %s\n", qPrintable(id), qPrintable(a));
      ++differences;
    }
  for (const QString& id : ids_b)
    if (!ids_a.count(id)) {
      std::printf("trial %s: only in %s\n", qPrintable(id), qPrintable(b));
      ++differences;
    }
  std::size_t compared = 0;
  for (const QString& id : ids_a) {
    if (!ids_b.count(id)) continue;
    const QString relative = "trials/" + id + "/summary.json";
    const Reading ra = readAll(QDir(a).filePath(relative)), rb = readAll(QDir(b).filePath(relative));
    if (!ra.ok || !rb.ok) {
      std::fprintf(stderr, "%s\n", qPrintable(ra.ok ? rb.error : ra.error));
      return 2;
    }
    QJsonParseError error_a{}, error_b{};
    QJsonObject sa = QJsonDocument::fromJson(ra.bytes, &error_a).object();
    QJsonObject sb = QJsonDocument::fromJson(rb.bytes, &error_b).object();
    if (error_a.error != QJsonParseError::NoError || error_b.error != QJsonParseError::NoError) {
      std::fprintf(stderr, "trial %s: a summary.json is not JSON\n", qPrintable(id));
      return 2;
    }
    sa.remove("latency");
    sb.remove("latency");
    if (const QString where = firstDifference(sa, sb, {}); !where.isEmpty()) {
      std::printf("trial %s: summaries differ at %s\n", qPrintable(id), qPrintable(where));
      ++differences;
    }
    ++compared;
  }
  const Reading ma = readAll(QDir(a).filePath("error_model.csv")), mb = readAll(QDir(b).filePath("error_model.csv"));
  if (!ma.ok || !mb.ok) {
    std::fprintf(stderr, "%s (merge the studies first)\n", qPrintable(ma.ok ? mb.error : ma.error));
    return 2;
  }
  if (ma.bytes != mb.bytes) {
    std::printf("error_model.csv differs\n");
    ++differences;
  }
  std::printf("%zu trials in %s, %zu in %s, %zu compared; error_model.csv %s; %s\n", ids_a.size(), qPrintable(a),
              ids_b.size(), qPrintable(b), compared, ma.bytes == mb.bytes ? "identical" : "different",
              differences == 0 ? "equal" : "DIFFERENT");
  return differences == 0 ? 0 : 1;
}
