// famc/widgets/shortcut_cheat_sheet.h: a non-modal dialog listing keyboard shortcuts.
//
// A two-column table (key sequence in the platform's native text, description) of the given
// QActions, listing only actions that have at least one shortcut (several shortcuts are joined
// with ", "). When given groups (e.g. one per menu) each non-empty group gets a bold title row
// spanning both columns. The description is the action's text without mnemonic '&'s and without
// any "\t..." suffix. The dialog reads the actions once, when they are set; it does not own
// them. Escape closes it (QDialog::reject). GUI thread only.
#pragma once

#include <QAction>
#include <QDialog>
#include <QList>
#include <QString>
#include <utility>
#include <vector>

class QMenuBar;
class QTableWidget;

namespace famc::widgets {

class ShortcutCheatSheet : public QDialog {
  Q_OBJECT

 public:
  // A titled group of actions, e.g. {menu->title(), menu->actions()}.
  using ActionGroups = std::vector<std::pair<QString, QList<QAction*>>>;

  explicit ShortcutCheatSheet(QWidget* parent = nullptr);
  explicit ShortcutCheatSheet(const QList<QAction*>& actions, QWidget* parent = nullptr);
  explicit ShortcutCheatSheet(const ActionGroups& groups, QWidget* parent = nullptr);

  // Replaces the table's contents: one untitled group.
  void setActions(const QList<QAction*>& actions);
  // Replaces the table's contents: a title row per group that has an action with a shortcut.
  void setGroups(const ActionGroups& groups);

  // One group per menu of `menu_bar` (titles without '&'), with the actions of its sub-menus.
  static ActionGroups GroupsFromMenuBar(const QMenuBar& menu_bar);
  // The action's text without mnemonic '&'s and without a "\t..." suffix.
  static QString DescriptionOf(const QAction& action);
  // All of the action's shortcuts in native text, joined with ", " (empty when it has none).
  static QString ShortcutTextOf(const QAction& action);

  QTableWidget* table() const { return table_; }
  // The actions listed, in table order (title rows excluded).
  const QList<QAction*>& listedActions() const { return listed_; }

 private:
  QTableWidget* table_;
  QList<QAction*> listed_;
};

}  // namespace famc::widgets
