// InspectorWindow: the menus, their shortcuts and the shortcut cheat sheet.
#include <QAction>
#include <QActionGroup>
#include <QMenuBar>
#include <array>

#include "famc/widgets/animation_opener.h"
#include "famc/widgets/inspector_status_bar.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/shortcut_cheat_sheet.h"
#include "famc/widgets/timeline_widget.h"

namespace famc::widgets {

void InspectorWindow::CreateFileMenu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open_file =
      file->addAction(tr("&Open File..."), opener_, &AnimationOpener::showOpenFileDialog);
  open_file->setShortcut(QKeySequence::Open);
  QAction* open_folder =
      file->addAction(tr("Open &Folder..."), opener_, &AnimationOpener::showOpenFolderDialog);
  open_folder->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  file->addMenu(opener_->recentMenu());
  QAction* reload_action = file->addAction(tr("Re&load"), opener_, &AnimationOpener::reload);
  reload_action->setShortcut(QKeySequence(Qt::Key_F5));
  file->addSeparator();
  file->addAction(tr("&Export Screenshot..."), exporter_,
                  &SessionExport::showExportScreenshotDialog);
  QAction* export_decoded = file->addAction(tr("Export &Decoded Animation..."), exporter_,
                                            &SessionExport::showExportDecodedDialog);
  export_decoded->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  QAction* export_report =
      file->addAction(tr("Export &Report..."), exporter_, &SessionExport::showExportReportDialog);
  export_report->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

void InspectorWindow::CreateViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset Camera"), views_, &ComparisonViews::resetCamera);
  reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  QAction* save = view->addAction(tr("&Save Viewpoint"), this, [this] {
    views_->saveViewpoint();
    status_bar_->notify(tr("Viewpoint saved"));
  });
  save->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  QAction* restore = view->addAction(tr("Res&tore Viewpoint"), this, [this] {
    if (!views_->restoreViewpoint()) status_bar_->notify(tr("No saved viewpoint"));
  });
  restore->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
  view->addSeparator();
  auto* modes = new QActionGroup(this);
  const std::array<QString, 3> names = {tr("Side by Side"), tr("A/B Flip"),
                                        tr("Difference Overlay")};
  const std::array<QKeySequence, 3> keys = {QKeySequence(Qt::Key_1), QKeySequence(Qt::Key_2),
                                            QKeySequence(Qt::Key_3)};
  std::array<QAction*, 3> mode_actions{};
  for (int i = 0; i < 3; ++i) {
    QAction* action = view->addAction(names[i], this,
                                      [this, i] { views_->setViewMode(static_cast<ViewMode>(i)); });
    action->setCheckable(true);
    action->setShortcut(keys[i]);
    action->setShortcutContext(Qt::WindowShortcut);
    modes->addAction(action);
    mode_actions[i] = action;
  }
  mode_actions[static_cast<int>(views_->viewMode())]->setChecked(true);
  connect(views_, &ComparisonViews::viewModeChanged, modes, [mode_actions](ViewMode mode) {
    mode_actions[static_cast<int>(mode)]->setChecked(true);
  });
  QAction* flip =
      view->addAction(tr("&Flip Original / Decoded"), views_, &ComparisonViews::flipViews);
  flip->setShortcut(QKeySequence(Qt::Key_F));
  flip->setShortcutContext(Qt::WindowShortcut);
}

void InspectorWindow::CreatePlaybackMenu() {
  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  struct Step {
    QString text;
    Qt::Key key;
    void (TimelineWidget::*slot)();
    bool separator_before = false;
  };
  const Step steps[] = {
      {tr("Play / Pause"), Qt::Key_Space, &TimelineWidget::togglePlay},
      {tr("Next Frame"), Qt::Key_Right, &TimelineWidget::stepForward},
      {tr("Previous Frame"), Qt::Key_Left, &TimelineWidget::stepBackward},
      {tr("Forward 10 Frames"), Qt::Key_Up, &TimelineWidget::stepForward10, true},
      {tr("Back 10 Frames"), Qt::Key_Down, &TimelineWidget::stepBackward10},
      {tr("First Frame"), Qt::Key_Home, &TimelineWidget::goToFirst},
      {tr("Last Frame"), Qt::Key_End, &TimelineWidget::goToLast},
  };
  for (const Step& step : steps) {
    if (step.separator_before) playback->addSeparator();
    QAction* action = playback->addAction(step.text, timeline_, step.slot);
    action->setShortcut(QKeySequence(step.key));
    AddTransportShortcut(action);
  }
}

void InspectorWindow::AddTransportShortcut(QAction* action) {
  // Active while the focus is in the views or the timeline, so that Space, the arrows and
  // Home/End keep working in the docks' check boxes, spin boxes and sliders.
  action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  centralWidget()->addAction(action);
}

void InspectorWindow::CreateHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* sheet =
      help->addAction(tr("&Keyboard Shortcuts"), this, &InspectorWindow::showShortcutCheatSheet);
  sheet->setShortcuts({QKeySequence(Qt::Key_F1), QKeySequence(Qt::Key_Question)});
  sheet->setShortcutContext(Qt::WindowShortcut);
}

void InspectorWindow::showShortcutCheatSheet() {
  auto* sheet = findChild<ShortcutCheatSheet*>("shortcutCheatSheet");
  if (sheet == nullptr) {
    sheet = new ShortcutCheatSheet(this);
    sheet->setObjectName("shortcutCheatSheet");
  }
  sheet->setGroups(ShortcutCheatSheet::GroupsFromMenuBar(*menuBar()));
  sheet->show();
  sheet->raise();
  sheet->activateWindow();
}

}  // namespace famc::widgets
