// docksight-cli codes --leds N --bits L [--min-on-fraction F] [--max-off-run R] [--json FILE]:
// a flash code set for a flashing vehicle (README "Flash codes"). Exit status 0, 2 for options
// (an impossible request among them), 1 when the JSON file cannot be written.
#include <cmath>
#include <cstdio>

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>

#include "commands.hpp"
#include "docksight/identification/flash_codes.hpp"
#include "docksight/io/json_file.hpp"

namespace docksight::cli {

namespace {

// A whole number option from `min` to `max`, or why not.
core::Result<std::size_t> countOption(const QCommandLineParser& parser, const char* name, std::size_t min,
                                      std::size_t max) {
  bool ok = false;
  const qulonglong value = parser.value(name).toULongLong(&ok);
  if (!ok || value < min || value > max)
    return core::Status::error(std::string("--") + name + " takes a whole number from " + std::to_string(min) +
                               " to " + std::to_string(max) + " (got '" + parser.value(name).toStdString() + "')");
  return static_cast<std::size_t>(value);
}

QJsonObject toJson(const core::CodeSetOptions& options, const core::CodeSet& set) {
  QJsonArray codes;
  for (const auto& code : set.codes) codes.append(QString::fromStdString(code));
  QJsonObject json{{"format", "docksight-flash-codes"},
                   {"leds", static_cast<qint64>(options.leds)},
                   {"bits", static_cast<qint64>(options.bits)},
                   {"min_on_fraction", options.min_on_fraction},
                   {"max_off_run", static_cast<qint64>(options.max_off_run)},
                   {"codes", codes},
                   {"min_distance", static_cast<qint64>(set.min_distance)},
                   {"min_self_distance", static_cast<qint64>(set.min_self_distance)},
                   {"correctable_errors", static_cast<qint64>(set.correctable_errors)},
                   {"frames_to_lock", static_cast<qint64>(set.frames_to_lock)},
                   {"proven_optimal", set.proven_optimal}};
  json.insert("frames_to_lock_with_erasure", set.frames_to_lock_with_erasure
                                                 ? QJsonValue(static_cast<qint64>(*set.frames_to_lock_with_erasure))
                                                 : QJsonValue(QJsonValue::Null));
  return json;
}

void print(const core::CodeSet& set) {
  for (std::size_t i = 0; i < set.codes.size(); ++i) std::printf("%zu %s\n", i, set.codes[i].c_str());
  std::printf("min distance: %zu\n", set.min_distance);
  std::printf("min self-distance: %zu\n", set.min_self_distance);
  std::printf("correctable errors: %zu\n", set.correctable_errors);
  std::printf("frames to lock: %zu\n", set.frames_to_lock);
  if (set.frames_to_lock_with_erasure)
    std::printf("frames to lock with one missed frame: %zu\n", *set.frames_to_lock_with_erasure);
  else
    std::printf("frames to lock with one missed frame: never (within %zu frames)\n", 3 * set.frames_to_lock);
  std::printf("search: %s\n", set.proven_optimal ? "proven best" : "best found within the search budget");
}

}  // namespace

int runCodesCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Design flash codes for the LEDs of a flashing vehicle: one aperiodic code per LED, each LED lit often\n"
      "enough and never dark too long, the codes as unlike as possible under every shift.\n"
      "  docksight-cli codes --leds N --bits L [--min-on-fraction F] [--max-off-run R] [--json FILE]");
  parser.addHelpOption();
  parser.addOption({"leds", "How many LEDs (codes), 2 to 64.", "n"});
  parser.addOption({"bits", "Bits per code, one per frame (2 to 24).", "l"});
  parser.addOption({"min-on-fraction", "Each LED lit in at least this fraction of frames (0 to 1).", "f", "0.5"});
  parser.addOption({"max-off-run", "Each LED dark for at most this many frames in a row.", "r", "2"});
  parser.addOption({"json", "Write the code set and its figures as JSON to this file.", "file"});
  parser.process(arguments);
  if (!parser.positionalArguments().isEmpty()) {
    std::fprintf(stderr, "codes: unexpected argument '%s'\n", qPrintable(parser.positionalArguments().first()));
    return 2;
  }
  if (!parser.isSet("leds") || !parser.isSet("bits")) {
    std::fprintf(stderr, "codes: --leds N and --bits L are required\n");
    return 2;
  }
  core::CodeSetOptions options;
  auto leds = countOption(parser, "leds", 2, core::kMaxFlashCodeLeds);
  auto bits = countOption(parser, "bits", 2, core::kMaxFlashCodeBits);
  auto off_run = countOption(parser, "max-off-run", 0, 1'000'000);
  for (const auto* parsed : {&leds, &bits, &off_run})
    if (!parsed->isOk()) {
      std::fprintf(stderr, "codes: %s\n", parsed->error().c_str());
      return 2;
    }
  options.leds = leds.value();
  options.bits = bits.value();
  options.max_off_run = off_run.value();
  bool ok = false;
  options.min_on_fraction = parser.value("min-on-fraction").toDouble(&ok);
  if (!ok || !std::isfinite(options.min_on_fraction) || options.min_on_fraction < 0.0 ||
      options.min_on_fraction > 1.0) {
    std::fprintf(stderr, "codes: --min-on-fraction takes a number from 0 to 1 (got '%s')\n",
                 qPrintable(parser.value("min-on-fraction")));
    return 2;
  }

  auto set = core::designCodeSet(options);
  if (!set) {
    std::fprintf(stderr, "codes: %s\n", set.error().c_str());
    return 2;
  }
  print(set.value());
  if (parser.isSet("json")) {
    if (core::Status written = core::writeJsonAtomically(parser.value("json").toStdString(), toJson(options, set.value()));
        !written) {
      std::fprintf(stderr, "codes: %s\n", written.message().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace docksight::cli
