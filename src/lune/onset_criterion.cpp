#include "lune/onset_criterion.hpp"

namespace regolith::lune {

std::optional<std::size_t> OnsetCriterion::observe(const std::vector<double>& now) {
  history_.push_back(now);
  while (history_.size() > s_.rising_intervals + 1) history_.pop_front();
  if (history_.size() < s_.rising_intervals + 1) return std::nullopt;
  std::optional<std::size_t> failed;
  for (std::size_t b = 0; b < now.size(); ++b) {
    if (now[b] < s_.displacement * d_) continue;
    bool rising = true;
    for (std::size_t k = 1; k < history_.size() && rising; ++k) {
      const double before = history_[k - 1][b], after = history_[k][b];
      rising = before >= 0.0 && after > before;
    }
    if (!rising || now[b] - history_.front()[b] < s_.rise * d_) continue;
    if (!failed || now[b] > now[*failed]) failed = b;
  }
  if (failed) rising_ = s_.rising_intervals;
  return failed;
}

nlohmann::json OnsetCriterion::save() const { return {{"history", history_}}; }

void OnsetCriterion::load(const nlohmann::json& state) {
  history_.clear();
  for (const auto& profile : state.at("history")) history_.push_back(profile.get<std::vector<double>>());
}

}  // namespace regolith::lune
