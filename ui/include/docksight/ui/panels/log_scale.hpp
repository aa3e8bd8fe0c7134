#pragma once
// A logarithmic slider scale: exposures span 10 us to seconds, five orders of magnitude, so a
// linear slider would be useless at the short end.
namespace docksight::ui {

class LogScale final {
 public:
  // min_value > 0, max_value > min_value, steps >= 1; otherwise the scale falls back to 1..10.
  LogScale(double min_value, double max_value, int steps);

  int toStep(double value) const;        // clamped to 0..steps
  double fromStep(int step) const;       // clamped to min..max
  int steps() const { return steps_; }
  double minValue() const { return min_; }
  double maxValue() const { return max_; }

 private:
  double min_ = 1.0;
  double max_ = 10.0;
  int steps_ = 1000;
};

}  // namespace docksight::ui
