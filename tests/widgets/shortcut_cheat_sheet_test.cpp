// ShortcutCheatSheet: lists exactly the actions with shortcuts, in native text, grouped by menu;
// non-modal; Escape closes it.
#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QTest>

#include "famc/widgets/shortcut_cheat_sheet.h"
#include "gui_test_support.h"

using famc::widgets::ShortcutCheatSheet;

namespace {
QStringList ColumnTexts(const QTableWidget* table, int column) {
  QStringList texts;
  for (int row = 0; row < table->rowCount(); ++row) {
    const QTableWidgetItem* item = table->item(row, column);
    texts.append(item != nullptr ? item->text() : QString());
  }
  return texts;
}
}  // namespace

class ShortcutCheatSheetTest : public QObject {
  Q_OBJECT

 private slots:
  void listsExactlyTheActionsWithShortcuts() {
    QAction open("&Open...");
    open.setShortcut(QKeySequence::Open);
    QAction no_shortcut("Nothing");
    QAction separator;
    separator.setSeparator(true);
    QAction reset("Reset Camera");
    reset.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    ShortcutCheatSheet sheet({&open, &no_shortcut, &separator, &reset});
    QCOMPARE(sheet.listedActions(), (QList<QAction*>{&open, &reset}));
    QCOMPARE(sheet.table()->rowCount(), 2);
    QCOMPARE(ColumnTexts(sheet.table(), 1), (QStringList{"Open...", "Reset Camera"}));
  }

  void showsNativeShortcutText() {
    QAction reset("&Reset Camera");
    const QKeySequence keys(Qt::CTRL | Qt::Key_R);
    reset.setShortcut(keys);
    ShortcutCheatSheet sheet({&reset});
    QCOMPARE(sheet.table()->item(0, 0)->text(), keys.toString(QKeySequence::NativeText));
    QCOMPARE(sheet.table()->item(0, 1)->text(), QString("Reset Camera"));
  }

  void joinsSeveralShortcuts() {
    QAction next("Next Frame");
    next.setShortcuts({QKeySequence(Qt::Key_Right), QKeySequence(Qt::Key_Period)});
    QCOMPARE(ShortcutCheatSheet::ShortcutTextOf(next),
             QKeySequence(Qt::Key_Right).toString(QKeySequence::NativeText) + ", " +
                 QKeySequence(Qt::Key_Period).toString(QKeySequence::NativeText));
  }

  void descriptionDropsMnemonicsAndTabSuffix() {
    QAction action("Save && &Quit\tCtrl+Q");
    QCOMPARE(ShortcutCheatSheet::DescriptionOf(action), QString("Save & Quit"));
  }

  void groupsGetTitleRowsOnlyWhenTheyListSomething() {
    QAction play("Play / Pause");
    play.setShortcut(QKeySequence(Qt::Key_Space));
    QAction next("Next Frame");
    next.setShortcut(QKeySequence(Qt::Key_Right));
    QAction about("About");
    ShortcutCheatSheet sheet(
        ShortcutCheatSheet::ActionGroups{{"&Playback", {&play, &next}}, {"&Help", {&about}}});
    QCOMPARE(sheet.table()->rowCount(), 3);
    QCOMPARE(sheet.table()->item(0, 0)->text(), QString("Playback"));
    QCOMPARE(sheet.table()->columnSpan(0, 0), 2);
    QVERIFY(sheet.table()->item(0, 0)->font().bold());
    QCOMPARE(ColumnTexts(sheet.table(), 1).mid(1), (QStringList{"Play / Pause", "Next Frame"}));
    QVERIFY(!ColumnTexts(sheet.table(), 0).contains("Help"));
  }

  void setActionsReplacesTheList() {
    QAction a("A");
    a.setShortcut(QKeySequence(Qt::Key_A));
    QAction b("B");
    b.setShortcut(QKeySequence(Qt::Key_B));
    ShortcutCheatSheet sheet({&a});
    sheet.setActions({&b});
    QCOMPARE(sheet.listedActions(), (QList<QAction*>{&b}));
    QCOMPARE(sheet.table()->rowCount(), 1);
  }

  void groupsFromMenuBarIncludeSubMenus() {
    QMenuBar bar;
    QMenu* file = bar.addMenu("&File");
    QAction* open = file->addAction("Open");
    QMenu* recent = file->addMenu("Recent");
    QAction* first = recent->addAction("first.pc2");
    QMenu* view = bar.addMenu("&View");
    QAction* reset = view->addAction("Reset");
    const auto groups = ShortcutCheatSheet::GroupsFromMenuBar(bar);
    QCOMPARE(static_cast<int>(groups.size()), 2);
    QCOMPARE(groups[0].first, QString("File"));
    QCOMPARE(groups[0].second, (QList<QAction*>{open, first}));
    QCOMPARE(groups[1].second, (QList<QAction*>{reset}));
  }

  void isNonModalAndEscapeCloses() {
    QAction reset("Reset");
    reset.setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    ShortcutCheatSheet sheet({&reset});
    QVERIFY(famc::testing::ShowAndWait(sheet, QSize(400, 300)));
    QVERIFY(!sheet.isModal());
    QVERIFY(sheet.isVisible());
    QTest::keyClick(&sheet, Qt::Key_Escape);
    QVERIFY(!sheet.isVisible());
    QCOMPARE(sheet.result(), static_cast<int>(QDialog::Rejected));
  }
};

QTEST_MAIN(ShortcutCheatSheetTest)
#include "shortcut_cheat_sheet_test.moc"
