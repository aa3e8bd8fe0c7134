#pragma once
// The console's event log: every transition, warning and alarm of a session with the wall
// time it was seen, the frame time and sequence it belongs to, a severity and where it came
// from. UI-free (QtCore only) so the recorder can save it beside a recording (events.csv) and
// tests can read it without widgets. The Event log dock shows it; the alarm cues are decided
// elsewhere (AlarmConditions).
//
// events.csv: a header line, then one line per entry, oldest first (RFC 4180 quoting):
//   wall_time,frame_time_s,sequence,severity,source,text
//   2026-12-17T05:30:01.250Z,12.480000,312,alarm,tracker,"Tracking -> Lost: ..."
// wall_time is UTC ISO 8601 with milliseconds; frame_time_s and sequence are empty when the
// entry belongs to no frame; severity is info, warning or alarm; source is tracker, source,
// recorder, identifier, command or pipeline.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>
#include <QObject>

#include "docksight/frame_result.hpp"
#include "docksight/status.hpp"

namespace docksight::ui {

enum class EventSeverity { Info = 1, Warning, Alarm };
enum class EventOrigin { Tracker = 1, Source, Recorder, Identifier, Command, Pipeline };

std::string toString(EventSeverity severity);
std::string toString(EventOrigin origin);
std::optional<EventSeverity> eventSeverityFromString(const std::string& text);
std::optional<EventOrigin> eventOriginFromString(const std::string& text);

struct EventEntry final {
  QDateTime wall_time;                       // UTC, when the console saw it
  std::optional<double> frame_time_s;        // the frame's timestamp, if it belongs to one
  std::optional<std::uint64_t> sequence;     // the frame's sequence number, if any
  EventSeverity severity = EventSeverity::Info;
  EventOrigin origin = EventOrigin::Tracker;
  std::string text;

  bool operator==(const EventEntry&) const = default;
};

// How severe a pipeline event text (FrameResult::events) is and which part of the pipeline
// said it, from the wording the tracker, the pipeline and the source health use.
struct EventClass final {
  EventSeverity severity = EventSeverity::Info;
  EventOrigin origin = EventOrigin::Tracker;
};
EventClass classifyPipelineEvent(const std::string& text);

class EventLog final : public QObject {
  Q_OBJECT

 public:
  explicit EventLog(QObject* parent = nullptr);

  // The generic entry point; wall time now when `entry.wall_time` is invalid.
  void add(EventEntry entry);
  void add(EventSeverity severity, EventOrigin origin, const std::string& text,
           std::optional<double> frame_time_s = std::nullopt, std::optional<std::uint64_t> sequence = std::nullopt);
  // A result's events, each classified, and an entry when identification becomes (or stops
  // being) ambiguous.
  void addResult(const core::FrameResult& result);
  // The runner's sourceFailed / commandFailed.
  void addSourceFailure(const std::string& reason);
  void addCommandFailure(const std::string& message);
  // The recorder's queue overflowed: `dropped_frames` frames were not written.
  void addRecorderOverflow(std::uint64_t dropped_frames);
  void clear();

  // Oldest first. At most kMaximumEntries are kept (the oldest go first).
  const std::vector<EventEntry>& entries() const { return entries_; }
  static constexpr std::size_t kMaximumEntries = 100000;

  // events.csv (see above).
  core::Status writeCsv(const std::string& path) const;
  static core::Result<std::vector<EventEntry>> readCsv(const std::string& path);

 Q_SIGNALS:
  void entryAdded(const docksight::ui::EventEntry& entry);
  void cleared();

 private:
  std::vector<EventEntry> entries_;
  bool identification_ambiguous_ = false;
};

}  // namespace docksight::ui
