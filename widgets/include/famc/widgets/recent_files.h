// famc/widgets/recent_files.h: the most recently opened animations, persisted with QSettings.
//
// Stored under one QSettings key (of the application's organisation and name) as a list, most
// recent first, without duplicates (paths compared after QFileInfo::absoluteFilePath), at most
// `capacity` entries. GUI thread only (QSettings itself is reentrant).
#pragma once

#include <QString>
#include <QStringList>

namespace famc::widgets {

class RecentFiles {
 public:
  explicit RecentFiles(QString settings_key = "inspector/recentFiles", int capacity = 10);

  // Most recent first.
  QStringList paths() const;
  // Moves `path` to the front (adding it when new) and drops the oldest beyond the capacity.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();

 private:
  void Store(const QStringList& paths) const;

  QString key_;
  int capacity_;
};

}  // namespace famc::widgets
