#pragma once
// The image-effect options of `docksight-cli simulate` (--motion-blur, --fixed-pattern-noise,
// --hot-pixels, --edge-psf-growth, --camera-seed) and their parsing into ImageEffects.
#include <QCommandLineParser>

#include "docksight/simulator/simulator.hpp"

namespace docksight::cli {

void addImageEffectsOptions(QCommandLineParser& parser);
// Fills `effects` from the options given; on a value that does not parse or is out of range,
// prints why (naming the option) and returns false.
bool parseImageEffectsOptions(const QCommandLineParser& parser, core::ImageEffects& effects);

}  // namespace docksight::cli
