#include "famc/widgets/core/inspection_session.h"

#include <algorithm>
#include <string>

namespace famc::widgets {

namespace {

// OK when `decoded` can be shown beside `original` (not null, same vertex count).
Status FitsOriginal(const std::shared_ptr<const Animation>& original, const Animation& decoded) {
  if (original == nullptr) return InvalidArgumentError("no original animation is shown");
  if (decoded.vertex_count != original->vertex_count) {
    return InvalidArgumentError("decoded animation has " + std::to_string(decoded.vertex_count) +
                                " vertices, the original " +
                                std::to_string(original->vertex_count));
  }
  return Status::Ok();
}

}  // namespace

InspectionSession::InspectionSession(QObject* parent) : QObject(parent) {}

Status InspectionSession::setOriginal(std::shared_ptr<const Animation> animation,
                                      const QString& path, bool reloaded) {
  if (animation == nullptr) return InvalidArgumentError("no animation given");
  FAMC_RETURN_IF_ERROR(animation->Validate());
  const bool had_outcome = outcome_ != nullptr;
  const bool decoded_changes = decoded_ != animation;
  const int old_frame = frame_;
  const int old_vertex = selected_vertex_;
  original_ = animation;
  decoded_ = std::move(animation);
  outcome_.reset();
  path_ = path;
  reloaded_ = reloaded;
  frame_ = 0;
  selected_vertex_ = -1;
  const ScalarRange old_range = range_;
  range_ = ComputeRange();
  emit originalChanged();
  if (decoded_changes) emit decodedChanged();
  if (had_outcome) emit outcomeChanged();
  if (frame_ != old_frame) emit frameChanged(frame_);
  if (range_ != old_range) emit heatmapRangeChanged();
  if (selected_vertex_ != old_vertex) emit selectedVertexChanged(selected_vertex_);
  return Status::Ok();
}

Status InspectionSession::setDecoded(std::shared_ptr<const Animation> animation) {
  if (animation == nullptr) return InvalidArgumentError("no decoded animation given");
  FAMC_RETURN_IF_ERROR(FitsOriginal(original_, *animation));
  FAMC_RETURN_IF_ERROR(animation->Validate());
  if (animation == decoded_) return Status::Ok();
  decoded_ = std::move(animation);
  emit decodedChanged();
  return Status::Ok();
}

Status InspectionSession::setOutcome(std::shared_ptr<const EncodeOutcome> outcome) {
  if (outcome == outcome_) return Status::Ok();
  if (outcome != nullptr) {
    if (outcome->decoded == nullptr) {
      return InvalidArgumentError("the encode outcome has no decoded animation");
    }
    FAMC_RETURN_IF_ERROR(FitsOriginal(original_, *outcome->decoded));
  }
  std::shared_ptr<const Animation> decoded = outcome ? outcome->decoded : original_;
  const bool decoded_changes = decoded != decoded_;
  outcome_ = std::move(outcome);
  decoded_ = std::move(decoded);
  const ScalarRange old_range = range_;
  range_ = ComputeRange();
  if (decoded_changes) emit decodedChanged();
  emit outcomeChanged();
  if (range_ != old_range) emit heatmapRangeChanged();
  return Status::Ok();
}

bool InspectionSession::showsOutcome() const {
  return outcome_ != nullptr && decoded_ == outcome_->decoded;
}

void InspectionSession::setFrame(int frame) {
  const int last = original_ ? std::max(0, original_->frame_count - 1) : 0;
  const int clamped = std::clamp(frame, 0, last);
  if (clamped == frame_) return;
  frame_ = clamped;
  const ScalarRange old_range = range_;
  if (RangeFollowsFrame(InspectedSettings())) range_ = ComputeRange();
  emit frameChanged(frame_);
  if (range_ != old_range) emit heatmapRangeChanged();
}

void InspectionSession::setHeatmap(const HeatmapSettings& settings) {
  if (settings == heatmap_) return;
  heatmap_ = settings;
  const ScalarRange old_range = range_;
  range_ = ComputeRange();
  emit heatmapChanged();
  if (range_ != old_range) emit heatmapRangeChanged();
}

std::vector<float> InspectionSession::inspectedValues() const {
  if (outcome_ == nullptr) return {};
  return HeatmapValues(*outcome_, InspectedQuantity(heatmap_), frame_);
}

HeatmapSettings InspectionSession::InspectedSettings() const {
  HeatmapSettings inspected = heatmap_;
  inspected.quantity = InspectedQuantity(heatmap_);
  return inspected;
}

void InspectionSession::setSelectedVertex(int vertex) {
  const bool inside = original_ && vertex >= 0 && vertex < original_->vertex_count;
  const int selected = inside ? vertex : -1;
  if (selected == selected_vertex_) return;
  selected_vertex_ = selected;
  emit selectedVertexChanged(selected_vertex_);
}

ScalarRange InspectionSession::ComputeRange() const {
  if (outcome_ == nullptr) return {};
  return HeatmapRange(*outcome_, InspectedSettings(), frame_);
}

}  // namespace famc::widgets
