// InspectorWindow: view modes, viewpoints, reload, recent files, drag and drop, settings, and
// opening a .glb through the Open dialog and by drag and drop.
#include <vtkCamera.h>

#include <QApplication>
#include <QFileDialog>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <functional>

#include "famc/io.h"
#include "famc/widgets/animation_opener.h"
#include "famc/widgets/animation_view.h"
#include "famc/widgets/core/inspection_session.h"
#include "famc/widgets/inspector_window.h"
#include "famc/widgets/recent_files.h"
#include "famc/widgets/viewpoint.h"
#include "gui_test_support.h"

using famc::widgets::InspectorWindow;
using famc::widgets::ViewMode;

class InspectorComfortTest : public QObject {
  Q_OBJECT

 private:
  famc::Animation sphere_ = famc::testing::MakeRipplingSphere();

  famc::widgets::AnimationLoader SphereLoader() {
    famc::Animation animation = sphere_;
    return [animation](const std::filesystem::path&, const famc::ProgressContext&) {
      return famc::StatusOr<famc::Animation>(animation);
    };
  }

  static bool Load(InspectorWindow& window, const QString& path) {
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    if (!window.opener()->open(path)) return false;
    return finished.wait(10000) && finished.at(0).at(0).toBool();
  }

  static bool IsShown(famc::widgets::AnimationView* view) {
    return view->parentWidget()->isVisible();
  }

