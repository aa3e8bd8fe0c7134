#include "docksight/study/study_plan.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>

#include "docksight/io/json_file.hpp"

namespace docksight::core {

namespace {

enum class FactorType { Number, Integer, Text };

struct FactorSpec {
  const char* name;
  FactorType type;
  double min = 0.0;  // numbers and integers
  double max = 0.0;
  const char* meaning;  // for messages: what a value is
};

// Limits are the simulator's own parameter limits (its metadata.json), so that a plan the
// checks accept never fails in a trial for a value out of range.
const FactorSpec kFactorSpecs[] = {
    {"scenario", FactorType::Text, 0, 0, "docking or docking-5ma"},
    {"start_range_m", FactorType::Number, 2.5, 200.0, "metres"},
    {"approach_speed_mps", FactorType::Number, 0.01, 10.0, "m/s"},
    {"turbidity", FactorType::Number, 0.0, 10.0, "beam attenuation per metre"},
    {"depth_m", FactorType::Number, 0.0, 1000.0, "metres"},
    {"led_current_ma", FactorType::Number, 0.0, 1000.0, "mA"},
    {"error_budget", FactorType::Text, 0, 0, "none, report-2018, careful or a budget file"},
    {"distractors", FactorType::Integer, 0.0, 200.0, "drifting fish"},
    {"stray_lights", FactorType::Integer, 0.0, 50.0, "stray lamps and their reflections"},
    {"identifier", FactorType::Text, 0, 0, "an identifier plugin id"},
    {"filter", FactorType::Text, 0, 0, "a filter plugin id or none"},
};

const FactorSpec* specOf(const QString& name) {
  for (const FactorSpec& spec : kFactorSpecs)
    if (name == QLatin1String(spec.name)) return &spec;
  return nullptr;
}

std::string numberText(double value) { return QString::number(value, 'g', 12).toStdString(); }

bool isPluginId(const QString& text) {
  if (text.isEmpty()) return false;
  for (const QChar c : text)
    if (!(c.isLower() || c.isDigit() || c == QLatin1Char('-') || c == QLatin1Char('_'))) return false;
  return true;
}

// A budget names a shipped one unless it looks like a path (loadErrorBudget's rule).
bool isBudgetFile(const QString& text) { return text.contains(QLatin1Char('/')) || text.endsWith(".json"); }

// One listed value of a factor, checked; budget files come back absolute.
Result<QJsonValue> checkedValue(const FactorSpec& spec, const QJsonValue& value, const std::string& where,
                                const std::string& directory) {
  if (spec.type == FactorType::Text) {
    if (!value.isString()) return Status::error(where + " must be a string (" + spec.meaning + ")");
    const QString text = value.toString();
    const std::string name = spec.name;
    if (name == "scenario" && text != "docking" && text != "docking-5ma")
      return Status::error(where + " '" + text.toStdString() +
                           "' is not a scenario a study runs (docking or docking-5ma: an approach from a start range)");
    if ((name == "identifier" || name == "filter") && !isPluginId(text))
      return Status::error(where + " '" + text.toStdString() + "' is not a plugin id (lower-case letters, digits, '-', '_')");
    if (name == "error_budget") {
      if (text.isEmpty()) return Status::error(where + " is empty (" + spec.meaning + ")");
      if (isBudgetFile(text)) {
        std::filesystem::path path(text.toStdString());
        if (path.is_relative()) path = std::filesystem::path(directory) / path;
        return QJsonValue(QString::fromStdString(path.lexically_normal().string()));
      }
    }
    return value;
  }
  if (!value.isDouble() || !std::isfinite(value.toDouble()))
    return Status::error(where + " must be a number (" + spec.meaning + ")");
  const double number = value.toDouble();
  if (number < spec.min || number > spec.max)
    return Status::error(where + " = " + numberText(number) + " is outside [" + numberText(spec.min) + ", " +
                         numberText(spec.max) + "] " + spec.meaning);
  if (spec.type == FactorType::Integer) {
    if (std::floor(number) != number) return Status::error(where + " = " + numberText(number) + " must be a whole number");
    return QJsonValue(static_cast<qint64>(number));
  }
  return value;
}

// What a factor may take: listed values, or (random plans) a range.
struct FactorLevels {
  const FactorSpec* spec = nullptr;
  std::vector<QJsonValue> values;
  std::optional<std::pair<double, double>> range;
};

Result<FactorLevels> levelsOf(const FactorSpec& spec, const QJsonValue& json, bool random, const std::string& context,
                              const std::string& directory) {
  const std::string where = context + ": factors." + spec.name;
  FactorLevels levels;
  levels.spec = &spec;
  if (json.isObject()) {
    if (!random) return Status::error(where + ": a grid takes a list of values, not a range");
    if (spec.type == FactorType::Text) return Status::error(where + ": a text factor takes a list, not a range");
    JsonFields fields(json.toObject(), where);
    if (auto s = fields.rejectUnknownKeys({"min", "max"}); !s) return s;
    auto low = fields.requiredNumber("min", spec.min, spec.max);
    if (!low) return low.status();
    auto high = fields.requiredNumber("max", spec.min, spec.max);
    if (!high) return high.status();
    if (!(high.value() > low.value())) return Status::error(where + ": 'max' must be greater than 'min'");
    if (spec.type == FactorType::Integer &&
        (std::floor(low.value()) != low.value() || std::floor(high.value()) != high.value()))
      return Status::error(where + ": 'min' and 'max' must be whole numbers");
    levels.range = std::pair{low.value(), high.value()};
    return levels;
  }
  if (!json.isArray()) return Status::error(where + " must be a list of values" + (random ? " or {\"min\", \"max\"}" : ""));
  const QJsonArray array = json.toArray();
  if (array.isEmpty()) return Status::error(where + " is an empty list");
  std::set<std::string> seen;
  for (qsizetype i = 0; i < array.size(); ++i) {
    auto value = checkedValue(spec, array.at(i), where + "[" + std::to_string(i) + "]", directory);
    if (!value) return value.status();
    const std::string key = QJsonDocument(QJsonArray{value.value()}).toJson(QJsonDocument::Compact).toStdString();
    if (!seen.insert(key).second) return Status::error(where + " lists " + key + " twice");
    levels.values.push_back(value.value());
  }
  return levels;
}

Result<std::vector<std::int64_t>> seedsOf(const QJsonValue& json, const std::string& context) {
  const std::string where = context + ": seeds";
  std::vector<std::int64_t> seeds;
  constexpr double kMaxSeed = 2147483647.0;  // the simulator's seed parameter's limit
  if (json.isUndefined()) return Status::error(where + " is missing (a list of seeds, or how many: 1, 2, ...)");
  if (json.isDouble()) {
    const double count = json.toDouble();
    if (!(count >= 1 && count <= 100000 && std::floor(count) == count))
      return Status::error(where + " = " + numberText(count) + " must be a whole number of seeds from 1 to 100000");
    for (std::int64_t s = 1; s <= static_cast<std::int64_t>(count); ++s) seeds.push_back(s);
    return seeds;
  }
  if (!json.isArray() || json.toArray().isEmpty())
    return Status::error(where + " must be a non-empty list of seeds or a count");
  std::set<std::int64_t> seen;
  for (const QJsonValue& v : json.toArray()) {
    const double seed = v.toDouble(-1.0);
    if (!v.isDouble() || !(seed >= 0 && seed <= kMaxSeed && std::floor(seed) == seed))
      return Status::error(where + ": every seed must be a whole number from 0 to 2147483647");
    if (!seen.insert(static_cast<std::int64_t>(seed)).second)
      return Status::error(where + " lists " + numberText(seed) + " twice");
    seeds.push_back(static_cast<std::int64_t>(seed));
  }
  return seeds;
}

std::string shortHash(const QByteArray& bytes, int hex_digits) {
  return QCryptographicHash::hash(bytes, QCryptographicHash::Sha1).toHex().left(hex_digits).toStdString();
}

// SplitMix64: a fixed, portable generator (std distributions differ between libraries), so a
// random plan draws the same trials on every host.
class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // [0, 1)
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

QJsonValue drawn(const FactorLevels& levels, PortableRandom& random) {
  const double u = random.uniform();
  if (!levels.range) {
    const auto n = levels.values.size();
    return levels.values[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
  }
  const auto [low, high] = *levels.range;
  if (levels.spec->type == FactorType::Integer)
    return QJsonValue(static_cast<qint64>(std::min(high, low + std::floor(u * (high - low + 1.0)))));
  // Micro-units: readable settings, and values that print and read back exactly.
  return QJsonValue(std::round((low + u * (high - low)) * 1e6) / 1e6);
}

}  // namespace

QJsonObject StudyTrial::condition() const {
  QJsonObject condition = settings;
  condition.remove(QLatin1String(kStudyRangeFactor));
  return condition;
}

QJsonObject StudyTrial::toJson() const {
  return QJsonObject{{"index", index}, {"id", QString::fromStdString(id)}, {"seed", static_cast<qint64>(seed)},
                     {"settings", settings}};
}

const StudyTrial* StudyPlan::findTrial(const std::string& id_or_index) const {
  for (const StudyTrial& trial : trials)
    if (trial.id == id_or_index || std::to_string(trial.index) == id_or_index) return &trial;
  return nullptr;
}

Result<StudyPlan> studyPlanFromJson(const QJsonObject& json, const std::string& context, const std::string& directory) {
  JsonFields fields(json, context);
  if (auto s = fields.rejectUnknownKeys({"name", "description", "design", "samples", "sample_seed", "seeds", "frames",
                                         "range_bin_m", "keep_frames", "factors"});
      !s)
    return s;
  StudyPlan plan;
  plan.source_path = context;
  auto name = fields.requiredString("name");
  if (!name) return name.status();
  if (name->empty()) return fields.fieldError("name", "is empty");
  plan.name = name.value();
  auto description = fields.optionalString("description", "");
  if (!description) return description.status();
  plan.description = description.value();
  auto design = fields.requiredString("design");
  if (!design) return design.status();
  if (design.value() != "grid" && design.value() != "random") return fields.fieldError("design", "must be grid or random");
  const bool random = design.value() == "random";
  int samples = 0;
  std::uint64_t sample_seed = 0;
  if (random) {
    auto count = fields.requiredInt("samples", 1, 1000000);
    if (!count) return count.status();
    samples = count.value();
    auto seed = fields.requiredInt("sample_seed", 0, 2147483647);
    if (!seed) return seed.status();
    sample_seed = static_cast<std::uint64_t>(seed.value());
  } else {
    for (const char* key : {"samples", "sample_seed"})
      if (fields.has(key)) return fields.fieldError(key, "belongs to a random plan, not a grid");
  }
  auto frames = fields.optionalNumber("frames", 0, 0, 10000000);
  if (!frames) return frames.status();
  if (std::floor(frames.value()) != frames.value()) return fields.fieldError("frames", "must be a whole number");
  plan.frame_limit = static_cast<int>(frames.value());
  auto bin = fields.optionalNumber("range_bin_m", 2.0, 0.1, 100.0);
  if (!bin) return bin.status();
  plan.range_bin_m = bin.value();
  if (fields.has("keep_frames") && !fields.value("keep_frames").isBool())
    return fields.fieldError("keep_frames", "must be true or false");
  plan.keep_frames = fields.value("keep_frames").toBool(false);
  auto seeds = seedsOf(fields.value("seeds"), context);
  if (!seeds) return seeds.status();

  const QJsonValue factors_json = fields.value("factors");
  if (!factors_json.isObject()) return fields.fieldError("factors", "must be an object of factor: values");
  const QJsonObject factors = factors_json.toObject();
  for (auto it = factors.begin(); it != factors.end(); ++it)
    if (!specOf(it.key())) {
      std::string known;
      for (const FactorSpec& spec : kFactorSpecs) known += (known.empty() ? "" : ", ") + std::string(spec.name);
      return Status::error(context + ": factors: unknown factor '" + it.key().toStdString() + "' (known: " + known + ")");
    }
  std::vector<FactorLevels> levels;
  for (const FactorSpec& spec : kFactorSpecs) {
    if (!factors.contains(QLatin1String(spec.name))) continue;
    auto factor = levelsOf(spec, factors.value(QLatin1String(spec.name)), random, context, directory);
    if (!factor) return factor.status();
    levels.push_back(std::move(factor).value());
    plan.factors.push_back(spec.name);
    if (std::string(spec.name) != kStudyRangeFactor) plan.condition_factors.push_back(spec.name);
  }

  // The combinations, first factor slowest; then each once per seed.
  std::vector<QJsonObject> combinations;
  if (random) {
    PortableRandom generator(sample_seed);
    for (int s = 0; s < samples; ++s) {
      QJsonObject settings;
      for (const FactorLevels& factor : levels) settings.insert(QLatin1String(factor.spec->name), drawn(factor, generator));
      combinations.push_back(settings);
    }
  } else {
    double count = 1.0;
    for (const FactorLevels& factor : levels) count *= static_cast<double>(factor.values.size());
    if (count * static_cast<double>(seeds->size()) > 1e6)
      return Status::error(context + ": the grid has more than a million trials");
    std::vector<std::size_t> at(levels.size(), 0);
    for (bool more = true; more;) {
      QJsonObject settings;
      for (std::size_t f = 0; f < levels.size(); ++f) settings.insert(QLatin1String(levels[f].spec->name), levels[f].values[at[f]]);
      combinations.push_back(settings);
      more = false;
      for (std::size_t f = levels.size(); f-- > 0;) {
        if (++at[f] < levels[f].values.size()) {
          more = true;
          break;
        }
        at[f] = 0;
      }
    }
  }
  if (combinations.size() * seeds->size() > 1000000) return Status::error(context + ": the plan has more than a million trials");
  for (const QJsonObject& settings : combinations) {
    for (const std::int64_t seed : seeds.value()) {
      StudyTrial trial;
      trial.index = static_cast<int>(plan.trials.size());
      trial.seed = seed;
      trial.settings = settings;
      const QJsonObject identity{{"seed", static_cast<qint64>(seed)}, {"settings", settings}};
      char prefix[16];
      std::snprintf(prefix, sizeof prefix, "t%04d-", trial.index);
      trial.id = prefix + shortHash(QJsonDocument(identity).toJson(QJsonDocument::Compact), 8);
      plan.trials.push_back(std::move(trial));
    }
  }

  // What DIR/plan.json keeps: the plan with budget files made absolute, so that the copy
  // describes the same trials wherever it is read from.
  plan.normalized = json;
  if (factors.contains("error_budget") && factors.value("error_budget").isArray()) {
    QJsonObject normalized_factors = factors;
    QJsonArray budgets;
    for (const FactorLevels& factor : levels)
      if (std::string(factor.spec->name) == "error_budget")
        for (const QJsonValue& v : factor.values) budgets.append(v);
    normalized_factors.insert("error_budget", budgets);
    plan.normalized.insert("factors", normalized_factors);
  }
  plan.hash = shortHash(QJsonDocument(plan.normalized).toJson(QJsonDocument::Compact), 16);
  return plan;
}

Result<StudyPlan> loadStudyPlan(const std::string& path) {
  auto json = readJsonObject(path);
  if (!json) return json.status();
  const std::filesystem::path file(path);
  std::error_code error;
  std::filesystem::path directory = std::filesystem::absolute(file, error).parent_path();
  auto plan = studyPlanFromJson(json.value(), path, directory.string());
  if (!plan) return plan.status();
  return plan;
}

Result<StudyShard> parseStudyShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = Status::error("--shard '" + text + "' must read I/N with 0 <= I < N (e.g. 3/20)");
  if (slash == std::string::npos) return bad;
  bool ok_index = false, ok_count = false;
  const int index = QString::fromStdString(text.substr(0, slash)).toInt(&ok_index);
  const int count = QString::fromStdString(text.substr(slash + 1)).toInt(&ok_count);
  if (!ok_index || !ok_count || count < 1 || index < 0 || index >= count) return bad;
  return StudyShard{index, count};
}

}  // namespace docksight::core
