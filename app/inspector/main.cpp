// famc-inspector: the Qt6 main window of FAMC Inspector.
//
//   famc-inspector [PATH] [--frame N] [--screenshot OUT.png]
//                  [--export OUT.png [--views both|original|decoded] [--scale 1|2|4]]
//                  [--report OUT.pdf|OUT.html [--report-frames 0,10,20] [--report-no-rd]]
//                  [--qt N] [--qw N] [--qr N] [--clusters N] [--mode original|improved]
//                  [--fps N] [--animation NAME|INDEX]
// PATH is an animation file (a .gltf/.glb is sampled at --fps, default its key times, over
// --animation, default the first) or a folder of frames. --screenshot saves the window once PATH is
// loaded (or at once without PATH) and quits; --export waits for the first live encode of PATH,
// writes the views' image plus OUT.json (parameters, camera, measures) and quits; --report waits
// for the first live encode, computes the RD fronts (not with --report-no-rd), writes the HTML or
// PDF report (views at the chosen frames, default first/middle/last, at --scale) and quits. The
// encoder options set the Encode panel before PATH is loaded. Exit status 1 when loading,
// encoding or saving fails, 2 for bad command-line values.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cmath>
#include <cstdio>

#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/surface_format.h"
#include "famc/widgets/timeline_widget.h"
#include "headless_report.h"

namespace {

int Usage(const QString& message) {
  std::fprintf(stderr, "%s\n", qPrintable(message));
  return 2;
}

// Applies --qt/--qw/--qr/--clusters/--mode to `options`; InvalidArgument naming a bad value.
famc::Status ApplyEncoderOptions(const QCommandLineParser& parser, famc::EncoderOptions& options) {
  const std::pair<const char*, int*> bits[] = {{"qt", &options.qt},
                                               {"qw", &options.qw},
                                               {"qr", &options.qr},
                                               {"clusters", &options.target_clusters}};
  for (const auto& [name, field] : bits) {
    if (!parser.isSet(name)) continue;
    bool ok = false;
    *field = parser.value(name).toInt(&ok);
    if (!ok) {
      return famc::InvalidArgumentError(std::string("--") + name + ": '" +
                                        parser.value(name).toStdString() + "' is not an integer");
    }
  }
  if (parser.isSet("mode")) {
    const QString mode = parser.value("mode");
    if (mode != "original" && mode != "improved") {
      return famc::InvalidArgumentError("--mode must be original or improved, not '" +
                                        mode.toStdString() + "'");
    }
    options.improvements =
        mode == "original" ? famc::Improvements::None() : famc::Improvements::All();
  }
  return options.Validate();
}

}  // namespace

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
  QCommandLineOption report_option("report", "Write the HTML or PDF report and quit.", "FILE");
  QCommandLineOption report_frames_option(
      "report-frames", "Frames of the report's views (default first,middle,last).", "LIST");
  QCommandLineOption report_no_rd_option("report-no-rd", "Leave the RD chart out of the report.");
  parser.addOption(report_option);
  parser.addOption(report_frames_option);
  parser.addOption(report_no_rd_option);
  parser.addOption({"qt", "Transform quantisation bits (1..24).", "N"});
  parser.addOption({"qw", "Weight quantisation bits (1..20).", "N"});
  parser.addOption({"qr", "Residual quantisation bits (0..24, 0 = none).", "N"});
  parser.addOption({"clusters", "Cluster count (0 = by the segmentation threshold).", "N"});
  parser.addOption({"mode", "Improvements: original (none) or improved (all five).", "MODE"});
  parser.addOption({"fps", "glTF: sample at N frames per second (default: the key times).", "N"});
  parser.addOption({"animation", "glTF: the animation to show, by name or index.", "A"});
  parser.process(app);
  famc::ReadOptions read_options;
  read_options.animation = parser.value("animation").toStdString();
  if (parser.isSet("fps")) {
    bool ok = false;
    read_options.frame_rate = parser.value("fps").toDouble(&ok);
    if (!ok || !(read_options.frame_rate > 0) || !std::isfinite(read_options.frame_rate))
      return Usage("--fps: '" + parser.value("fps") + "' is not a positive number");
  }
  const auto views = famc::widgets::ParseScreenshotViews(parser.value(views_option));
  if (!views.ok()) return Usage(QString::fromStdString(views.status().ToString()));

  const QString report_path = parser.value(report_option);
  famc::widgets::ReportOptions report_options;
  report_options.scale = parser.value(scale_option).toInt();
  report_options.include_rd_chart = !parser.isSet(report_no_rd_option);
  if (!report_path.isEmpty()) {
    const famc::Status path_status = famc::inspector::CheckReportPath(report_path);
    if (!path_status.ok()) return Usage(QString::fromStdString(path_status.ToString()));
    if (parser.isSet(report_frames_option)) {
      auto frames = famc::widgets::ParseReportFrames(parser.value(report_frames_option));
      if (!frames.ok()) return Usage(QString::fromStdString(frames.status().ToString()));
      report_options.frames = *frames;
    }
  }

  famc::widgets::InspectorWindow window(famc::widgets::ReadAnimationLoader(read_options));
  famc::EncoderOptions encoder_options = window.encodePanel()->options();
  const famc::Status options_status = ApplyEncoderOptions(parser, encoder_options);
  if (!options_status.ok()) return Usage(QString::fromStdString(options_status.ToString()));
  window.encodePanel()->setOptions(encoder_options);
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
  QObject::connect(window.opener(), &famc::widgets::AnimationOpener::loadFinished, &window,
                   [&](bool ok, const QString&, const QString& message) {
                     if (!ok) std::fprintf(stderr, "%s\n", qPrintable(message));
                     if (!ok && !(export_path.isEmpty() && report_path.isEmpty()))
                       QApplication::exit(1);
                     if (ok) window.timeline()->setFrame(frame);
                     if (!screenshot.isEmpty()) save_and_quit(ok);
                   });

  if (!export_path.isEmpty()) {
    auto* controller = window.encodeController();
    auto export_and_quit = [&window, export_path, views, scale] {
      QTimer::singleShot(300, &window, [&window, export_path, views, scale] {
        const famc::Status status = window.exporter()->exportScreenshot(export_path, *views, scale);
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

  if (!report_path.isEmpty()) {
    famc::inspector::ScheduleHeadlessReport(window, report_path, report_options);
  }

  const QStringList paths = parser.positionalArguments();
  if (!paths.isEmpty()) {
    window.opener()->open(paths.first());
  } else if (!export_path.isEmpty() || !report_path.isEmpty()) {
    return Usage(!export_path.isEmpty() ? "--export needs a PATH to encode"
                                        : "--report needs a PATH to encode");
  } else if (!screenshot.isEmpty()) {
    save_and_quit(true);
  }
  return app.exec();
}
