#pragma once
// docksight-cli process --rig DIR: a rig directory (simulate --rig; README "Rig directory")
// processed as one rig. Every camera's sequence runs through its own pipeline (detection,
// tracking, identification and its own single-camera pose, from the same configuration); each
// instant's identified LEDs of all cameras go together to the multi-camera solver (RigFusion),
// giving one results row per instant with the pose in the rig's common frame.
#include <QCommandLineParser>

namespace docksight::cli {

// The options process adds for a rig.
void addRigProcessOptions(QCommandLineParser& parser);
// Runs `process --rig` after parser.process(); `frame_limit` 0: every frame. Returns the exit
// code (2: bad options, 1: bad data or a failed write; the outputs then stay as they were).
int runRigProcess(const QCommandLineParser& parser, long long frame_limit);

}  // namespace docksight::cli
