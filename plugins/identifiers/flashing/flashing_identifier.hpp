#pragma once
// The "flashing" identifier: the flash-code decoder (flash_decoder.hpp) with its options bound
// to the schema of metadata.json. It sees every frame's followed tracks, so a blob's history
// includes its off and dim frames, and names a candidate once its track's window shows one
// LED's code unambiguously. Two tracks showing the same code: the closer fit keeps it, a tie
// names neither. The model's every LED needs a flash code of one common length.
#include <string>
#include <vector>

#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/parameter_binding.hpp"
#include "flash_decoder.hpp"

namespace docksight::plugins::flashing {

const core::ParameterBinder<FlashDecoderSettings>& flashingParameterBinder();

class FlashingIdentifier final : public core::LedIdentifier {
 public:
  FlashingIdentifier();

  core::Status setParameters(const core::ParameterSet& parameters) override;
  core::Result<std::vector<core::LedIdentity>> identify(const core::IdentifierInput& input) override;
  void reset() override { decoder_.reset(); }

  const FlashDecoder& decoder() const { return decoder_; }

 private:
  core::Status configureFor(const core::UuvModel& uuv);

  FlashDecoderSettings settings_;
  FlashDecoder decoder_;
  std::vector<std::string> codes_;  // the model's, as configured
};

}  // namespace docksight::plugins::flashing
