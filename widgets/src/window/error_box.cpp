#include "window/error_box.h"

#include <QMessageBox>

namespace famc::widgets {

void ShowErrorBox(QWidget* parent, const QString& title, const QString& message) {
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, parent);
  box->setObjectName("loadErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace famc::widgets
