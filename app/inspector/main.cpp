// famc-inspector: the Qt6 main window of FAMC Inspector.
//
//   famc-inspector [PATH] [--frame N] [--screenshot OUT.png]
//                  [--export OUT.png [--views both|original|decoded] [--scale 1|2|4]
//                   [--legend on|off]]
//                  [--heatmap none|displacement|sted|temporal|cluster|w0]
//                  [--range robust|global|frame|fixed|symmetric [--range-min X --range-max X]]
//                  [--log-scale] [--heatmap-both] [--camera frame|follow|fixed]
//                  [--save-stream OUT.famc]
//                  [--report OUT.pdf|OUT.html [--report-frames 0,10,20] [--report-no-rd]]
//                  [--fps N] [--animation NAME|INDEX]
//                  [encoder options: every flag of `famc encode`, docs/options.md]
//   famc-inspector --benchmark-interaction PATH [--json] [--benchmark-repeats N]
// PATH is an animation file (a .gltf/.glb is sampled at --fps, default its key times, over
// --animation, default the first) or a folder of frames. --screenshot saves the window once PATH is
// loaded (or at once without PATH) and quits; --export waits for the first live encode of PATH,
// writes the views' image plus OUT.json (parameters, camera, measures) at --frame, or without it
// at the encode's frame of largest KG, and quits; --save-stream
// waits for the same encode and writes its .famc stream (with --export: after the export), so
// that `famc encode PATH -o c.famc --params OUT.json` can be compared with it; --report waits
// for the first live encode, computes the RD fronts (not with --report-no-rd), writes the HTML or
// PDF report (views at the chosen frames, default first/middle/last, at --scale) and quits. The
// encoder options (the option table's flags, --mode and --improvements, as `famc encode` takes
// them) set the Encode panel before PATH is loaded. Exit status 1 when loading,
// encoding or saving fails, 2 for bad command-line values. The
// --benchmark-interaction drives the window through load, first encode, qr/qt/cluster-count
// changes and playback and prints the time of each until the decoded view showed it
// (interaction_benchmark.h), then quits.
// The view options (view_options.h) set the heat map and the camera before PATH is loaded;
// with --camera frame (the default) the model is framed at --frame, so that scripted pictures
// show it large.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cmath>
#include <cstdio>

#include "famc/option_table.h"
#include "famc/widgets/animation_loader.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/comparison_views.h"
#include "famc/widgets/core/heatmap_values.h"
#include "famc/widgets/encode_controller.h"
#include "famc/widgets/encode_panel.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/session_export.h"
#include "famc/widgets/surface_format.h"
#include "famc/widgets/timeline_widget.h"
#include "headless_report.h"
#include "interaction_benchmark.h"
#include "version.h"
#include "view_options.h"

namespace {

int Usage(const QString& message) {
  std::fprintf(stderr, "%s\n", qPrintable(message));
  return 2;
}

// One option per row of the option table plus the shorthands --mode and --improvements.
void AddEncoderOptions(QCommandLineParser& parser) {
  for (const famc::OptionShorthand& s : famc::OptionShorthands())
    parser.addOption({s.flag, QString(s.help) + ".", s.value_name});
  for (const famc::OptionSpec& spec : famc::OptionTable())
    parser.addOption({spec.flag, QString::fromStdString(famc::OptionHelpText(spec)),
                      famc::OptionValueName(spec.kind)});
}

// Applies the encoder options given to `options`; InvalidArgument naming a bad value.
famc::Status ApplyEncoderOptions(const QCommandLineParser& parser, famc::EncoderOptions& options) {
  return famc::ApplyOptionFlags(options, [&](std::string_view flag) -> std::optional<std::string> {
    const QString name = QString::fromUtf8(flag.data(), static_cast<qsizetype>(flag.size()));
    if (!parser.isSet(name)) return std::nullopt;
    return parser.value(name).toStdString();
  });
}

}  // namespace

