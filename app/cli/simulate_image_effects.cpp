#include "simulate_image_effects.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace docksight::cli {

namespace {

// "a" or "a,b": `min_count` to `max_count` finite numbers separated by commas.
std::optional<std::vector<double>> numberList(const QString& text, int min_count, int max_count) {
  const QStringList parts = text.split(',');
  if (parts.size() < min_count || parts.size() > max_count) return std::nullopt;
  std::vector<double> values;
  for (const QString& part : parts) {
    bool ok = false;
    const double value = part.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value)) return std::nullopt;
    values.push_back(value);
  }
  return values;
}

bool refuse(const char* option, const QString& value, const char* expected) {
  std::fprintf(stderr, "simulate: --%s needs %s, got '%s'\n", option, expected, qPrintable(value));
  return false;
}

// The options are checked one at a time, so a range error belongs to the option just read.
bool checkRange(const char* option, const core::ImageEffects& effects) {
  if (auto why = effects.validate()) {
    std::fprintf(stderr, "simulate: --%s: %s\n", option, why->c_str());
    return false;
  }
  return true;
}

}  // namespace

void addImageEffectsOptions(QCommandLineParser& parser) {
  parser.addOption({"motion-blur", "Integrate the UUV's motion over each exposure (docking scenarios; barge and static poses are still)."});
  parser.addOption({"fixed-pattern-noise",
                    "Per-pixel gain and offset, the same every frame: PRNU as an RMS fraction, DSNU as RMS electrons.",
                    "prnu,dsnu_e"});
  parser.addOption({"hot-pixels",
                    "Share of hot pixels and their mean dark current in e-/s (default 2000).", "fraction[,e_per_s]"});
  parser.addOption({"edge-psf-growth",
                    "Lens blur widening toward the field edge: sigma x (1 + G (r / r_corner)^2).", "g"});
  parser.addOption({"camera-seed", "Seed of the sensor's fixed patterns (default 1): another seed, another camera.", "n",
                    "1"});
}

bool parseImageEffectsOptions(const QCommandLineParser& parser, core::ImageEffects& effects) {
  effects.motion_blur = parser.isSet("motion-blur");
  bool ok = false;
  effects.camera_seed = parser.value("camera-seed").toULongLong(&ok);
  if (!ok) return refuse("camera-seed", parser.value("camera-seed"), "a non-negative integer");
  if (parser.isSet("fixed-pattern-noise")) {
    const QString text = parser.value("fixed-pattern-noise");
    const auto values = numberList(text, 2, 2);
    if (!values) return refuse("fixed-pattern-noise", text, "PRNU,DSNU_E (two numbers, e.g. 0.01,5)");
    effects.prnu_fraction = (*values)[0];
    effects.dsnu_e = (*values)[1];
    if (!checkRange("fixed-pattern-noise", effects)) return false;
  }
  if (parser.isSet("hot-pixels")) {
    const QString text = parser.value("hot-pixels");
    const auto values = numberList(text, 1, 2);
    if (!values) return refuse("hot-pixels", text, "FRACTION or FRACTION,E_PER_S (e.g. 0.0005,2000)");
    effects.hot_pixel_fraction = (*values)[0];
    if (values->size() > 1) effects.hot_pixel_dark_current_e_per_s = (*values)[1];
    if (!checkRange("hot-pixels", effects)) return false;
  }
  if (parser.isSet("edge-psf-growth")) {
    const QString text = parser.value("edge-psf-growth");
    const auto values = numberList(text, 1, 1);
    if (!values) return refuse("edge-psf-growth", text, "a number");
    effects.edge_psf_growth = (*values)[0];
    if (!checkRange("edge-psf-growth", effects)) return false;
  }
  return true;
}

}  // namespace docksight::cli
