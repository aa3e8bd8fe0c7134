#include "docksight/ui/session/event_log.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <QFile>
#include <QSaveFile>
#include <QTextStream>

#include "docksight/tracker_state.hpp"

namespace docksight::ui {

namespace {

const char* const kCsvHeader = "wall_time,frame_time_s,sequence,severity,source,text";

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }
bool startsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

QString csvField(const QString& text) {
  if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) && !text.contains(QLatin1Char('\n')) &&
      !text.contains(QLatin1Char('\r')))
    return text;
  QString quoted = text;
  quoted.replace(QLatin1Char('"'), QStringLiteral("\"\""));
  return QLatin1Char('"') + quoted + QLatin1Char('"');
}

// Splits the CSV text into records of fields (RFC 4180: quoted fields may hold commas, quotes
// doubled, and line breaks). False when a quote is left open.
bool parseCsv(const QString& text, std::vector<QStringList>& records) {
  QStringList record;
  QString field;
  bool quoted = false;
  bool field_started = false;
  for (qsizetype i = 0; i < text.size(); ++i) {
    const QChar c = text.at(i);
    if (quoted) {
      if (c == QLatin1Char('"')) {
        if (i + 1 < text.size() && text.at(i + 1) == QLatin1Char('"')) {
          field += QLatin1Char('"');
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
      continue;
    }
    if (c == QLatin1Char('"') && !field_started) {
      quoted = true;
      field_started = true;
    } else if (c == QLatin1Char(',')) {
      record << field;
      field.clear();
      field_started = false;
    } else if (c == QLatin1Char('\n') || c == QLatin1Char('\r')) {
      if (c == QLatin1Char('\r') && i + 1 < text.size() && text.at(i + 1) == QLatin1Char('\n')) ++i;
      record << field;
      records.push_back(record);
      record.clear();
      field.clear();
      field_started = false;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) return false;
  if (field_started || !record.isEmpty()) {
    record << field;
    records.push_back(record);
  }
  return true;
}

}  // namespace

std::string toString(EventSeverity severity) {
  switch (severity) {
    case EventSeverity::Info: return "info";
    case EventSeverity::Warning: return "warning";
    case EventSeverity::Alarm: return "alarm";
  }
  return "info";
}

std::string toString(EventOrigin origin) {
  switch (origin) {
    case EventOrigin::Tracker: return "tracker";
    case EventOrigin::Source: return "source";
    case EventOrigin::Recorder: return "recorder";
    case EventOrigin::Identifier: return "identifier";
    case EventOrigin::Command: return "command";
    case EventOrigin::Pipeline: return "pipeline";
  }
  return "pipeline";
}

std::optional<EventSeverity> eventSeverityFromString(const std::string& text) {
  for (auto severity : {EventSeverity::Info, EventSeverity::Warning, EventSeverity::Alarm})
    if (toString(severity) == text) return severity;
  return std::nullopt;
}

std::optional<EventOrigin> eventOriginFromString(const std::string& text) {
  for (auto origin : {EventOrigin::Tracker, EventOrigin::Source, EventOrigin::Recorder, EventOrigin::Identifier,
                      EventOrigin::Command, EventOrigin::Pipeline})
    if (toString(origin) == text) return origin;
  return std::nullopt;
}

EventClass classifyPipelineEvent(const std::string& text) {
  // The source's health (core/src/source_health.cpp) and the pipeline's missing-frame notes.
  if (startsWith(text, "source '")) {
    if (contains(text, "' disconnected")) return {EventSeverity::Alarm, EventOrigin::Source};
    return {EventSeverity::Info, EventOrigin::Source};
  }
  if (startsWith(text, "no frame")) return {EventSeverity::Warning, EventOrigin::Source};
  // "frame 12 skipped: ..." and "frame 9: output failed: ..." name the frame by number; the
  // tracker's "frame time ..." warnings do not.
  const bool numbered_frame = startsWith(text, "frame ") && text.size() > 6 && std::isdigit(static_cast<unsigned char>(text[6]));
  if (numbered_frame && contains(text, "output failed")) return {EventSeverity::Warning, EventOrigin::Pipeline};
  if (numbered_frame) return {EventSeverity::Warning, EventOrigin::Source};
  if (contains(text, "output failed") || startsWith(text, "tracking without a frame failed"))
    return {EventSeverity::Warning, EventOrigin::Pipeline};
  // The tracker's state transitions: "Tracking -> Lost: reason".
  // (Only between state names: other texts have arrows too, "time went backwards (2 s -> 1 s)".)
  if (const auto arrow = text.find(" -> "); arrow != std::string::npos && arrow > 0) {
    const auto colon = text.find(':', arrow);
    const std::string to = text.substr(arrow + 4, colon == std::string::npos ? std::string::npos : colon - arrow - 4);
    const auto from_state = core::trackerStateFromString(text.substr(0, arrow));
    const auto to_state = core::trackerStateFromString(to);
    if (from_state && to_state)
      return {*to_state == core::TrackerState::Lost ? EventSeverity::Alarm : EventSeverity::Info, EventOrigin::Tracker};
  }
  if (startsWith(text, "track ") && contains(text, " confirmed")) return {EventSeverity::Info, EventOrigin::Tracker};
  if (contains(text, "ambiguous")) return {EventSeverity::Alarm, EventOrigin::Identifier};
  // Everything else the tracker says is a warning (time going backwards, exposure limits,
  // a schedule that could not be applied).
  return {EventSeverity::Warning, EventOrigin::Tracker};
}

EventLog::EventLog(QObject* parent) : QObject(parent) {}

void EventLog::add(EventEntry entry) {
  if (!entry.wall_time.isValid()) entry.wall_time = QDateTime::currentDateTimeUtc();
  entry.wall_time = entry.wall_time.toUTC();
  if (entries_.size() >= kMaximumEntries) entries_.erase(entries_.begin());
  entries_.push_back(entry);
  Q_EMIT entryAdded(entries_.back());
}

void EventLog::add(EventSeverity severity, EventOrigin origin, const std::string& text,
                   std::optional<double> frame_time_s, std::optional<std::uint64_t> sequence) {
  EventEntry entry;
  entry.severity = severity;
  entry.origin = origin;
  entry.text = text;
  entry.frame_time_s = frame_time_s;
  entry.sequence = sequence;
  add(std::move(entry));
}

void EventLog::addResult(const core::FrameResult& result) {
  const double time_s = static_cast<double>(result.timestamp_ns) * 1e-9;
  for (const auto& text : result.events) {
    const EventClass kind = classifyPipelineEvent(text);
    add(kind.severity, kind.origin, text, time_s, result.sequence);
  }
  const auto ambiguous = static_cast<std::size_t>(std::count_if(
      result.identities.begin(), result.identities.end(), [](const core::LedIdentity& id) { return id.ambiguous; }));
  if ((ambiguous > 0) != identification_ambiguous_) {
    identification_ambiguous_ = ambiguous > 0;
    if (identification_ambiguous_)
      add(EventSeverity::Alarm, EventOrigin::Identifier,
          "identification ambiguous: " + std::to_string(ambiguous) + " of " + std::to_string(result.identities.size()) +
              " identities fit another assignment about as well",
          time_s, result.sequence);
    else
      add(EventSeverity::Info, EventOrigin::Identifier, "identification no longer ambiguous", time_s, result.sequence);
  }
}

void EventLog::addSourceFailure(const std::string& reason) {
  // A timeout may pass by itself; a disconnection or a failure needs the operator.
  const bool timeout = contains(reason, "in time") || contains(reason, "timeout") || contains(reason, "timed out");
  add(timeout ? EventSeverity::Warning : EventSeverity::Alarm, EventOrigin::Source, "source: " + reason);
}

void EventLog::addCommandFailure(const std::string& message) {
  add(EventSeverity::Warning, EventOrigin::Command, message);
}

void EventLog::addRecorderOverflow(std::uint64_t dropped_frames) {
  add(EventSeverity::Alarm, EventOrigin::Recorder,
      "recorder overflow: " + std::to_string(dropped_frames) + " frame" + (dropped_frames == 1 ? "" : "s") +
          " not written");
}

void EventLog::clear() {
  entries_.clear();
  identification_ambiguous_ = false;
  Q_EMIT cleared();
}

core::Status EventLog::writeCsv(const std::string& path) const {
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
    return core::Status::error("event log " + path + ": cannot write: " + file.errorString().toStdString());
  QTextStream out(&file);
  out << kCsvHeader << '\n';
  for (const auto& entry : entries_) {
    out << entry.wall_time.toUTC().toString(Qt::ISODateWithMs) << ','
        << (entry.frame_time_s ? QString::number(*entry.frame_time_s, 'f', 6) : QString()) << ','
        << (entry.sequence ? QString::number(*entry.sequence) : QString()) << ','
        << QString::fromStdString(toString(entry.severity)) << ',' << QString::fromStdString(toString(entry.origin))
        << ',' << csvField(QString::fromStdString(entry.text)) << '\n';
  }
  out.flush();
  if (!file.commit())
    return core::Status::error("event log " + path + ": cannot write: " + file.errorString().toStdString());
  return core::Status::ok();
}

core::Result<std::vector<EventEntry>> EventLog::readCsv(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    return core::Status::error("event log " + path + ": cannot read: " + file.errorString().toStdString());
  std::vector<QStringList> records;
  if (!parseCsv(QString::fromUtf8(file.readAll()), records))
    return core::Status::error("event log " + path + ": a quoted field is not closed");
  if (records.empty() || records.front().join(QLatin1Char(',')) != QLatin1String(kCsvHeader))
    return core::Status::error("event log " + path + ": the first line is not '" + kCsvHeader + "'");
  std::vector<EventEntry> entries;
  for (std::size_t row = 1; row < records.size(); ++row) {
    const QStringList& fields = records[row];
    const std::string where = "event log " + path + ": record " + std::to_string(row + 1);
    if (fields.size() != 6) return core::Status::error(where + ": " + std::to_string(fields.size()) + " fields, not 6");
    EventEntry entry;
    entry.wall_time = QDateTime::fromString(fields[0], Qt::ISODateWithMs);
    if (!entry.wall_time.isValid()) return core::Status::error(where + ": wall_time '" + fields[0].toStdString() + "' is not ISO 8601");
    entry.wall_time = entry.wall_time.toUTC();
    bool ok = true;
    if (!fields[1].isEmpty()) {
      entry.frame_time_s = fields[1].toDouble(&ok);
      if (!ok) return core::Status::error(where + ": frame_time_s '" + fields[1].toStdString() + "' is not a number");
    }
    if (!fields[2].isEmpty()) {
      entry.sequence = fields[2].toULongLong(&ok);
      if (!ok) return core::Status::error(where + ": sequence '" + fields[2].toStdString() + "' is not a number");
    }
    const auto severity = eventSeverityFromString(fields[3].toStdString());
    if (!severity) return core::Status::error(where + ": severity '" + fields[3].toStdString() + "' is not info, warning or alarm");
    const auto origin = eventOriginFromString(fields[4].toStdString());
    if (!origin) return core::Status::error(where + ": source '" + fields[4].toStdString() + "' is unknown");
    entry.severity = *severity;
    entry.origin = *origin;
    entry.text = fields[5].toStdString();
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace docksight::ui