int main(int argc, char** argv) {
  // The arguments are parsed before QApplication exists: --help, --version and usage errors need
  // no display, and nothing (settings, windows) is touched before they are valid.
  QCommandLineParser parser;
  parser.setApplicationDescription("Inspect MPEG-4 FAMC compression of animated meshes.");
  const QCommandLineOption help_option = parser.addHelpOption();
  const QCommandLineOption version_option = parser.addVersionOption();
  parser.addPositionalArgument("path", "Animation file or folder of frames to open.", "[PATH]");
  QCommandLineOption screenshot_option("screenshot", "Save the window to FILE and quit.", "FILE");
  QCommandLineOption frame_option(
      "frame",
      "Show frame N (0-based) after loading. Without it, --export shows the frame with the "
      "largest KG of the encode (frame 0 is the key frame, whose error is too small to see).",
      "N", "0");
  QCommandLineOption export_option("export", "Export the views and a JSON sidecar and quit.",
                                   "FILE");
  QCommandLineOption views_option("views", "Views to export: both, original or decoded.", "V",
                                  "both");
  QCommandLineOption scale_option("scale", "Export scale: 1, 2 or 4.", "N", "1");
  parser.addOption(screenshot_option);
  parser.addOption(frame_option);
  parser.addOption(export_option);
  QCommandLineOption save_stream_option(
      "save-stream", "Write the .famc stream of the first encode to FILE and quit.", "FILE");
  parser.addOption(views_option);
  parser.addOption(scale_option);
  parser.addOption(save_stream_option);
  QCommandLineOption report_option("report", "Write the HTML or PDF report and quit.", "FILE");
  QCommandLineOption report_frames_option(
      "report-frames", "Frames of the report's views (default first,middle,last).", "LIST");
  QCommandLineOption report_no_rd_option("report-no-rd", "Leave the RD chart out of the report.");
  parser.addOption(report_option);
  parser.addOption(report_frames_option);
  parser.addOption(report_no_rd_option);
  parser.addOption({"fps", "glTF: sample at N frames per second (default: the key times).", "N"});
  parser.addOption({"animation", "glTF: the animation to show, by name or index.", "A"});
  AddEncoderOptions(parser);
  QCommandLineOption benchmark_option(
      "benchmark-interaction",
      "Time load, first encode, qr/qt/cluster changes and playback on PATH, print, quit.");
  QCommandLineOption json_option("json", "With --benchmark-interaction: print JSON.");
  QCommandLineOption repeats_option("benchmark-repeats",
                                    "With --benchmark-interaction: changes per control.", "N", "3");
  parser.addOption(benchmark_option);
  parser.addOption(json_option);
  parser.addOption(repeats_option);
  famc::inspector::AddViewOptions(parser);
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  const QString usage =
      "Usage: famc-inspector [options] [PATH]\nRun with --help for more information.";
  if (!parser.parse(arguments))
    return Usage("famc-inspector: " + parser.errorText() + "\n" + usage);
  if (parser.isSet(help_option)) {
    // Without a QCoreApplication, Qt names the program "<executable_name>".
    std::printf("%s", qPrintable(parser.helpText().replace("<executable_name>", "famc-inspector")));
    return 0;
  }
  if (parser.isSet(version_option)) {
    std::printf("famc-inspector %s\n", famc::app::kVersion);
    return 0;
  }
  if (parser.positionalArguments().size() > 1)
    return Usage("famc-inspector: more than one PATH given\n" + usage);
  auto require_int = [&](const char* name) {
    bool ok = true;
    if (parser.isSet(name)) parser.value(name).toInt(&ok);
    return ok;
  };
  for (const char* name : {"frame", "scale"})
    if (!require_int(name))
      return Usage(
          QString("famc-inspector: --%1: '%2' is not an integer\n").arg(name, parser.value(name)) +
          usage);

  const auto view_options = famc::inspector::ParseViewOptions(parser);
  if (!view_options.ok()) return Usage(QString::fromStdString(view_options.status().ToString()));

  famc::widgets::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("famc");
  QApplication::setApplicationName("famc-inspector");
  QApplication::setApplicationVersion(famc::app::kVersion);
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
  famc::inspector::ApplyViewOptions(*view_options, window);
  // --camera frame: the model framed at the frame shown (after the layout has sized the views).
  const bool frame_camera = view_options->camera == famc::inspector::CameraOption::kFrame;
  window.show();

  const QString screenshot = parser.value(screenshot_option);
  const int frame = parser.value(frame_option).toInt();
  const QString export_path = parser.value(export_option);
  const QString stream_path = parser.value(save_stream_option);
  const int scale = parser.value(scale_option).toInt();
  auto save_and_quit = [&window, screenshot, frame_camera](bool ok) {
    QTimer::singleShot(300, &window, [&window, screenshot, ok, frame_camera] {
      if (frame_camera) window.views()->frameCamera();
      const bool saved = window.screenshot().save(screenshot);
      if (!saved) std::fprintf(stderr, "cannot write %s\n", qPrintable(screenshot));
      QApplication::exit(ok && saved ? 0 : 1);
    });
  };
  QObject::connect(
      window.opener(), &famc::widgets::AnimationOpener::loadFinished, &window,
      [&](bool ok, const QString&, const QString& message) {
        if (!ok) std::fprintf(stderr, "%s\n", qPrintable(message));
        if (!ok && !(export_path.isEmpty() && stream_path.isEmpty() && report_path.isEmpty()))
          QApplication::exit(1);
        if (ok) window.timeline()->setFrame(frame);
        if (ok && frame_camera) window.views()->frameCamera();
        if (!screenshot.isEmpty()) save_and_quit(ok);
      });

  // --export and --save-stream act on the first live encode, then quit.
  if (!export_path.isEmpty() || !stream_path.isEmpty()) {
    auto* controller = window.encodeController();
    const bool legend = view_options->legend;
    const bool worst_frame = !parser.isSet(frame_option);
    auto write_and_quit = [&window, export_path, stream_path, views, scale, legend, frame_camera,
                           worst_frame] {
      QTimer::singleShot(
          300, &window,
          [&window, export_path, stream_path, views, scale, legend, frame_camera, worst_frame] {
            const auto& outcome = window.encodeController()->lastResult();
            if (worst_frame && outcome != nullptr) {
              const int worst = famc::widgets::WorstFrame(famc::widgets::PerFrameKg(*outcome));
              if (worst >= 0) window.timeline()->setFrame(worst);
            }
            if (frame_camera) window.views()->frameCamera();
            famc::Status status;
            if (!export_path.isEmpty())
              status = window.exporter()->exportScreenshot(export_path, *views, scale, legend);
            if (status.ok() && !stream_path.isEmpty())
              status = window.exporter()->exportDecoded(
                  stream_path, famc::widgets::DecodedExportFormat::kFamcStream);
            if (!status.ok()) std::fprintf(stderr, "%s\n", status.ToString().c_str());
            QApplication::exit(status.ok() ? 0 : 1);
          });
    };
    QObject::connect(controller, &famc::widgets::EncodeController::resultReady, &window,
                     write_and_quit, Qt::SingleShotConnection);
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
  if (parser.isSet(benchmark_option)) {
    famc::inspector::InteractionBenchmarkOptions benchmark;
    benchmark.json = parser.isSet(json_option);
    bool repeats_ok = false;
    benchmark.repeats = parser.value(repeats_option).toInt(&repeats_ok);
    if (paths.isEmpty()) return Usage("--benchmark-interaction needs a PATH");
    if (!repeats_ok || benchmark.repeats < 1 || benchmark.repeats > 100)
      return Usage("--benchmark-repeats must be an integer in 1..100");
    QTimer::singleShot(0, &window, [&window, path = paths.first(), benchmark] {
      QApplication::exit(famc::inspector::RunInteractionBenchmark(window, path, benchmark));
    });
  } else if (!paths.isEmpty()) {
    window.opener()->open(paths.first());
  } else if (!export_path.isEmpty() || !stream_path.isEmpty() || !report_path.isEmpty()) {
    return Usage(!export_path.isEmpty()   ? "--export needs a PATH to encode"
                 : !stream_path.isEmpty() ? "--save-stream needs a PATH to encode"
                                          : "--report needs a PATH to encode");
  } else if (!screenshot.isEmpty()) {
    save_and_quit(true);
  }
  return app.exec();
}
