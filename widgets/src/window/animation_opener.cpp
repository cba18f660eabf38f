#include "famc/widgets/animation_opener.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>

#include "famc/progress.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/core/inspection_session.h"
#include "window/error_box.h"

namespace famc::widgets {

struct AnimationOpener::LoadResult {
  StatusOr<Animation> animation = InternalError("not loaded");
};

AnimationOpener::AnimationOpener(AnimationLoader loader, InspectionSession* session,
                                 QWidget* dialog_parent)
    : QObject(dialog_parent),
      loader_(std::move(loader)),
      session_(session),
      dialog_parent_(dialog_parent),
      recent_menu_(new QMenu(tr("Open &Recent"), dialog_parent)) {
  recent_menu_->setObjectName("recentMenu");
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<LoadResult>>::finished, this,
          &AnimationOpener::OnLoadFinished);
  RebuildRecentMenu();
}

AnimationOpener::~AnimationOpener() {
  cancel();
  watcher_.waitForFinished();
}

bool AnimationOpener::isLoading() const { return watcher_.isRunning(); }

void AnimationOpener::cancel() {
  if (cancel_) cancel_->Cancel();
}

bool AnimationOpener::open(const QString& path) { return Start(path, /*reload=*/false); }

bool AnimationOpener::reload() {
  if (session_->path().isEmpty()) return false;
  return Start(session_->path(), /*reload=*/true);
}

bool AnimationOpener::Start(const QString& path, bool reload) {
  if (isLoading()) return false;
  loading_path_ = path;
  loading_reload_ = reload;
  cancel_ = std::make_shared<CancellationToken>();
  ProgressContext progress;
  progress.cancel = cancel_;
  QPointer<AnimationOpener> self = this;
  // Called on the worker thread: hop to the GUI thread (the destructor waits for the load).
  progress.progress = [self](double fraction, std::string_view) {
    QMetaObject::invokeMethod(
        self.data(),
        [self, fraction] {
          if (self) emit self->progressChanged(static_cast<int>(fraction * 100));
        },
        Qt::QueuedConnection);
  };
  emit loadStarted(path);

  const std::filesystem::path file = path.toStdString();
  AnimationLoader loader = loader_;
  watcher_.setFuture(QtConcurrent::run([loader, file, progress]() {
    auto result = std::make_shared<LoadResult>();
    try {
      if (!loader) {
        result->animation = InternalError("the inspector has no animation loader");
      } else {
        result->animation = loader(file, progress);
      }
    } catch (const std::exception& e) {
      result->animation = InternalError(std::string("loading failed: ") + e.what());
    } catch (...) {
      result->animation = InternalError("loading failed with an unknown exception");
    }
    return result;
  }));
  return true;
}

void AnimationOpener::OnLoadFinished() {
  const QString path = loading_path_;
  std::shared_ptr<LoadResult> result = watcher_.result();
  Status status = result->animation.status();
  if (status.ok()) {
    Animation animation = std::move(result->animation).value();
    if (animation.name.empty()) animation.name = QFileInfo(path).fileName().toStdString();
    status = session_->setOriginal(std::make_shared<const Animation>(std::move(animation)), path,
                                   loading_reload_);
  }
  if (!status.ok()) {
    const QString message = QString::fromStdString(status.ToString());
    ShowErrorBox(dialog_parent_, tr("Cannot open %1").arg(path), message);
    emit loadFinished(false, path, message);
    return;
  }
  recent_files_.add(path);
  RebuildRecentMenu();
  emit loadFinished(true, path, QString());
}

void AnimationOpener::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList paths = recent_files_.paths();
  for (const QString& path : paths) {
    recent_menu_->addAction(QFileInfo(path).fileName() + "  (" + path + ")", this, [this, path] {
      if (!QFileInfo::exists(path)) {
        recent_files_.remove(path);
        RebuildRecentMenuLater();
        ShowErrorBox(dialog_parent_, tr("Cannot open %1").arg(path),
                     tr("The file or folder no longer exists."));
        return;
      }
      open(path);
    });
  }
  if (!paths.isEmpty()) recent_menu_->addSeparator();
  QAction* clear = recent_menu_->addAction(tr("Clear List"), this, [this] {
    recent_files_.clear();
    RebuildRecentMenuLater();
  });
  clear->setEnabled(!paths.isEmpty());
}

void AnimationOpener::RebuildRecentMenuLater() {
  // Not while one of the menu's own actions is being triggered: rebuilding deletes it.
  QMetaObject::invokeMethod(this, &AnimationOpener::RebuildRecentMenu, Qt::QueuedConnection);
}

void AnimationOpener::showOpenFileDialog() {
  const QString path = QFileDialog::getOpenFileName(dialog_parent_, tr("Open Animation"), QString(),
                                                    AnimationFileFilter());
  if (!path.isEmpty()) open(path);
}

void AnimationOpener::showOpenFolderDialog() {
  const QString path =
      QFileDialog::getExistingDirectory(dialog_parent_, tr("Open Folder of Frames"));
  if (!path.isEmpty()) open(path);
}

}  // namespace famc::widgets
