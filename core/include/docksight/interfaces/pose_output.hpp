#pragma once
// Sends each frame's result out of the process (to the dock's controller, a logger). The
// pipeline calls publish() on its own thread for every frame, so an output must never wait:
// a receiver that is slow or absent costs a dropped message, counted, and nothing else.
#include <cstdint>
#include <memory>

#include <QtPlugin>

#include "docksight/frame_result.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// What an output has done since open(), for the operator and the tests.
struct OutputCounters final {
  std::uint64_t sent = 0;     // handed to the transport
  std::uint64_t dropped = 0;  // not sent because the receiver was absent or slow (never an error)
  std::uint64_t failed = 0;   // not sent for another reason (the transport refused the message)
  std::uint64_t skipped = 0;  // not sent by the output's own choice (e.g. every n-th frame only)
};

class PoseOutput {
 public:
  virtual ~PoseOutput() = default;
  // Checks and takes the parameters; a value that cannot work (an unknown host, a bad port) is
  // an error naming the parameter. Called before open() and, live, between frames (an open output then sends with the new values).
  virtual Status configure(const ParameterSet& parameters) = 0;
  // Acquires what sending needs (a socket). An output that is not open publishes nothing.
  virtual Status open() = 0;
  // One frame's result, every frame (also those without a pose). Must return at once: it never
  // waits for a receiver, and a message it could not send is counted, not reported as an error.
  virtual void publish(const FrameResult& result) = 0;
  virtual void close() = 0;
  virtual OutputCounters counters() const = 0;
};

class PoseOutputFactory {
 public:
  virtual ~PoseOutputFactory() = default;
  virtual std::unique_ptr<PoseOutput> createOutput(const PluginContext& context) = 0;
};

}  // namespace docksight::core

#define DOCKSIGHT_POSE_OUTPUT_IID "org.docksight.PoseOutput/1"
Q_DECLARE_INTERFACE(docksight::core::PoseOutputFactory, DOCKSIGHT_POSE_OUTPUT_IID)
