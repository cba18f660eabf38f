// famc-inspector: the Qt6 main window of FAMC Inspector.
#include <QApplication>
#include <QMainWindow>

#include "famc/widgets/surface_format.h"

int main(int argc, char** argv) {
  famc::widgets::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QMainWindow window;
  window.show();
  return app.exec();
}
