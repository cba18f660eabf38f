// famc-inspector: the Qt6 main window of FAMC Inspector.
//
//   famc-inspector [PATH] [--frame N] [--screenshot OUT.png]
//                  [--export OUT.png [--views both|original|decoded] [--scale 1|2|4]]
// PATH is an animation file or a folder of frames. --screenshot saves the window once PATH is
// loaded (or at once without PATH) and quits; --export waits for the first live encode of PATH,
// writes the views' image plus OUT.json (parameters, camera, measures) and quits. Exit status 1
// when loading, encoding or saving fails.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/encode_controller.h"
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
  QCommandLineOption export_option("export", "Export the views and a JSON sidecar and quit.",
                                   "FILE");
  QCommandLineOption views_option("views", "Views to export: both, original or decoded.", "V",
                                  "both");
  QCommandLineOption scale_option("scale", "Export scale: 1, 2 or 4.", "N", "1");
  parser.addOption(screenshot_option);
  parser.addOption(frame_option);
  parser.addOption(export_option);
  parser.addOption(views_option);
  parser.addOption(scale_option);
  parser.process(app);
  const auto views = famc::widgets::ParseScreenshotViews(parser.value(views_option));
  if (!views.ok()) {
    std::fprintf(stderr, "%s\n", views.status().ToString().c_str());
    return 2;
  }

  famc::widgets::InspectorWindow window(famc::widgets::ReadAnimationLoader());
  window.show();

  const QString screenshot = parser.value(screenshot_option);
  const int frame = parser.value(frame_option).toInt();
  const QString export_path = parser.value(export_option);
  const int scale = parser.value(scale_option).toInt();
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
                     if (!ok && !export_path.isEmpty()) QApplication::exit(1);
                     if (ok) window.timeline()->setFrame(frame);
                     if (!screenshot.isEmpty()) save_and_quit(ok);
                   });

  if (!export_path.isEmpty()) {
    auto* controller = window.encodeController();
    auto export_and_quit = [&window, export_path, views, scale] {
      QTimer::singleShot(300, &window, [&window, export_path, views, scale] {
        const famc::Status status = window.exportScreenshot(export_path, *views, scale);
        if (!status.ok()) std::fprintf(stderr, "%s\n", status.ToString().c_str());
        QApplication::exit(status.ok() ? 0 : 1);
      });
    };
    QObject::connect(controller, &famc::widgets::EncodeController::resultReady, &window,
                     export_and_quit, Qt::SingleShotConnection);
    QObject::connect(controller, &famc::widgets::EncodeController::encodeFailed, &window,
                     [](qint64, const QString& message) {
                       std::fprintf(stderr, "%s\n", qPrintable(message));
                       QApplication::exit(1);
                     });
  }

  const QStringList paths = parser.positionalArguments();
  if (!paths.isEmpty()) {
    window.openPath(paths.first());
  } else if (!export_path.isEmpty()) {
    std::fprintf(stderr, "--export needs a PATH to encode\n");
    return 2;
  } else if (!screenshot.isEmpty()) {
    save_and_quit(true);
  }
  return app.exec();
}