  // Drags `path` over the window and drops it; true when the drag was accepted.
  static bool DragAndDrop(InspectorWindow& window, const QString& path) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    if (!enter.isAccepted()) return false;
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    return true;
  }

  // The sphere written as glTF binary (famc::WriteGltf) into `dir`.
  QString WriteSphereGlb(const QTemporaryDir& dir) const {
    const QString path = dir.filePath("sphere.glb");
    return famc::WriteGltf(sphere_, path.toStdString()).ok() ? path : QString();
  }

  // The window shows the sphere as read back from a .glb (not the in-memory copy).
  bool ShowsSphereFrom(const InspectorWindow& window, const QString& path) const {
    const auto& shown = window.originalView()->animation();
    return window.session()->path() == path && shown != nullptr &&
           shown->vertex_count == sphere_.vertex_count &&
           shown->frame_count == sphere_.frame_count && shown->triangles == sphere_.triangles;
  }

 private slots:
  void init() {
    QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);  // a QFileDialog the test can answer
    QApplication::setOrganizationName("famc-tests");
    QApplication::setApplicationName("inspector-comfort-test");
    QSettings().clear();
  }

  void sideBySideShowsBothViews() {
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    QCOMPARE(window.views()->viewMode(), ViewMode::kSideBySide);
    QVERIFY(IsShown(window.originalView()));
    QVERIFY(IsShown(window.decodedView()));
    QVERIFY(!window.decodedView()->hasOverlay());
  }

  void flipKeySwapsTheShownView() {
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F);
    QCOMPARE(window.views()->viewMode(), ViewMode::kFlip);
    QVERIFY(window.views()->flipShowsDecoded());
    QVERIFY(IsShown(window.decodedView()));
    QVERIFY(!IsShown(window.originalView()));
    QTest::keyClick(&window, Qt::Key_F);
    QVERIFY(!window.views()->flipShowsDecoded());
    QVERIFY(IsShown(window.originalView()));
    QVERIFY(!IsShown(window.decodedView()));
    QTest::keyClick(&window, Qt::Key_1);
    QCOMPARE(window.views()->viewMode(), ViewMode::kSideBySide);
    QVERIFY(IsShown(window.originalView()) && IsShown(window.decodedView()));
  }

  void overlayDrawsTheOriginalOverTheDecoded() {
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    window.views()->setViewMode(ViewMode::kOverlay);
    QVERIFY(window.decodedView()->hasOverlay());
    QVERIFY(IsShown(window.decodedView()));
    QVERIFY(!IsShown(window.originalView()));
    window.views()->setViewMode(ViewMode::kSideBySide);
    QVERIFY(!window.decodedView()->hasOverlay());
  }

  void viewModeIsPersisted() {
    {
      InspectorWindow window(SphereLoader());
      window.views()->setViewMode(ViewMode::kOverlay);
      window.close();
    }
    InspectorWindow again(SphereLoader());
    QCOMPARE(again.views()->viewMode(), ViewMode::kOverlay);
  }

  void viewpointIsSavedAndRestored() {
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(!window.views()->restoreViewpoint());  // nothing stored yet
    QVERIFY(window.session()->setOriginal(famc::testing::Shared(sphere_)).ok());
    vtkCamera* camera = window.originalView()->camera();
    camera->Azimuth(40);
    camera->Elevation(20);
    const famc::widgets::Viewpoint saved = famc::widgets::CaptureViewpoint(camera);
    window.views()->saveViewpoint();
    camera->Azimuth(-100);
    QVERIFY(!(famc::widgets::CaptureViewpoint(camera) == saved));
    QVERIFY(window.views()->restoreViewpoint());
    const famc::widgets::Viewpoint restored = famc::widgets::CaptureViewpoint(camera);
    for (int i = 0; i < 3; ++i) {
      QVERIFY(std::abs(restored.position[i] - saved.position[i]) < 1e-9);
      QVERIFY(std::abs(restored.focal_point[i] - saved.focal_point[i]) < 1e-9);
    }
    // Both views share the camera: the decoded one moved too.
    QCOMPARE(window.decodedView()->camera(), camera);
  }

  void viewpointJsonRejectsBadInput() {
    QVERIFY(!famc::widgets::ViewpointFromJson("not json").ok());
    QVERIFY(!famc::widgets::ViewpointFromJson(R"({"position":[0,0],"focal_point":[0,0,0],)"
                                              R"("view_up":[0,1,0]})")
                 .ok());
    const auto same = famc::widgets::ViewpointFromJson(
        R"({"position":[1,1,1],"focal_point":[1,1,1],"view_up":[0,1,0]})");
    QVERIFY(!same.ok());
    QVERIFY(QString::fromStdString(same.status().message()).contains("focal point"));
    famc::widgets::Viewpoint viewpoint;
    viewpoint.position = {1, 2, 3};
    viewpoint.view_angle = 42;
    const auto round_trip =
        famc::widgets::ViewpointFromJson(famc::widgets::ViewpointToJson(viewpoint));
    QVERIFY(round_trip.ok());
    QVERIFY(*round_trip == viewpoint);
  }

  void reloadKeepsTheCameraNewPathResetsIt() {
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QVERIFY(Load(window, "/in/memory/a"));
    vtkCamera* camera = window.originalView()->camera();
    camera->Azimuth(70);
    const famc::widgets::Viewpoint moved = famc::widgets::CaptureViewpoint(camera);
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    window.opener()->reload();
    QVERIFY(finished.wait(10000));
    QVERIFY(famc::widgets::CaptureViewpoint(camera) == moved);
    QVERIFY(Load(window, "/in/memory/b"));
    QVERIFY(!(famc::widgets::CaptureViewpoint(camera) == moved));
  }

  void recentFilesAreMostRecentFirstWithoutDuplicates() {
    famc::widgets::RecentFiles recent("test/recent", 3);
    recent.add("/a");
    recent.add("/b");
    recent.add("/a");
    QCOMPARE(recent.paths(), QStringList({"/a", "/b"}));
    recent.add("/c");
    recent.add("/d");
    QCOMPARE(recent.paths(), QStringList({"/d", "/c", "/a"}));
    recent.remove("/c");
    QCOMPARE(recent.paths(), QStringList({"/d", "/a"}));
    recent.clear();
    QVERIFY(recent.paths().isEmpty());
  }

  void loadedPathAppearsInOpenRecent() {
    InspectorWindow window(SphereLoader());
    QVERIFY(Load(window, "/in/memory/recent-one"));
    QCOMPARE(window.opener()->recentFiles().paths().value(0), QString("/in/memory/recent-one"));
    auto* menu = window.findChild<QMenu*>("recentMenu");
    QVERIFY(menu != nullptr);
    bool listed = false;
    for (QAction* action : menu->actions()) listed |= action->text().contains("recent-one");
    QVERIFY(listed);
    InspectorWindow again(SphereLoader());  // persisted
    QCOMPARE(again.opener()->recentFiles().paths().value(0), QString("/in/memory/recent-one"));
  }

  void droppingAFileOpensIt() {
    QTemporaryDir dir;
    const QString path = dir.filePath("dropped.obj");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    InspectorWindow window(SphereLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(DragAndDrop(window, path));
    QVERIFY(finished.wait(10000));
    QCOMPARE(finished.at(0).at(1).toString(), path);
    QCOMPARE(window.session()->path(), path);
  }

  void openDialogOffersGltfAndOpensAGlb() {
    QTemporaryDir dir;
    const QString path = WriteSphereGlb(dir);
    QVERIFY(!path.isEmpty());
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QStringList filters;
    bool answered = false;
    // The dialog is modal: answer it from the event loop it runs.
    std::function<void()> answer = [&] {
      auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
      if (dialog == nullptr) return QTimer::singleShot(50, answer);
      filters = dialog->nameFilters();
      dialog->selectNameFilter(filters.value(1));
      dialog->selectFile(path);
      answered = true;
      static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept is protected
    };
    QTimer::singleShot(50, answer);
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    window.opener()->showOpenFileDialog();
    QVERIFY(answered);
    QVERIFY(filters.value(0).contains("*.glb") && filters.value(0).contains("*.gltf"));
    QCOMPARE(filters.value(1), QString("glTF 2.0 (*.gltf *.glb)"));
    QVERIFY(finished.wait(10000));
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(2).toString()));
    QVERIFY(ShowsSphereFrom(window, path));
  }

  void droppingAGlbOpensItWithTheReader() {
    QTemporaryDir dir;
    const QString path = WriteSphereGlb(dir);
    QVERIFY(!path.isEmpty());
    InspectorWindow window(famc::widgets::ReadAnimationLoader());
    QVERIFY(famc::testing::ShowAndWait(window, QSize(900, 500)));
    QSignalSpy finished(window.opener(), &famc::widgets::AnimationOpener::loadFinished);
    QVERIFY(DragAndDrop(window, path));
    QVERIFY(finished.wait(10000));
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(2).toString()));
    QVERIFY(ShowsSphereFrom(window, path));
  }

  void droppingSomethingElseIsIgnored() {
    InspectorWindow window(SphereLoader());
    QMimeData mime;
    mime.setText("just text");
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    enter.setAccepted(false);
    QApplication::sendEvent(&window, &enter);
    QVERIFY(!enter.isAccepted());
    QVERIFY(!window.opener()->isLoading());
  }
};

QTEST_MAIN(InspectorComfortTest)
#include "inspector_comfort_test.moc"
