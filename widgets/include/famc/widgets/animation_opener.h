// famc/widgets/animation_opener.h: opening animations for the inspector.
//
// open() reads a mesh/point-cache file or a folder of frames with the AnimationLoader on a worker
// thread (QtConcurrent), reporting progress (0..100) and honouring cancel() or destruction; the
// GUI thread never waits for it except in the destructor, which cancels first. A loaded animation
// (named after the file when it has no name) becomes the InspectionSession's original, its path
// goes to the front of the recent files (persisted with QSettings) and recentMenu() lists them. A
// failed load shows a (non-blocking) message box with the Status message on the dialog parent
// and keeps the previous animation. The File menu's Open File / Open Folder dialogs are here too.
// GUI thread only.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/recent_files.h"

class QMenu;
class QWidget;

namespace famc {
class CancellationToken;
}

namespace famc::widgets {

class InspectionSession;

class AnimationOpener : public QObject {
  Q_OBJECT

 public:
  // `session` and `dialog_parent` (parent of the dialogs, the error boxes and recentMenu()) are
  // not owned and must outlive the opener.
  AnimationOpener(AnimationLoader loader, InspectionSession* session, QWidget* dialog_parent);
  // Cancels a running load and waits for it.
  ~AnimationOpener() override;

  // Starts loading `path` in the background. Returns false, doing nothing, while another load
  // runs. Emits loadStarted now and loadFinished when done.
  bool open(const QString& path);
  // Opens the session's path again; the views keep their camera (the session is told it was
  // reloaded). Returns false without a path or while a load runs.
  bool reload();
  bool isLoading() const;
  void cancel();

  RecentFiles& recentFiles() { return recent_files_; }
  // Open Recent: one action per recent path (a vanished one is dropped with an error box), then
  // Clear List. objectName "recentMenu"; owned by the dialog parent.
  QMenu* recentMenu() const { return recent_menu_; }

 public slots:
  void showOpenFileDialog();
  void showOpenFolderDialog();

 signals:
  void loadStarted(const QString& path);
  void progressChanged(int percent);
  // ok: the animation at `path` is the session's original; otherwise `message` is the Status
  // text shown.
  void loadFinished(bool ok, const QString& path, const QString& message);

 private:
  struct LoadResult;
  bool Start(const QString& path, bool reload);
  void OnLoadFinished();
  void RebuildRecentMenu();
  void RebuildRecentMenuLater();

  AnimationLoader loader_;
  InspectionSession* session_;
  QWidget* dialog_parent_;
  RecentFiles recent_files_;
  QMenu* recent_menu_;
  QString loading_path_;
  bool loading_reload_ = false;
  std::shared_ptr<CancellationToken> cancel_;
  QFutureWatcher<std::shared_ptr<LoadResult>> watcher_;
};

}  // namespace famc::widgets
