// famc-inspector: the Qt6 main window of FAMC Inspector.
//
//   famc-inspector [PATH] [--frame N] [--screenshot OUT.png]
// PATH is an animation file or a folder of frames. --screenshot saves the window once PATH is
// loaded (or at once without PATH) and quits; exit status 1 when loading or saving fails.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/surface_format.h"
#include "famc/widgets/timeline_widget.h"

int main(int argc, char** argv) {
  famc::widgets::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("famc");
  QApplication::setApplicationName("famc-inspector");

  QCommandLineParser parser;
  parser.setApplicationDescription("Inspect MPEG-4 FAMC compression of animated meshes.");
  parser.addHelpOption();
  parser.addPositionalArgument("path", "Animation file or folder of frames to open.", "[PATH]");
  QCommandLineOption screenshot_option("screenshot", "Save the window to FILE and quit.", "FILE");
  QCommandLineOption frame_option("frame", "Show frame N (0-based) after loading.", "N", "0");
  parser.addOption(screenshot_option);
  parser.addOption(frame_option);
  parser.process(app);

  famc::widgets::InspectorWindow window(famc::widgets::ReadAnimationLoader());
  window.show();

  const QString screenshot = parser.value(screenshot_option);
  const int frame = parser.value(frame_option).toInt();
  auto save_and_quit = [&window, screenshot](bool ok) {
    QTimer::singleShot(300, &window, [&window, screenshot, ok] {
      const bool saved = window.screenshot().save(screenshot);
      if (!saved) std::fprintf(stderr, "cannot write %s\n", qPrintable(screenshot));
      QApplication::exit(ok && saved ? 0 : 1);
    });
  };
  QObject::connect(&window, &famc::widgets::InspectorWindow::loadFinished, &window,
                   [&](bool ok, const QString&, const QString& message) {
                     if (!ok) std::fprintf(stderr, "%s\n", qPrintable(message));
                     if (ok) window.timeline()->setFrame(frame);
                     if (!screenshot.isEmpty()) save_and_quit(ok);
                   });

  const QStringList paths = parser.positionalArguments();
  if (!paths.isEmpty()) {
    window.openPath(paths.first());
  } else if (!screenshot.isEmpty()) {
    save_and_quit(true);
  }
  return app.exec();
}
