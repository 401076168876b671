#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

// When a latitude band has started to fail: sustained motion, not a single fast profile. A spin
// raise makes the whole bed answer elastically (fast, but by microns, and it fades); noise
// jitters; a failing band creeps on and on. A band (a 3-deg latitude bin) has failed once the
// mean displacement of its free grains from their start has passed `displacement` mean
// diameters and has grown in each of the last `rising_intervals` profile intervals, by
// `rise` mean diameters in all over them. The rise (25 um for 2.5 cm grains) stands above a
// settled bed's jitter (microns) and below the slowest creep the paper reports over three 5 s
// profiles (1e-6 m/s: 15 um... 1e-5 m/s: 150 um), so the creep is caught within a few profiles
// of passing the mark.

namespace regolith::lune {

struct OnsetSettings {
  double displacement = 0.1;          ///< [mean diameters] how far a band's grains have gone
  std::size_t rising_intervals = 3;   ///< profile intervals in a row in which it kept growing
  double rise = 0.001;                ///< [mean diameters] its growth over those intervals
};

class OnsetCriterion {
 public:
  OnsetCriterion(double mean_diameter, OnsetSettings settings)
      : d_(mean_diameter), s_(settings) {}

  /// One speed profile's per-bin mean displacement from the start [m] (negative: a bin without
  /// free grains). Returns the failed bin (the one that has moved farthest among those that meet
  /// the criterion), or nothing.
  std::optional<std::size_t> observe(const std::vector<double>& mean_displacement);

  /// Since how many profiles the returned bin has kept rising (>= rising_intervals).
  std::size_t rising_profiles() const { return rising_; }

  nlohmann::json save() const;
  void load(const nlohmann::json& state);

 private:
  double d_;
  OnsetSettings s_;
  std::deque<std::vector<double>> history_;  // the last rising_intervals + 1 profiles
  std::size_t rising_ = 0;
};

}  // namespace regolith::lune
