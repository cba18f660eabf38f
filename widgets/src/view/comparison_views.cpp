#include "famc/widgets/comparison_views.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSplitter>
#include <QVBoxLayout>
#include <array>

#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/heatmap_presenter.h"
#include "famc/widgets/screenshot_export.h"
#include "famc/widgets/vertex_picker.h"
#include "famc/widgets/viewpoint.h"

namespace famc::widgets {

namespace {

constexpr const char* kViewpointKey = "inspector/viewpoint";

QWidget* TitledPanel(QLabel* title, QWidget* body, QWidget* parent) {
  auto* panel = new QWidget(parent);
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  title->setAlignment(Qt::AlignCenter);
  // Long titles (the decoded side's figures) must not squeeze the other view.
  title->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  layout->addWidget(title);
  layout->addWidget(body, 1);
  return panel;
}

}  // namespace

ComparisonViews::ComparisonViews(QWidget* parent) : QWidget(parent) {
  original_view_ = new AnimationView(this);
  original_view_->setObjectName("originalView");
  decoded_view_ = new AnimationView(this);
  decoded_view_->setObjectName("decodedView");
  std::array<VtkViewWidget*, 2> views = {original_view_, decoded_view_};
  ShareCamera(views);

  original_title_ = new QLabel(tr("Original"), this);
  decoded_title_ = new QLabel(tr("Decoded"), this);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->addWidget(TitledPanel(original_title_, original_view_, splitter_));
  splitter_->addWidget(TitledPanel(decoded_title_, decoded_view_, splitter_));
  splitter_->setChildrenCollapsible(false);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);

  presenter_ = std::make_unique<HeatmapPresenter>(original_view_, decoded_view_);
  picker_ = new VertexPicker(this);
  picker_->attach(original_view_);
  picker_->attach(decoded_view_);
}

ComparisonViews::~ComparisonViews() { presenter_.reset(); }

void ComparisonViews::setSession(InspectionSession* session) {
  session_ = session;
  presenter_->setSession(session);
  connect(session, &InspectionSession::originalChanged, this, &ComparisonViews::OnOriginalChanged);
  connect(session, &InspectionSession::decodedChanged, this, &ComparisonViews::OnDecodedChanged);
  connect(session, &InspectionSession::outcomeChanged, this, &ComparisonViews::UpdateDecodedTitle);
  connect(session, &InspectionSession::frameChanged, this, [this](int frame) {
    original_view_->setFrame(frame);
    decoded_view_->setFrame(frame);
  });
  connect(session, &InspectionSession::selectedVertexChanged, picker_,
          &VertexPicker::setHighlightedVertex);
  connect(picker_, &VertexPicker::vertexPicked, session,
          [session](int vertex, int) { session->setSelectedVertex(vertex); });
}

void ComparisonViews::OnOriginalChanged() {
  (void)original_view_->setAnimation(session_->original());
  (void)decoded_view_->setAnimation(session_->decoded());
  original_view_->setFrame(session_->frame());
  decoded_view_->setFrame(session_->frame());
  if (!session_->originalWasReloaded()) resetCamera();
  UpdateDecodedTitle();
  ApplyViewMode();
}

void ComparisonViews::OnDecodedChanged() {
  if (decoded_view_->animation() == session_->decoded()) return;
  if (!decoded_view_->setAnimation(session_->decoded()).ok()) {
    (void)decoded_view_->setAnimation(session_->original());
  }
  decoded_view_->setFrame(session_->frame());
  UpdateDecodedTitle();
}

void ComparisonViews::UpdateDecodedTitle() {
  const auto& decoded = session_->decoded();
  if (session_->showsOutcome()) {
    const EncodeOutcome& outcome = *session_->outcome();
    decoded_title_->setText(tr("Decoded (%1 bpfv, KG %2)")
                                .arg(outcome.stats.bpfv, 0, 'f', 3)
                                .arg(outcome.measures.kg, 0, 'f', 3));
  } else if (decoded != nullptr && decoded == session_->original()) {
    decoded_title_->setText(tr("Decoded (encoding; showing the original)"));
  } else {
    decoded_title_->setText(tr("Decoded"));
  }
}

void ComparisonViews::resetCamera() {
  std::array<AnimationView*, 2> views = {original_view_, decoded_view_};
  ResetCameraToAnimations(views);
}

void ComparisonViews::setViewMode(ViewMode mode) {
  const bool changed = mode != view_mode_;
  view_mode_ = mode;
  ApplyViewMode();
  if (changed) emit viewModeChanged(mode);
}

void ComparisonViews::flipViews() {
  if (view_mode_ != ViewMode::kFlip) {
    flip_shows_decoded_ = true;
    setViewMode(ViewMode::kFlip);
    return;
  }
  flip_shows_decoded_ = !flip_shows_decoded_;
  ApplyViewMode();
}

void ComparisonViews::ApplyViewMode() {
  const bool show_original = view_mode_ == ViewMode::kSideBySide ||
                             (view_mode_ == ViewMode::kFlip && !flip_shows_decoded_);
  const bool show_decoded = !show_original || view_mode_ == ViewMode::kSideBySide;
  original_view_->parentWidget()->setVisible(show_original);
  decoded_view_->parentWidget()->setVisible(show_decoded);
  original_title_->setText(view_mode_ == ViewMode::kFlip ? tr("A: Original (F shows the decoded)")
                                                         : tr("Original"));
  const bool overlay = view_mode_ == ViewMode::kOverlay;
  (void)decoded_view_->setOverlayAnimation(overlay ? original_view_->animation() : nullptr);
  decoded_view_->requestRender();
  original_view_->requestRender();
}

StatusOr<QImage> ComparisonViews::render(ScreenshotViews views, int scale) {
  if (views != ScreenshotViews::kBoth) {
    return RenderViewAtScale(views == ScreenshotViews::kOriginal ? *original_view_ : *decoded_view_,
                             scale);
  }
  FAMC_ASSIGN_OR_RETURN(const QImage left, RenderViewAtScale(*original_view_, scale));
  FAMC_ASSIGN_OR_RETURN(const QImage right, RenderViewAtScale(*decoded_view_, scale));
  return ComposeSideBySide(left, right, 4 * scale);
}

QByteArray ComparisonViews::saveSplitterState() const { return splitter_->saveState(); }

void ComparisonViews::restoreSplitterState(const QByteArray& state) {
  splitter_->restoreState(state);
}

void ComparisonViews::saveViewpoint() {
  QSettings().setValue(kViewpointKey, ViewpointToJson(CaptureViewpoint(original_view_->camera())));
}

bool ComparisonViews::restoreViewpoint() {
  const QString text = QSettings().value(kViewpointKey).toString();
  if (text.isEmpty()) return false;
  StatusOr<Viewpoint> viewpoint = ViewpointFromJson(text);
  if (!viewpoint.ok()) return false;
  ApplyViewpoint(*viewpoint, original_view_->camera());
  original_view_->requestRender();
  decoded_view_->requestRender();
  return true;
}

}  // namespace famc::widgets
