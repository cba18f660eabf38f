// A non-blocking error message box (objectName "loadErrorBox", deleted when closed), shared by the
// window's loading and exporting classes. GUI thread only.
#pragma once

#include <QString>

class QWidget;

namespace famc::widgets {

void ShowErrorBox(QWidget* parent, const QString& title, const QString& message);

}  // namespace famc::widgets
